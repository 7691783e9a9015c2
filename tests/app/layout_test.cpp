// The editor window's layout: the bars and the sidebar tile the window, the canvas is what they leave, and the
// view is fitted into the canvas by render's rule (issue 11: nothing covers the canvas).
#include <gtest/gtest.h>

#include "editor/files/document_files.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/model/view.hpp"
#include "editor/ui/layout.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

constexpr LayoutMetrics kBars{19, 21};

Curve hermite3() { return test::makeCurve(CurveKind::Hermite, {Point(100, 100, 0), Point(400, 400, 0), Point(700, 150, 0)}, "h"); }

TEST(EditorLayout, TheBarsAndTheSidebarTileTheWindowAroundTheCanvas) {
    for (const glm::dvec2 window : {glm::dvec2(900, 600), glm::dvec2(1600, 1000), glm::dvec2(1400, 900)}) {
        const EditorLayout layout;
        const LayoutRects r = layoutWindow(layout, kBars, window);
        EXPECT_EQ(r.menuBar, (ScreenRect{{0, 0}, {window.x, 19}}));
        EXPECT_EQ(r.statusBar, (ScreenRect{{0, window.y - 21}, window}));
        EXPECT_EQ(r.sidebar, (ScreenRect{{window.x - kSidebarDefaultWidth, 19}, {window.x, window.y - 21}}));
        EXPECT_EQ(r.canvas, (ScreenRect{{0, 19}, {window.x - kSidebarDefaultWidth, window.y - 21}}));
        // The areas add up to the window's: nothing overlaps, nothing is left over.
        auto area = [](const ScreenRect& a) { return a.size().x * a.size().y; };
        EXPECT_DOUBLE_EQ(area(r.menuBar) + area(r.statusBar) + area(r.sidebar) + area(r.canvas), window.x * window.y);
    }
}

TEST(EditorLayout, HiddenSidebarGivesTheCanvasTheWholeWidth) {
    EditorLayout layout;
    layout.sidebarVisible = false;
    const LayoutRects r = layoutWindow(layout, kBars, {800, 540});
    EXPECT_EQ(r.canvas, (ScreenRect{{0, 19}, {800, 519}}));
    EXPECT_EQ(r.sidebar.size().x, 0);
    EXPECT_EQ(r.sidebarEdge.size().x, 0);
}

TEST(EditorLayout, DraggingTheEdgeSetsTheWidthWithinLimits) {
    EditorLayout layout;
    dragSidebarEdge(layout, 1000, 1600, 1);  // the edge to column 1000: the sidebar is 600 wide
    EXPECT_DOUBLE_EQ(layout.sidebarWidth, 600);
    EXPECT_EQ(layoutWindow(layout, kBars, {1600, 1000}).canvas.max.x, 1000);
    dragSidebarEdge(layout, 1590, 1600, 1);  // too narrow: the least width
    EXPECT_DOUBLE_EQ(layout.sidebarWidth, kSidebarMinWidth);
    dragSidebarEdge(layout, 10, 1600, 1);  // too wide: the canvas keeps its least share of the width
    EXPECT_DOUBLE_EQ(layout.sidebarWidth, 1600 * (1 - kCanvasMinShare));
    // A wide sidebar in a window made smaller: shown narrower, the canvas keeps its least width.
    layout.sidebarWidth = 800;
    EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, 900, 1), 900 * (1 - kCanvasMinShare));
    EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, 400, 1), 400 * (1 - kCanvasMinShare));  // below its least: the canvas wins
    EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, 100, 1), 0);  // a tiny window: all canvas
}

// A UI at scale 2 (Xft.dpi 192 on X11): the sidebar's widths and its edge's grip are twice scale 1's in screen
// coordinates, within the same limits of the window; a dragged width is kept at scale 1.
TEST(EditorLayout, AtScaleTwoTheSidebarIsTwiceAsWideWithinTheWindow) {
    const LayoutMetrics bars2{38, 42, 2};
    const LayoutRects r = layoutWindow(EditorLayout{}, bars2, {2800, 1800});
    EXPECT_EQ(r.sidebar, (ScreenRect{{2800 - 2 * 340, 38}, {2800, 1800 - 42}}));
    EXPECT_EQ(r.sidebarEdge, (ScreenRect{{2800 - 2 * 340, 38}, {2800 - 2 * 340 + 2 * 6, 1800 - 42}}));
    EditorLayout layout;
    for (const double window : {1600.0, 2000.0, 2800.0})  // wide enough for both: exactly twice
        EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, window, 2), 2 * shownSidebarWidth(layout, window, 1)) << window;
    // 1000 wide: 680 would leave the canvas 320 < 0.55 x 1000; the canvas keeps 550, the sidebar 450.
    EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, 1000, 2), 450);
    // 700 wide: the canvas's least width, 2 x 200 = 400, beats 0.55 x 700 = 385: the sidebar gets 300 (at scale 1
    // the share wins: 315).
    EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, 700, 2), 300);
    EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, 700, 1), 315);
    EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, 300, 2), 0);  // 300 - 400 < 0: all canvas
    // The least width is 2 x 220: a drag to 100 px from the right edge keeps 440, stored as 220 at scale 1.
    dragSidebarEdge(layout, 2700, 2800, 2);
    EXPECT_DOUBLE_EQ(layout.sidebarWidth, kSidebarMinWidth);
    EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, 2800, 2), 440);
    dragSidebarEdge(layout, 2000, 2800, 2);  // 800 px at scale 2: 400 at scale 1, 400 px on a scale-1 monitor
    EXPECT_DOUBLE_EQ(layout.sidebarWidth, 400);
    EXPECT_DOUBLE_EQ(shownSidebarWidth(layout, 2800, 1), 400);
}

TEST(EditorLayout, CanvasPixelsScaleAndRound) {
    const PixelRect p = canvasPixels(ScreenRect{{0, 19.4}, {560.6, 579}}, {2, 2});
    EXPECT_EQ(p.origin, glm::ivec2(0, 39));
    EXPECT_EQ(p.size, glm::ivec2(1121, 1119));
    EXPECT_EQ(canvasPixels(ScreenRect{{5, 5}, {5, 5}}, {1, 1}).size, glm::ivec2(1, 1));
}

// The view of an editor is render's view of the canvas, shifted to the canvas's corner: every point of the
// document lands inside the canvas, none under the sidebar or a bar.
TEST(EditorLayout, FitPutsTheDocumentsViewInsideTheCanvas) {
    EditorState s = test::stateWith({hermite3()});  // view [0, 800] x [0, 600]
    const LayoutRects r = layoutWindow(EditorLayout{}, kBars, {900, 600});
    const PixelRect canvas = canvasPixels(r.canvas, {1, 1});
    setCanvas(s, canvas);
    EXPECT_EQ(s.view, ViewTransform::fitInto(Box2{{0, 0}, {800, 600}}, canvas));
    // 560 x 560 canvas for an 800 x 600 view: 0.7 px per unit, the view 560 x 420 centred vertically.
    EXPECT_DOUBLE_EQ(s.view.scale, 0.7);
    const glm::dvec2 corner = s.view.worldToPixel(glm::dvec2(0, 600));
    EXPECT_NEAR(corner.x, 0, 1e-9);
    EXPECT_NEAR(corner.y, 19 + (560 - 420) / 2.0, 1e-9);
    for (const Point& p : s.doc.curves[0].points) EXPECT_TRUE(canvas.contains(s.view.worldToPixel(p)));
}

TEST(EditorLayout, ZoomedViewKeepsItsScaleWhenTheSidebarMoves) {
    EditorState s = test::stateWith({hermite3()});
    setCanvas(s, PixelRect{{0, 19}, {560, 560}});
    zoomAt(s, {200, 200}, 2);
    const double scale = s.view.scale;
    const glm::dvec2 centreWorld = s.view.pixelToWorld(s.view.canvasCentre());
    setCanvas(s, PixelRect{{0, 19}, {800, 560}});  // the sidebar hidden: more canvas, the same zoom
    EXPECT_EQ(s.view.scale, scale);
    EXPECT_NEAR(s.view.worldToPixel(centreWorld).x, 400, 1e-9);
    fitView(s);  // F: the document's view in the new canvas
    EXPECT_EQ(s.view, ViewTransform::fitInto(Box2{{0, 0}, {800, 600}}, PixelRect{{0, 19}, {800, 560}}));
}

// A handle's diamond outside the document's view (lecture stop 9: knot (14, 7), gradient (12, 18), the diamond
// at (18, 13)) grows the box fitted, so that it is on the canvas, not under the sidebar.
TEST(EditorLayout, FitHoldsAHandleOutsideTheView) {
    Curve h = test::makeCurve(CurveKind::Hermite, {Point(2, 2, 0), Point(14, 7, 0)});
    h.tangents = {Point(9, 21, 0), Point(12, 18, 0)};
    Document doc;
    doc.view = Box2{{0, 0}, {16, 10}};
    doc.curves = {h};
    EditorState s = makeEditorState(doc, "", PixelRect{{0, 19}, {560, 562}});
    const Box2 fit = viewToFit(s);
    // The union of the view and the diamonds at (2 + 3, 2 + 7) and (14 + 4, 7 + 6), with 5% of 18 around it.
    EXPECT_NEAR(fit.min.x, 0 - 0.9, 1e-12);
    EXPECT_NEAR(fit.min.y, 0 - 0.9, 1e-12);
    EXPECT_NEAR(fit.max.x, 18 + 0.9, 1e-12);
    EXPECT_NEAR(fit.max.y, 13 + 0.9, 1e-12);
    EXPECT_TRUE(s.view.canvas().contains(s.view.worldToPixel(glm::dvec2(18, 13))));
    s.style.layers.tangents = false;  // no diamonds drawn: the document's view, as render fits it
    EXPECT_EQ(viewToFit(s), (Box2{{0, 0}, {16, 10}}));
}

}  // namespace
}  // namespace splinelab
