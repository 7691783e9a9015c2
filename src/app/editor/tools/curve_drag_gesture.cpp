// The curve drag: the curve itself grabbed at a parameter and moved by the least change of its control points
// (curves/curve_drag.hpp), or an interpolating curve's nearest knot; one undo step, Escape puts it back.
#include <limits>

#include "curves/curve_drag.hpp"
#include "curves/joint_modes.hpp"
#include "editor/model/view.hpp"
#include "editor/tools/gesture_steps.hpp"

namespace splinelab {

namespace {

// One step of a curve drag: the points back where they were at the press, then the least change that puts the
// grabbed point on target. A step that would leave a point not finite is not taken.
void moveCurveDragTo(EditorState& s, CurveDrag& g, const Point& target) {
    Curve& c = curveAt(s, g.curve);
    auto restore = [&] {
        for (size_t i : g.touched) c.points[i] = g.before.points[i];
        if (c.jointModes != g.before.jointModes) c.jointModes = g.before.jointModes;
    };
    restore();
    bool ok = finitePoint(target) && dragCurveTo(c, g.t, target);
    for (size_t i : g.touched) ok = ok && finitePoint(c.points[i]);
    if (!ok) restore();
    for (size_t i : g.touched) notePointsOf(s, PointRef{g.curve, static_cast<int>(i), false});
    if (ok) g.changed = true;
}

}  // namespace

// Grabs a curve where it was picked: an approximating kind by the curve itself at the picked t (CurveDrag), an
// interpolating kind by its knot nearest to the press (a drag of that knot alone).
Gesture beginCurveGrab(const EditorState& s, glm::dvec2 pixel, const CurveHit& hit) {
    const Curve& c = s.doc.curves[static_cast<size_t>(hit.curve)];
    if (isInterpolating(c.kind)) {
        const glm::dvec2 w = s.view.pixelToWorld(pixel);
        size_t best = 0;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < c.points.size(); ++i) {
            const double dx = c.points[i].x - w.x, dy = c.points[i].y - w.y, d = dx * dx + dy * dy;
            if (d < bestDistance) bestDistance = d, best = i;
        }
        const PointRef knot{hit.curve, static_cast<int>(best), false};
        return beginPointDrag(s, pixel, knot, {knot});
    }
    CurveDrag g;
    g.curve = hit.curve;
    g.t = hit.t;
    g.startPixel = pixel;
    g.grabbed = curveEval(c, hit.t);
    g.before = c;
    for (const ControlWeight& w : curveDragWeights(c, hit.t)) {
        g.touched.push_back(w.index);
        if (c.kind == CurveKind::BezierSpline)
            if (const auto other = oppositeHandle(c, w.index)) g.touched.push_back(*other);
    }
    return g;
}

void stepCurveDrag(EditorState& s, CurveDrag& g, glm::dvec2 pixel, Modifiers mods) {
    const glm::dvec2 w0 = s.view.pixelToWorld(g.startPixel), w1 = s.view.pixelToWorld(pixel);
    Point target = g.grabbed + Point(w1.x - w0.x, w1.y - w0.y, 0.0);
    if (mods.ctrl) target = snapToGrid(target, gridSnapStep(s.view));
    moveCurveDragTo(s, g, target);
}

void commitCurveDrag(EditorState& s, CurveDrag g) {
    if (!g.changed) return;
    const Curve& now = curveAt(s, g.curve);
    if (now == g.before) return;
    std::vector<DocumentChange> changes;
    if (now.jointModes != g.before.jointModes) {
        changes.push_back(CurveEdit{g.curve, std::move(g.before), now});
    } else {
        for (size_t i : g.touched)
            if (now.points[i] != g.before.points[i])
                changes.push_back(PointEdit{PointRef{g.curve, static_cast<int>(i), false}, g.before.points[i], now.points[i]});
    }
    s.history.record("drag the curve", std::move(changes));
}

void cancelCurveDrag(EditorState& s, const CurveDrag& g) {
    Curve& c = curveAt(s, g.curve);
    for (size_t i : g.touched) c.points[i] = g.before.points[i];
    c.jointModes = g.before.jointModes;
    for (size_t i : g.touched) notePointsOf(s, PointRef{g.curve, static_cast<int>(i), false});
}

}  // namespace splinelab
