// The job of `splinelab export DOC --tolerance T --format csv`, done with Cairo's flattening: the comparison that
// issue 5 asks the export to win. Reads the document (bezier curves of 2 to 4 points, as make_cubic_document writes),
// flattens each with cairo_copy_path_flat at T, and writes `curve,t,x,y` with the same shortest round-trip numbers.
// Cairo does not say which parameter a vertex has, so t is the vertex's index over the count (evenly spread).
// Usage: cairo_export_csv DOC T [-o FILE]
#include <cairo.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

void appendNumber(std::string& out, double v) {
    char buf[32];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: cairo_export_csv DOC T [-o FILE]\n");
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "cairo_export_csv: cannot read %s\n", argv[1]);
        return 2;
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.contains("curves")) {
        std::fprintf(stderr, "cairo_export_csv: %s is not a splinelab document\n", argv[1]);
        return 2;
    }
    const double tol = std::atof(argv[2]);

    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(surface);
    cairo_set_tolerance(cr, tol);

    std::string out = "curve,t,x,y\n";
    std::vector<double> xy;
    size_t index = 0;
    for (const auto& c : doc["curves"]) {
        const auto& pts = c["points"];
        std::vector<double> p;
        for (const auto& q : pts) {
            p.push_back(q[0].get<double>());
            p.push_back(q[1].get<double>());
        }
        cairo_new_path(cr);
        cairo_move_to(cr, p[0], p[1]);
        if (p.size() == 8)
            cairo_curve_to(cr, p[2], p[3], p[4], p[5], p[6], p[7]);
        else if (p.size() == 6)  // a quadratic, elevated exactly
            cairo_curve_to(cr, p[0] + 2.0 / 3 * (p[2] - p[0]), p[1] + 2.0 / 3 * (p[3] - p[1]),
                           p[4] + 2.0 / 3 * (p[2] - p[4]), p[5] + 2.0 / 3 * (p[3] - p[5]), p[4], p[5]);
        else
            cairo_line_to(cr, p[p.size() - 2], p[p.size() - 1]);
        cairo_path_t* path = cairo_copy_path_flat(cr);
        xy.clear();
        for (int i = 0; i < path->num_data; i += path->data[i].header.length) {
            const cairo_path_data_t* d = &path->data[i];
            if (d->header.type == CAIRO_PATH_MOVE_TO || d->header.type == CAIRO_PATH_LINE_TO) {
                xy.push_back(d[1].point.x);
                xy.push_back(d[1].point.y);
            }
        }
        cairo_path_destroy(path);
        const std::string name = std::to_string(index);
        const size_t n = xy.size() / 2;
        for (size_t k = 0; k < n; ++k) {
            out += name;
            out += ',';
            appendNumber(out, n > 1 ? double(k) / double(n - 1) : 0.0);
            out += ',';
            appendNumber(out, xy[2 * k]);
            out += ',';
            appendNumber(out, xy[2 * k + 1]);
            out += '\n';
        }
        ++index;
    }
    cairo_destroy(cr);
    cairo_surface_destroy(surface);

    FILE* f = stdout;
    if (argc >= 5 && std::string(argv[3]) == "-o") f = std::fopen(argv[4], "wb");
    if (!f || std::fwrite(out.data(), 1, out.size(), f) != out.size() || std::fflush(f) != 0) {
        std::fprintf(stderr, "cairo_export_csv: cannot write the output\n");
        return 2;
    }
    if (f != stdout) std::fclose(f);
    return 0;
}
