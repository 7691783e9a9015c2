// The readout of the curve under the cursor: a pick, then the measurements at the picked parameter.
#include "editor/readouts/cursor_readout.hpp"

#include <cmath>
#include <cstdio>

#include "editor/model/picking.hpp"

namespace splinelab {

namespace {

// The arc-length table is the state's, kept per version of the curve: a frame integrates one piece, not the curve.
CursorReadout readoutOf(const EditorState& s, int index, double t) {
    const CurveLengthCache::Table& table = s.readoutLengths.of(s.doc.curves, index);
    return CursorReadout{index, curveFactsAt(table.pieces, table.length, t)};
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string vector(const Point& p, int dim) {
    return '(' + number(p.x) + ", " + number(p.y) + (dim == 3 ? ", " + number(p.z) : std::string()) + ")";
}

}  // namespace

std::optional<CursorReadout> curveReadoutAt(const EditorState& s, glm::dvec2 pixel) {
    // The editor's index answers as pickCurve does, searching only the chunks near the pixel.
    const auto hit = s.pickIndex.pickCurve(s.doc.curves, s.view, pixel, s.pick.radiusPx, s.focus.selection.curve);
    if (!hit) return std::nullopt;
    return readoutOf(s, hit->curve, hit->t);
}

std::optional<CursorReadout> cursorReadout(const EditorState& s) {
    const auto* drag = std::get_if<CurveDrag>(&s.gesture);
    if (drag && drag->curve >= 0 && drag->curve < static_cast<int>(s.doc.curves.size())) return readoutOf(s, drag->curve, drag->t);
    if (!s.cursorPixel) return std::nullopt;
    return curveReadoutAt(s, *s.cursorPixel);
}

std::string readoutText(const CursorReadout& r, int dim) {
    const CurvePointFacts& f = r.facts;
    return "curve " + std::to_string(r.curve) + "  t " + number(f.t) + "  " + vector(f.point, dim) + "  tangent " +
           vector(f.tangent, dim) + "  curvature " + (std::isnan(f.curvature) ? std::string("-") : number(f.curvature)) +
           "  length " + number(f.arcLength);
}

}  // namespace splinelab
