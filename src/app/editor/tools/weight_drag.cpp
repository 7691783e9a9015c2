// The weight drag: Alt+drag up or down on a bspline's control point scales its weight exponentially (NURBS);
// one undo step, Escape puts the curve back.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor/model/curve_edits.hpp"
#include "editor/tools/gesture_steps.hpp"

namespace splinelab {

WeightDrag beginWeightDrag(const EditorState& s, const PointRef& ref, glm::dvec2 pixel) {
    const Curve& c = s.doc.curves[static_cast<size_t>(ref.curve)];
    return WeightDrag{ref.curve, ref.index, pixel, c, weightOf(c, static_cast<size_t>(ref.index)), false};
}

// One step of a weight drag: the weight at the press times e^(pixels dragged up / kWeightDragPixelsPerE), within
// [kMinDraggedWeight, kMaxDraggedWeight]. Only that weight changes, so the renderer re-flattens what a move of the
// point would (its p + 1 spans).
void stepWeightDrag(EditorState& s, WeightDrag& g, glm::dvec2 pixel) {
    Curve& c = curveAt(s, g.curve);
    const double w = std::clamp(g.startWeight * std::exp((g.startPixel.y - pixel.y) / kWeightDragPixelsPerE),
                                kMinDraggedWeight, kMaxDraggedWeight);
    if (c.weights.empty()) c.weights.assign(c.points.size(), 1.0);
    const size_t i = static_cast<size_t>(g.index);
    if (c.weights[i] == w) return;
    c.weights[i] = w;
    g.changed = true;
    notePointsOf(s, PointRef{g.curve, g.index, false});
    char text[64];
    std::snprintf(text, sizeof text, "weight of P%d: %.6g", g.index, w);
    setStatus(s, text);
}

void commitWeightDrag(EditorState& s, WeightDrag g) {
    const Curve& now = curveAt(s, g.curve);
    if (!g.changed || now == g.before) return;
    s.history.record("drag a weight", {CurveEdit{g.curve, std::move(g.before), now}});
}

void cancelWeightDrag(EditorState& s, WeightDrag g) {
    curveAt(s, g.curve) = std::move(g.before);
    notePointsOf(s, PointRef{g.curve, g.index, false});
}

}  // namespace splinelab
