// The editor window's rectangles: menu bar, sidebar, status bar and the canvas they leave.
#include "editor/ui/layout.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab {

double shownSidebarWidth(const EditorLayout& layout, double windowWidth, double scale) {
    const double most = std::max(0.0, windowWidth - std::max(kCanvasMinWidth * scale, kCanvasMinShare * windowWidth));
    return std::clamp(std::min(std::max(layout.sidebarWidth, kSidebarMinWidth) * scale, most), 0.0, std::max(windowWidth, 0.0));
}

LayoutRects layoutWindow(const EditorLayout& layout, const LayoutMetrics& metrics, glm::dvec2 windowSize) {
    const double W = std::max(windowSize.x, 0.0), H = std::max(windowSize.y, 0.0);
    const double top = std::min(metrics.menuBarHeight, H);
    const double bottom = std::max(top, H - metrics.statusBarHeight);
    LayoutRects r;
    r.menuBar = {{0, 0}, {W, top}};
    r.statusBar = {{0, bottom}, {W, H}};
    const double side = layout.sidebarVisible ? shownSidebarWidth(layout, W, metrics.scale) : 0;
    r.canvas = {{0, top}, {W - side, bottom}};
    if (side > 0) {
        r.sidebar = {{W - side, top}, {W, bottom}};
        r.sidebarEdge = {{W - side, top}, {std::min(W, W - side + kSidebarEdgeGrip * metrics.scale), bottom}};
    } else {
        r.sidebar = r.sidebarEdge = {{W, top}, {W, top}};
    }
    return r;
}

void dragSidebarEdge(EditorLayout& layout, double x, double windowWidth, double scale) {
    if (!(scale > 0)) scale = 1;
    layout.sidebarWidth = (windowWidth - x) / scale;
    layout.sidebarWidth = shownSidebarWidth(layout, windowWidth, scale) / scale;
}

PixelRect canvasPixels(const ScreenRect& canvas, glm::dvec2 scale) {
    const glm::ivec2 lo(static_cast<int>(std::lround(canvas.min.x * scale.x)), static_cast<int>(std::lround(canvas.min.y * scale.y)));
    const glm::ivec2 hi(static_cast<int>(std::lround(canvas.max.x * scale.x)), static_cast<int>(std::lround(canvas.max.y * scale.y)));
    return PixelRect{lo, glm::max(hi - lo, glm::ivec2(1))};
}

}  // namespace splinelab
