// The point exporters: sampling or flattening each curve, then CSV, JSON or OBJ text with exact numbers.
#include <cmath>

#include <nlohmann/json.hpp>

#include "io/export.hpp"
#include "io/number_format.hpp"

namespace splinelab {
namespace {

bool anyCurve3D(const Document& doc) {
    for (const Curve& c : doc.curves)
        if (c.dim == 3) return true;
    return false;
}

void appendJsonString(std::string& out, const std::string& s) {
    out += nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// One line of text: control characters (a newline in a name) would break OBJ's line structure.
std::string oneLine(const std::string& s) {
    std::string r = s;
    for (char& ch : r)
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = ' ';
    return r;
}

}  // namespace

std::optional<ExportFormat> exportFormatFromName(std::string_view name) {
    if (name == "csv") return ExportFormat::Csv;
    if (name == "json") return ExportFormat::Json;
    if (name == "svg") return ExportFormat::Svg;
    if (name == "obj") return ExportFormat::Obj;
    return std::nullopt;
}

double defaultExportTolerance(const Box2& view) {
    const double w = view.max.x - view.min.x, h = view.max.y - view.min.y;
    const double tol = std::sqrt(w * w + h * h) / kDefaultToleranceDivisor;
    return tol > 0 && std::isfinite(tol) ? tol : 1e-3;
}

std::vector<std::vector<FlatVertex>> exportPoints(const Document& doc, const ExportSampling& sampling) {
    std::vector<std::vector<FlatVertex>> all;
    all.reserve(doc.curves.size());
    const double tol = sampling.tolerance > 0 ? sampling.tolerance : defaultExportTolerance(effectiveView(doc));
    for (const Curve& c : doc.curves) {
        std::vector<FlatVertex> v = sampling.samples >= 2 ? sampleCurve(c, sampling.samples) : flattenCurve(c, tol);
        // Every row states the curve at its t: flattening computes vertices from the Bezier pieces, which
        // agree with curveEval only to rounding, so the point is taken from curveEval itself.
        for (FlatVertex& fv : v) {
            fv.p = curveEval(c, fv.t);
            if (c.dim != 3) fv.p.z = 0;
        }
        all.push_back(std::move(v));
    }
    return all;
}

std::string exportCsv(const Document& doc, const std::vector<std::vector<FlatVertex>>& points) {
    const bool with3D = anyCurve3D(doc);
    std::string out = with3D ? "curve,t,x,y,z\n" : "curve,t,x,y\n";
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string index = std::to_string(i);
        for (const FlatVertex& v : points[i]) {
            out += index;
            out += ',';
            appendShortest(out, v.t);
            out += ',';
            appendShortest(out, v.p.x);
            out += ',';
            appendShortest(out, v.p.y);
            if (with3D) {
                out += ',';
                appendShortest(out, v.p.z);
            }
            out += '\n';
        }
    }
    return out;
}

std::string exportJson(const Document& doc, const std::vector<std::vector<FlatVertex>>& points) {
    std::string out = "{\"splinelab-export\": 1, \"curves\": [";
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Curve& c = doc.curves[i];
        out += i == 0 ? "\n" : ",\n";
        out += "  {\"index\": " + std::to_string(i) + ", \"name\": ";
        appendJsonString(out, c.name);
        out += ", \"kind\": \"";
        out += kindName(c.kind);
        out += "\", \"dim\": " + std::to_string(c.dim == 3 ? 3 : 2);
        out += c.closed ? ", \"closed\": true" : ", \"closed\": false";
        out += ",\n   \"t\": [";
        for (std::size_t k = 0; k < points[i].size(); ++k) {
            if (k) out += ", ";
            appendShortest(out, points[i][k].t);
        }
        out += "],\n   \"points\": [";
        for (std::size_t k = 0; k < points[i].size(); ++k) {
            const Point& p = points[i][k].p;
            out += k ? ", [" : "[";
            appendShortest(out, p.x);
            out += ", ";
            appendShortest(out, p.y);
            if (c.dim == 3) {
                out += ", ";
                appendShortest(out, p.z);
            }
            out += ']';
        }
        out += "]}";
    }
    out += points.empty() ? "]}\n" : "\n]}\n";
    return out;
}

std::string exportObj(const Document& doc, const std::vector<std::vector<FlatVertex>>& points) {
    std::string out = "# splinelab export: one line element per curve\n";
    std::size_t next = 1;  // OBJ indices are 1-based and global
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Curve& c = doc.curves[i];
        out += "o curve-" + std::to_string(i) + "\n";
        out += "# kind " + std::string(kindName(c.kind)) + (c.name.empty() ? "" : ", name " + oneLine(c.name)) + "\n";
        for (const FlatVertex& v : points[i]) {
            out += "v ";
            appendShortest(out, v.p.x);
            out += ' ';
            appendShortest(out, v.p.y);
            out += ' ';
            appendShortest(out, v.p.z);
            out += '\n';
        }
        if (points[i].size() >= 2) {
            out += 'l';
            for (std::size_t k = 0; k < points[i].size(); ++k) out += ' ' + std::to_string(next + k);
            out += '\n';
        }
        next += points[i].size();
    }
    return out;
}

std::string exportDocument(const Document& doc, ExportFormat format, const ExportSampling& sampling) {
    if (format == ExportFormat::Svg) return exportSvg(doc, sampling);
    const auto points = exportPoints(doc, sampling);
    switch (format) {
        case ExportFormat::Csv: return exportCsv(doc, points);
        case ExportFormat::Json: return exportJson(doc, points);
        case ExportFormat::Obj: return exportObj(doc, points);
        case ExportFormat::Svg: break;
    }
    return {};
}

}  // namespace splinelab
