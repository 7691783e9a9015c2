// The rubber band: dragged from empty canvas, it selects the points inside it as it moves (added to those selected
// before with Shift); Escape gives the selection back as it was before the press.
#include <set>

#include "editor/tools/gesture_steps.hpp"

namespace splinelab {

bool boxIsBigEnough(const BoxSelect& b) {
    const glm::dvec2 d = glm::abs(b.currentPixel - b.startPixel);
    return d.x >= kBoxSelectMinPx || d.y >= kBoxSelectMinPx;
}

namespace {

// The rubber band's selection: its base, and every knot and control point of a visible curve inside the band
// (when the points are shown). Handles are not taken: they travel with their knots.
void selectInBox(EditorState& s, const BoxSelect& b) {
    auto& sel = s.focus.selection.points;
    sel = b.base;
    if (!boxIsBigEnough(b) || !s.style.layers.points) return;
    const glm::dvec2 w0 = s.view.pixelToWorld(b.startPixel), w1 = s.view.pixelToWorld(b.currentPixel);
    const glm::dvec2 lo = glm::min(w0, w1), hi = glm::max(w0, w1);
    std::set<std::pair<int, int>> already;
    for (const PointRef& r : b.base)
        if (!r.handle) already.insert({r.curve, r.index});
    for (size_t ci = 0; ci < s.doc.curves.size(); ++ci) {
        const Curve& c = s.doc.curves[ci];
        if (c.hidden) continue;
        for (size_t i = 0; i < c.points.size(); ++i) {
            const Point& p = c.points[i];
            if (p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y) continue;
            if (!already.empty() && already.count({static_cast<int>(ci), static_cast<int>(i)})) continue;
            sel.push_back(PointRef{static_cast<int>(ci), static_cast<int>(i), false});
        }
    }
}

}  // namespace

BoxSelect beginBoxSelect(EditorState& s, glm::dvec2 pixel, Modifiers mods) {
    const Selection before = s.focus.selection;
    if (!mods.shift) s.focus.selection.points.clear();
    return BoxSelect{pixel, pixel, s.focus.selection.points, before};
}

void stepBoxSelect(EditorState& s, BoxSelect& b, glm::dvec2 pixel) {
    b.currentPixel = pixel;
    selectInBox(s, b);
}

void cancelBoxSelect(EditorState& s, const BoxSelect& b) {
    s.focus.selection = b.beforePress;
    validateSelection(s);
}

std::optional<std::pair<glm::dvec2, glm::dvec2>> selectionBox(const EditorState& s) {
    const auto* b = std::get_if<BoxSelect>(&s.gesture);
    if (!b || !boxIsBigEnough(*b)) return std::nullopt;
    return std::pair{glm::min(b->startPixel, b->currentPixel), glm::max(b->startPixel, b->currentPixel)};
}

}  // namespace splinelab
