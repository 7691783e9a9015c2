// The SVG exporter: each curve as one <path> of exact line, quadratic and cubic Bezier commands where the
// curve has such a form, a polyline otherwise. y is flipped in the coordinates (svg_y = view.max.y - y),
// not with a transform, so that the path data is what a reader of the file sees.
#include <algorithm>
#include <cmath>

#include "curves/bezier.hpp"
#include "io/export.hpp"
#include "io/number_format.hpp"

namespace splinelab {
namespace {

inline constexpr double kPictureLongSide = 1000;  // px
inline constexpr double kStrokePx = 2;
inline constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};

// XML text or attribute content: the five special characters escaped, and the control characters that
// XML 1.0 cannot carry at all replaced by U+FFFD.
std::string xmlEscape(const std::string& s) {
    std::string r;
    r.reserve(s.size());
    for (const char ch : s) {
        const auto u = static_cast<unsigned char>(ch);
        switch (ch) {
            case '&': r += "&amp;"; break;
            case '<': r += "&lt;"; break;
            case '>': r += "&gt;"; break;
            case '"': r += "&quot;"; break;
            case '\'': r += "&apos;"; break;
            default:
                if (u < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') r += "\xEF\xBF\xBD";
                else r += ch;
        }
    }
    return r;
}

struct SvgCoords {
    double flipY;  // view.max.y
    void append(std::string& out, const Point& p) const {
        appendShortest(out, p.x);
        out += ',';
        appendShortest(out, flipY - p.y);
    }
};

// The pieces as SVG can draw them exactly: polynomial ones of degree 1 to 3, a bspline's elevated to cubics (issue
// 12: its path is C commands only, whatever its degree up to 3). A rational piece (NURBS) has no such form.
std::vector<BezierPiece> svgPieces(const Curve& c) {
    std::vector<BezierPiece> pieces = curveBezierPieces(c);
    if (c.kind == CurveKind::BSpline)
        for (BezierPiece& b : pieces)
            while (b.weights.empty() && b.ctrl.size() >= 2 && b.ctrl.size() < 4) b.ctrl = bezierElevate(b.ctrl);
    return pieces;
}

std::string pathData(const Curve& c, const ExportSampling& sampling, double tolerance, const SvgCoords& xy) {
    const std::vector<BezierPiece> pieces = svgPieces(c);
    const bool exact = !pieces.empty() && std::all_of(pieces.begin(), pieces.end(), [](const BezierPiece& b) {
        return b.weights.empty() && b.ctrl.size() >= 2 && b.ctrl.size() <= 4;
    });
    std::string d;
    if (exact) {
        for (std::size_t j = 0; j < pieces.size(); ++j) {
            const std::vector<Point>& q = pieces[j].ctrl;
            // Pieces chain end to start; a new M only if one does not (it should not happen).
            if (j == 0 || pieces[j - 1].ctrl.back() != q.front()) {
                if (!d.empty()) d += ' ';
                d += 'M';
                xy.append(d, q.front());
            }
            d += q.size() == 2 ? " L" : q.size() == 3 ? " Q" : " C";
            for (std::size_t k = 1; k < q.size(); ++k) {
                if (k > 1) d += ' ';
                xy.append(d, q[k]);
            }
        }
    } else {
        const std::vector<FlatVertex> poly = sampling.samples >= 2 ? sampleCurve(c, sampling.samples) : flattenCurve(c, tolerance);
        for (std::size_t k = 0; k < poly.size(); ++k) {
            d += k == 0 ? "M" : k == 1 ? " L" : " ";
            xy.append(d, poly[k].p);
        }
    }
    if (c.closed && !d.empty()) d += " Z";  // only the kinds that can be closed are (curveProblem)
    return d;
}

}  // namespace

std::string exportSvg(const Document& doc, const ExportSampling& sampling) {
    const Box2 view = effectiveView(doc);
    const double w = view.max.x - view.min.x, h = view.max.y - view.min.y;
    const double scale = kPictureLongSide / std::max(w, h);  // px per world unit
    const double tolerance = exportTolerance(doc, sampling);
    const SvgCoords xy{view.max.y};

    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"";
    appendShortest(out, std::max(1.0, std::round(w * scale)));
    out += "\" height=\"";
    appendShortest(out, std::max(1.0, std::round(h * scale)));
    out += "\" viewBox=\"";
    appendShortest(out, view.min.x);
    out += " 0 ";
    appendShortest(out, w);
    out += ' ';
    appendShortest(out, h);
    out += "\">\n";
    out += "<!-- splinelab export: y up in the document, flipped here as svg_y = ";
    appendShortest(out, view.max.y);
    out += " - y -->\n";
    for (std::size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        out += "<path id=\"curve-" + std::to_string(i) + "\" class=\"" + std::string(kindName(c.kind)) + "\"";
        out += " fill=\"none\" stroke=\"";
        out += kPalette[i % std::size(kPalette)];
        out += "\" stroke-width=\"";
        appendShortest(out, kStrokePx / scale);
        out += "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
        if (c.hidden) out += " visibility=\"hidden\"";
        out += " d=\"" + pathData(c, sampling, tolerance, xy) + "\">";
        if (!c.name.empty()) out += "<title>" + xmlEscape(c.name) + "</title>";
        out += "</path>\n";
    }
    out += "</svg>\n";
    return out;
}

}  // namespace splinelab
