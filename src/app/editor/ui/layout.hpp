// The editor window's layout: a menu bar on top, a status bar at the bottom, a sidebar on the right (its
// width dragged by its left edge, hidden with Tab) and the canvas, the rest, where the view is fitted and
// drawn. Nothing covers the canvas: the panels scroll inside the sidebar. Plain arithmetic on rectangles in
// screen coordinates (the window's, as Dear ImGui places things); canvasPixels converts to framebuffer pixels.
// The fixed sizes below are those of a UI at scale 1; a UI at scale k (UiContext::uiScale: a monitor's content
// scale 2 on X11, where screen coordinates are pixels) has them k times as large, as its font and style are.
#pragma once

#include <glm/vec2.hpp>

#include "curves/point.hpp"
#include "render/view_transform.hpp"

namespace splinelab {

inline constexpr double kSidebarDefaultWidth = 340;  // screen coordinates at scale 1
inline constexpr double kSidebarMinWidth = 220;
inline constexpr double kCanvasMinWidth = 200;       // the sidebar never leaves the canvas narrower (if it can),
inline constexpr double kCanvasMinShare = 0.55;      // nor a smaller share of the window's width
inline constexpr double kSidebarEdgeGrip = 6;        // the width of the draggable edge (at the sidebar's left)

// What the UI decides: the heights of the two bars (Dear ImGui's frame height for the menu bar, already scaled
// with the font) and the UI's scale, by which the fixed sizes above grow.
struct LayoutMetrics {
    double menuBarHeight = 0;
    double statusBarHeight = 0;
    double scale = 1;  // UiContext::uiScale()
};

// What the user chose.
struct EditorLayout {
    bool sidebarVisible = true;                // Tab
    // As last dragged, in screen coordinates at scale 1 (so a window moved to a monitor of another scale keeps
    // its proportions); shown narrower when the window is small.
    double sidebarWidth = kSidebarDefaultWidth;
};

// A rectangle in screen coordinates, y down: min is the top-left corner. Empty when max <= min.
struct ScreenRect {
    glm::dvec2 min{0, 0}, max{0, 0};
    glm::dvec2 size() const { return max - min; }
    bool contains(glm::dvec2 p) const { return p.x >= min.x && p.y >= min.y && p.x <= max.x && p.y <= max.y; }
    bool operator==(const ScreenRect&) const = default;
};

struct LayoutRects {
    ScreenRect menuBar, sidebar, statusBar, canvas;  // sidebar: empty when hidden
    ScreenRect sidebarEdge;                          // where a drag resizes the sidebar (empty when hidden)
};

// The sidebar's width as shown in a window this wide at this UI scale: the chosen width, at least
// kSidebarMinWidth (both times scale), at most what leaves kCanvasMinWidth (times scale) and kCanvasMinShare of
// the width to the canvas (and never more than the window).
double shownSidebarWidth(const EditorLayout& layout, double windowWidth, double scale);
// The four rectangles of a window of this size (screen coordinates). They tile the window: menu bar over
// sidebar and canvas side by side, status bar under them.
LayoutRects layoutWindow(const EditorLayout& layout, const LayoutMetrics& metrics, glm::dvec2 windowSize);
// A drag of the sidebar's edge to screen column x: the sidebar then reaches from x to the window's right edge
// (clamped as shownSidebarWidth clamps it at this scale).
void dragSidebarEdge(EditorLayout& layout, double x, double windowWidth, double scale);
// The canvas in framebuffer pixels (scale: framebuffer pixels per screen coordinate), edges rounded to whole
// pixels, at least 1 x 1.
PixelRect canvasPixels(const ScreenRect& canvas, glm::dvec2 scale);

}  // namespace splinelab
