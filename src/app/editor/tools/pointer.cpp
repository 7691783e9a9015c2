// The pointer on the canvas: a press begins a gesture (EditorState::gesture), a move steps it or updates the hover,
// a release commits it, and cancelDrag cancels it; what each gesture does is in its own file (gesture_steps.hpp).
#include <algorithm>

#include "curves/joint_modes.hpp"
#include "editor/tools/gesture_steps.hpp"

namespace splinelab {

namespace {

// What a press or the hover picks: the selected curve's points first, the points and handles as they are shown.
PickOptions pickOptions(const EditorState& s) {
    PickOptions opt = s.pick;
    opt.preferredCurve = s.focus.selection.curve;
    opt.points = s.style.layers.points;
    opt.handles = s.style.layers.tangents;
    return opt;
}

}  // namespace

void pointerDown(EditorState& s, glm::dvec2 pixel, Modifiers mods) {
    if (std::holds_alternative<BoxSelect>(s.gesture)) s.gesture = NoGesture{};
    if (gestureInProgress(s)) pointerUp(s);  // a release the window did not see
    auto& sel = s.focus.selection.points;
    if (const auto ref = s.pickIndex.pick(s.doc.curves, s.view, pixel, pickOptions(s))) {
        const bool selected = isSelected(s, *ref);
        if (mods.shift) {
            if (selected) sel.erase(std::find(sel.begin(), sel.end(), *ref));
            else sel.push_back(*ref);
        } else if (!selected) {
            sel = {*ref};
        }
        s.focus.selection.curve = ref->curve;
        if (mods.alt && !ref->handle && curveAt(s, ref->curve).kind == CurveKind::BSpline) {
            sel = {*ref};
            s.gesture = beginWeightDrag(s, *ref, pixel);
            return;
        }
        if (mods.alt) setStatus(s, "Alt+drag sets the weight of a bspline's control point; this point's curve has none");
        if (isSelected(s, *ref)) s.gesture = beginPointDrag(s, pixel, *ref, s.focus.selection.points);
        return;
    }
    if (const auto hit = s.pickIndex.pickCurve(s.doc.curves, s.view, pixel, s.pick.radiusPx, s.focus.selection.curve)) {
        if (!mods.shift || hit->curve != s.focus.selection.curve) sel.clear();
        s.focus.selection.curve = hit->curve;
        if (!mods.shift) s.gesture = beginCurveGrab(s, pixel, *hit);
        return;
    }
    s.gesture = beginBoxSelect(s, pixel, mods);
}

void pointerMove(EditorState& s, glm::dvec2 pixel, Modifiers mods) {
    s.cursorPixel = pixel;
    std::visit(
        [&](auto& g) {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, PointDrag>) stepPointDrag(s, g, pixel, mods);
            else if constexpr (std::is_same_v<G, CurveDrag>) stepCurveDrag(s, g, pixel, mods);
            else if constexpr (std::is_same_v<G, WeightDrag>) stepWeightDrag(s, g, pixel);
            else if constexpr (std::is_same_v<G, BoxSelect>) stepBoxSelect(s, g, pixel);
            else s.focus.selection.hovered = s.pickIndex.pick(s.doc.curves, s.view, pixel, pickOptions(s));
        },
        s.gesture);
}

void pointerUp(EditorState& s) {
    Gesture g = std::exchange(s.gesture, NoGesture{});
    std::visit(
        [&](auto& gesture) {
            using G = std::decay_t<decltype(gesture)>;
            if constexpr (std::is_same_v<G, PointDrag>) commitPointDrag(s, gesture);
            else if constexpr (std::is_same_v<G, CurveDrag>) commitCurveDrag(s, std::move(gesture));
            else if constexpr (std::is_same_v<G, WeightDrag>) commitWeightDrag(s, std::move(gesture));
            // a rubber band made its selection as it moved; no gesture: nothing to end
        },
        g);
}

void cancelDrag(EditorState& s) {
    Gesture g = std::exchange(s.gesture, NoGesture{});
    std::visit(
        [&](auto& gesture) {
            using G = std::decay_t<decltype(gesture)>;
            if constexpr (std::is_same_v<G, PointDrag>) cancelPointDrag(s, gesture);
            else if constexpr (std::is_same_v<G, CurveDrag>) cancelCurveDrag(s, gesture);
            else if constexpr (std::is_same_v<G, WeightDrag>) cancelWeightDrag(s, std::move(gesture));
            else if constexpr (std::is_same_v<G, BoxSelect>) cancelBoxSelect(s, gesture);
        },
        g);
}

bool gestureInProgress(const EditorState& s) { return !std::holds_alternative<NoGesture>(s.gesture); }

void selectAll(EditorState& s) {
    cancelDrag(s);
    auto& sel = s.focus.selection.points;
    sel.clear();
    for (size_t ci = 0; ci < s.doc.curves.size(); ++ci) {
        const Curve& c = s.doc.curves[ci];
        if (c.hidden) continue;
        for (size_t i = 0; i < c.points.size(); ++i) sel.push_back(PointRef{static_cast<int>(ci), static_cast<int>(i), false});
    }
    setStatus(s, sel.empty() ? "nothing to select: every curve is hidden" : pointsLabel("selected", sel.size()));
}

std::optional<JointRef> jointUnder(EditorState& s, glm::dvec2 pixel) {
    const auto ref = s.pickIndex.pick(s.doc.curves, s.view, pixel, pickOptions(s));
    if (!ref || ref->handle || curveAt(s, ref->curve).kind != CurveKind::BezierSpline) return std::nullopt;
    const JointRef j{ref->curve, jointOfPoint(static_cast<size_t>(ref->index))};
    s.focus.selection.curve = j.curve;
    s.focus.selection.points = {PointRef{j.curve, static_cast<int>(3 * j.joint), false}};
    return j;
}

}  // namespace splinelab
