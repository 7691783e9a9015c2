// The editor's view: fitted to the canvas by render's rule, zoomed about a pixel, panned; the grid it snaps to.
#include "editor/model/view.hpp"

#include <algorithm>
#include <cmath>

#include "curves/patches.hpp"

namespace splinelab {

Box2 viewToFit(const EditorState& s) {
    const Box2 view = effectiveView(s.doc);
    glm::dvec2 lo = view.min, hi = view.max;
    bool grown = false;
    auto hold = [&](const Point& p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
        if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y) return;
        lo = glm::min(lo, glm::dvec2(p.x, p.y));
        hi = glm::max(hi, glm::dvec2(p.x, p.y));
        grown = true;
    };
    for (const Curve& c : s.doc.curves) {
        if (c.hidden) continue;
        if (s.style.layers.tangents && c.kind == CurveKind::Hermite && !curveProblem(c))
            for (const Point& h : knotHandles(c)) hold(h);
    }
    if (!grown) return view;
    const double margin = 0.05 * std::max(hi.x - lo.x, hi.y - lo.y);
    return Box2{lo - margin, hi + margin};
}

void fitView(EditorState& s) {
    s.view = ViewTransform::fitInto(viewToFit(s), s.view.canvas());
    s.viewFollowsDocument = true;
}

void setCanvas(EditorState& s, PixelRect canvas) {
    canvas.size = glm::max(canvas.size, glm::ivec2(1));
    if (canvas == s.view.canvas()) return;
    s.view = s.view.movedTo(canvas);
    if (s.viewFollowsDocument) fitView(s);
}

void zoomAt(EditorState& s, glm::dvec2 pixel, double factor) {
    if (!(factor > 0) || !std::isfinite(factor)) return;
    const ViewTransform v = s.view.zoomedAbout(pixel, factor);
    if (!(v.scale > 1e-200 && v.scale < 1e200) || !std::isfinite(v.center.x) || !std::isfinite(v.center.y)) return;
    s.view = v;
    s.viewFollowsDocument = false;
}

void panBy(EditorState& s, glm::dvec2 pixelDelta) {
    const ViewTransform v = s.view.panned(pixelDelta);
    if (!std::isfinite(v.center.x) || !std::isfinite(v.center.y)) return;
    s.view = v;
    s.viewFollowsDocument = false;
}

void advanceAnimation(EditorState& s, double seconds) {
    if (!s.playing || !(seconds > 0)) return;
    s.focus.mu = std::fmod(s.focus.mu + seconds * s.playSpeed, 1.0);
}

double gridSnapStep(const ViewTransform& view) { return gridSpacing(view).snapStep(); }

bool labelsShownByDefault(const Document& doc) {
    size_t points = 0;
    for (const Curve& c : doc.curves) points += c.points.size();
    return points <= kLabelsByDefaultMaxPoints;
}

}  // namespace splinelab
