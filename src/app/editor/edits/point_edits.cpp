// The edits of points, each one undo step: the arrow keys' nudge, delete, typed positions, weights, handle modes,
// inserting (also by a double-click), appending and raising a Bezier's degree.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "curves/joint_modes.hpp"
#include "editor/edits/edit_steps.hpp"
#include "editor/edits/edits.hpp"
#include "editor/model/curve_edits.hpp"
#include "editor/tools/gesture_steps.hpp"
#include "editor/tools/gestures.hpp"

namespace splinelab {

namespace {

// "0.42 px", "12.3 px", "140 px", "less than 0.01 px": a distance on screen as the status reports it.
std::string pixelsText(double px) {
    if (!(px >= 0.005)) return "less than 0.01 px";
    char buf[32];
    std::snprintf(buf, sizeof buf, px < 10 ? "%.2f px" : px < 100 ? "%.1f px" : "%.0f px", px);
    return buf;
}

}  // namespace

bool recordCurveChange(EditorState& s, int ci, Curve after, std::string label) {
    Curve before = curveAt(s, ci);
    if (before == after) return false;
    curveAt(s, ci) = after;
    if (!sameGeometry(before, after)) noteCurve(s, ci);
    s.history.record(std::move(label), {CurveEdit{ci, std::move(before), std::move(after)}});
    return true;
}

std::string curveLabel(const EditorState& s, int ci) {
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    return c.name.empty() ? "curve " + std::to_string(ci) : c.name;
}

bool nudgeSelection(EditorState& s, glm::dvec2 pixelDelta) {
    if (std::holds_alternative<PointDrag>(s.gesture) || s.focus.selection.points.empty()) return false;
    validateSelection(s);
    PointDrag d = beginPointDrag(s, {0, 0}, s.focus.selection.points.front(), s.focus.selection.points);
    const Point delta(s.view.pixelsToWorld(pixelDelta.x), -s.view.pixelsToWorld(pixelDelta.y), 0.0);
    if (!applyDragDelta(s, d, delta)) {
        setStatus(s, "cannot move there: the curve would be invalid", true);
        return false;
    }
    auto changes = dragChanges(s, d);
    if (changes.empty()) return false;
    s.history.record(pointsLabel("nudge", d.moved.size()), std::move(changes));
    return true;
}

bool deleteSelection(EditorState& s) {
    validateSelection(s);
    if (s.focus.selection.points.empty()) {
        setStatus(s, "nothing selected to delete", true);
        return false;
    }
    std::map<int, std::pair<std::vector<int>, std::vector<int>>> perCurve;  // points, handles
    for (const PointRef& r : s.focus.selection.points)
        (r.handle ? perCurve[r.curve].second : perCurve[r.curve].first).push_back(r.index);
    std::vector<DocumentChange> changes;
    std::string message;
    for (const auto& [ci, which] : perCurve) {
        CurveSpliceResult r = deleteSplice(curveAt(s, ci), which.first, which.second);
        if (!r.splice && !r.curve) {
            setStatus(s, curveLabel(s, ci) + ": " + r.message, true);
            return false;
        }
        message = r.message;
        if (r.shapeChange)  // a bezier-spline's patches merged: the refit is told, as an insertion's shape change is
            message += "; the merged patches refitted as one cubic, within " + pixelsText(*r.shapeChange * s.view.scale) +
                       " of the old curve";
        if (r.splice) changes.push_back(SpliceEdit{ci, std::move(*r.splice)});
        else changes.push_back(CurveEdit{ci, curveAt(s, ci), std::move(*r.curve)});
    }
    for (const DocumentChange& c : changes) {
        applyChange(s.doc, c, true);
        if (const auto* e = std::get_if<SpliceEdit>(&c)) noteEdit(s, spliceSceneEdit(e->curve, e->splice, true));
        else noteCurve(s, std::get<CurveEdit>(c).index);
    }
    s.history.record(perCurve.size() == 1 ? message : "delete points", std::move(changes));
    s.focus.selection.points.clear();
    s.focus.selection.hovered.reset();
    setStatus(s, perCurve.size() == 1 ? message : "points deleted");
    return true;
}

bool setPoint(EditorState& s, const PointRef& ref, const Point& value) {
    if (!refExists(s.doc, ref)) return false;
    Curve c = curveAt(s, ref.curve);
    const size_t i = static_cast<size_t>(ref.index);
    if (ref.handle) {
        if (c.tangents.empty()) c.tangents.assign(c.points.size(), std::nullopt);
        c.tangents[i] = c.dim == 2 ? Point(value.x, value.y, 0.0) : value;
    } else if (c.kind == CurveKind::BezierSpline) {
        moveChainPoint(c, i, value);
    } else {
        c.points[i] = c.dim == 2 ? Point(value.x, value.y, 0.0) : value;
    }
    if (auto problem = savedCurveProblem(c)) {
        setStatus(s, "refused: " + *problem, true);
        return false;
    }
    return recordCurveChange(s, ref.curve, std::move(c), ref.handle ? "edit a gradient" : "edit a point");
}

bool setJointModes(EditorState& s, int curve, const std::vector<size_t>& joints, JointMode mode) {
    if (!validCurveIndex(s, curve)) return false;
    Curve c = curveAt(s, curve);
    if (c.kind != CurveKind::BezierSpline) {
        setStatus(s, "handle modes belong to bezier-spline joints", true);
        return false;
    }
    for (size_t j : joints) setJointMode(c, j, mode);
    const size_t n = joints.size();
    const std::string what = n == 1 ? "joint " + std::to_string(joints.front()) : std::to_string(n) + " joints";
    if (!recordCurveChange(s, curve, std::move(c), "make " + what + " " + std::string(jointModeName(mode)))) {
        setStatus(s, what + ": already " + std::string(jointModeName(mode)));
        return false;
    }
    setStatus(s, what + " " + std::string(jointModeName(mode)));
    return true;
}

bool setSelectedJointModes(EditorState& s, JointMode mode) {
    validateSelection(s);
    std::map<int, std::set<size_t>> perCurve;
    for (const PointRef& r : s.focus.selection.points)
        if (curveAt(s, r.curve).kind == CurveKind::BezierSpline) perCurve[r.curve].insert(jointOfPoint(static_cast<size_t>(r.index)));
    if (perCurve.empty()) {
        setStatus(s, "select a joint or a handle of a bezier-spline to set its handle mode", true);
        return false;
    }
    if (perCurve.size() == 1) {
        const auto& [ci, joints] = *perCurve.begin();
        return setJointModes(s, ci, std::vector<size_t>(joints.begin(), joints.end()), mode);
    }
    std::vector<DocumentChange> changes;
    for (const auto& [ci, joints] : perCurve) {
        Curve c = curveAt(s, ci);
        for (size_t j : joints) setJointMode(c, j, mode);
        if (c == curveAt(s, ci)) continue;
        changes.push_back(CurveEdit{ci, curveAt(s, ci), c});
        curveAt(s, ci) = std::move(c);
        noteCurve(s, ci);
    }
    if (changes.empty()) return false;
    s.history.record("make joints " + std::string(jointModeName(mode)), std::move(changes));
    setStatus(s, "joints " + std::string(jointModeName(mode)));
    return true;
}

bool setWeight(EditorState& s, int curve, int index, double weight) {
    if (!refExists(s.doc, PointRef{curve, index, false})) return false;
    if (curveAt(s, curve).kind != CurveKind::BSpline) {
        setStatus(s, "refused: only bspline control points have weights", true);
        return false;
    }
    if (!std::isfinite(weight) || !(weight > 0)) {
        setStatus(s, "refused: a weight must be a finite number > 0", true);
        return false;
    }
    Curve c = curveAt(s, curve);
    if (c.weights.empty()) {
        if (weight == 1.0) return false;
        c.weights.assign(c.points.size(), 1.0);
    }
    c.weights[static_cast<size_t>(index)] = weight;
    if (std::all_of(c.weights.begin(), c.weights.end(), [](double w) { return w == 1.0; })) c.weights.clear();
    if (auto problem = savedCurveProblem(c)) {
        setStatus(s, "refused: " + *problem, true);
        return false;
    }
    return recordCurveChange(s, curve, std::move(c), "set a weight");
}

bool setTangentDefault(EditorState& s, int curve, int knot) {
    if (!validCurveIndex(s, curve)) return false;
    const int handles[] = {knot};
    CurveEditResult r = deletePoints(curveAt(s, curve), {}, handles);
    if (!r.curve) return false;
    return recordCurveChange(s, curve, std::move(*r.curve), "reset a gradient");
}

bool insertAt(EditorState& s, int curve, double t, std::optional<Point> clicked) {
    if (!validCurveIndex(s, curve)) return false;
    CurveSpliceResult r = insertSpliceAt(curveAt(s, curve), t, clicked);
    const bool done = r.splice || r.curve;
    if (done && r.shapeChange) r.message = "new knot at the click; the split patch moved by up to " +
                                           pixelsText(*r.shapeChange * s.view.scale) +
                                           " (one gradient per knot cannot keep both halves exactly)";
    setStatus(s, r.message, !done);
    if (!done) return false;
    if (r.splice) {  // only the points around the insertion are kept and told to the caches: O(1) in a long chain
        SpliceEdit e{curve, std::move(*r.splice)};
        applySplice(curveAt(s, curve), e.splice, true);
        noteEdit(s, spliceSceneEdit(curve, e.splice, true));
        s.history.record("insert a point", {std::move(e)});
    } else {
        recordCurveChange(s, curve, std::move(*r.curve), "insert a point");
    }
    s.focus.selection.curve = curve;
    s.focus.selection.points.clear();
    if (r.newIndex >= 0) s.focus.selection.points.push_back(PointRef{curve, r.newIndex, false});
    return true;
}

bool raiseCurveDegree(EditorState& s, int curve) {
    if (!validCurveIndex(s, curve)) return false;
    CurveEditResult r = raiseDegree(curveAt(s, curve));
    setStatus(s, r.message, !r.curve);
    if (!r.curve) return false;
    recordCurveChange(s, curve, std::move(*r.curve), "raise the degree");
    validateSelection(s);
    return true;
}

bool appendTo(EditorState& s, int curve, const Point& world) {
    if (!validCurveIndex(s, curve)) return false;
    CurveEditResult r = appendPoint(curveAt(s, curve), world);
    setStatus(s, r.message, !r.curve);
    if (!r.curve) return false;
    recordCurveChange(s, curve, std::move(*r.curve), "append a point");
    s.focus.selection.curve = curve;
    s.focus.selection.points = {PointRef{curve, r.newIndex, false}};
    return true;
}

void doubleClick(EditorState& s, glm::dvec2 pixel) {
    if (std::holds_alternative<BoxSelect>(s.gesture)) s.gesture = NoGesture{};  // the second press's band: a click
    cancelDrag(s);
    PickOptions opt = s.pick;
    opt.preferredCurve = s.focus.selection.curve;
    opt.points = s.style.layers.points;
    opt.handles = s.style.layers.tangents;
    if (s.pickIndex.pick(s.doc.curves, s.view, pixel, opt)) return;
    if (const auto hit = s.pickIndex.pickCurve(s.doc.curves, s.view, pixel, s.pick.radiusPx, s.focus.selection.curve)) {
        const glm::dvec2 w = s.view.pixelToWorld(pixel);
        insertAt(s, hit->curve, hit->t, Point(w.x, w.y, 0.0));
        return;
    }
    if (!validCurveIndex(s, s.focus.selection.curve)) {
        setStatus(s, "select a curve first: a double-click on empty canvas appends a point to it", true);
        return;
    }
    const glm::dvec2 w = s.view.pixelToWorld(pixel);
    appendTo(s, s.focus.selection.curve, Point(w.x, w.y, 0.0));
}

}  // namespace splinelab
