// The view mapping as the issue states it: column (x - x0) / (x1 - x0) * W, row (y1 - y) / (y1 - y0) * H.
#include <gtest/gtest.h>

#include "render/view_transform.hpp"

namespace splinelab {
namespace {

TEST(ViewTransform, MatchingAspectMapsTheViewOntoTheImage) {
    const Box2 box{{-2, 1}, {6, 6}};  // 8 x 5, like 1280 x 800
    const ViewTransform v = ViewTransform::fit(box, {1280, 800});
    for (const glm::dvec2 w : {glm::dvec2(-2, 1), glm::dvec2(6, 6), glm::dvec2(0.5, 3.25), glm::dvec2(5.9, 1.1)}) {
        const glm::dvec2 p = v.worldToPixel(w);
        EXPECT_NEAR(p.x, (w.x - -2) / 8 * 1280, 1e-9);
        EXPECT_NEAR(p.y, (6 - w.y) / 5 * 800, 1e-9);
    }
}

TEST(ViewTransform, WiderImageKeepsAspectAndCentres) {
    const ViewTransform v = ViewTransform::fit({{0, 0}, {100, 100}}, {300, 100});
    EXPECT_DOUBLE_EQ(v.scale, 1.0);
    EXPECT_NEAR(v.worldToPixel(glm::dvec2(0, 100)).x, 100, 1e-12);  // 100 px margins left and right
    EXPECT_NEAR(v.worldToPixel(glm::dvec2(100, 0)).x, 200, 1e-12);
    EXPECT_NEAR(v.worldToPixel(glm::dvec2(0, 100)).y, 0, 1e-12);
    const Box2 vis = v.visibleWorld();
    EXPECT_NEAR(vis.min.x, -100, 1e-12);
    EXPECT_NEAR(vis.max.x, 200, 1e-12);
}

TEST(ViewTransform, PixelToWorldInvertsWorldToPixel) {
    const ViewTransform v = ViewTransform::fit({{-3, -7}, {11, 2}}, {640, 480});
    const glm::dvec2 w{1.234, -5.5};
    const glm::dvec2 back = v.pixelToWorld(v.worldToPixel(w));
    EXPECT_NEAR(back.x, w.x, 1e-12);
    EXPECT_NEAR(back.y, w.y, 1e-12);
}

TEST(ViewTransform, ZoomKeepsThePointUnderTheCursor) {
    const ViewTransform v = ViewTransform::fit({{0, 0}, {16, 10}}, {800, 500});
    const glm::dvec2 cursor{123.5, 321.25};
    const glm::dvec2 w = v.pixelToWorld(cursor);
    const ViewTransform z = v.zoomedAbout(cursor, 2.5);
    EXPECT_DOUBLE_EQ(z.scale, v.scale * 2.5);
    EXPECT_NEAR(z.worldToPixel(w).x, cursor.x, 1e-9);
    EXPECT_NEAR(z.worldToPixel(w).y, cursor.y, 1e-9);
}

TEST(ViewTransform, PanMovesTheContentWithTheDrag) {
    const ViewTransform v = ViewTransform::fit({{0, 0}, {16, 10}}, {800, 500});
    const glm::dvec2 w{3, 4};
    const glm::dvec2 before = v.worldToPixel(w), after = v.panned({10, -20}).worldToPixel(w);
    EXPECT_NEAR(after.x - before.x, 10, 1e-9);
    EXPECT_NEAR(after.y - before.y, -20, 1e-9);
}

TEST(ViewTransform, DegenerateViewDoesNotDivideByZero) {
    const ViewTransform v = ViewTransform::fit({{1, 1}, {1, 1}}, {0, 0});
    EXPECT_GT(v.scale, 0);
    EXPECT_EQ(v.size, glm::ivec2(1, 1));
}

// fitInto: the rule applied to a canvas at (X, Y) of size W x H inside a bigger image: column
// X + (x - x0) / (x1 - x0) * W, row Y + (y1 - y) / (y1 - y0) * H when the aspects match.
TEST(ViewTransform, FitIntoACanvasMapsTheViewOntoTheCanvas) {
    const Box2 box{{-2, 1}, {6, 6}};  // 8 x 5
    const PixelRect canvas{{37, 19}, {640, 400}};
    const ViewTransform v = ViewTransform::fitInto(box, canvas);
    for (const glm::dvec2 w : {glm::dvec2(-2, 1), glm::dvec2(6, 6), glm::dvec2(0.5, 3.25), glm::dvec2(5.9, 1.1)}) {
        const glm::dvec2 p = v.worldToPixel(w);
        EXPECT_NEAR(p.x, 37 + (w.x - -2) / 8 * 640, 1e-9);
        EXPECT_NEAR(p.y, 19 + (6 - w.y) / 5 * 400, 1e-9);
        const glm::dvec2 back = v.pixelToWorld(p);
        EXPECT_NEAR(back.x, w.x, 1e-12);
        EXPECT_NEAR(back.y, w.y, 1e-12);
    }
    const Box2 vis = v.visibleWorld();  // the canvas shows the box, nothing of the image around it
    EXPECT_NEAR(vis.min.x, -2, 1e-12);
    EXPECT_NEAR(vis.max.y, 6, 1e-12);
}

TEST(ViewTransform, FitIntoATallCanvasCentresTheBoxInIt) {
    // A 2:1 box in a 200 x 300 canvas at (500, 40): 100 px per unit, the box 200 x 100 px, centred at row 190.
    const ViewTransform v = ViewTransform::fitInto({{0, 0}, {2, 1}}, PixelRect{{500, 40}, {200, 300}});
    EXPECT_DOUBLE_EQ(v.scale, 100);
    EXPECT_NEAR(v.worldToPixel(glm::dvec2(0, 1)).x, 500, 1e-12);
    EXPECT_NEAR(v.worldToPixel(glm::dvec2(2, 0)).x, 700, 1e-12);
    EXPECT_NEAR(v.worldToPixel(glm::dvec2(0, 1)).y, 140, 1e-12);
    EXPECT_NEAR(v.worldToPixel(glm::dvec2(2, 0)).y, 240, 1e-12);
    // The same as render at the canvas's size, shifted by the canvas's corner.
    const ViewTransform r = ViewTransform::fit({{0, 0}, {2, 1}}, {200, 300});
    for (const glm::dvec2 w : {glm::dvec2(0.3, 0.7), glm::dvec2(-5, 9)}) {
        EXPECT_NEAR(v.worldToPixel(w).x, r.worldToPixel(w).x + 500, 1e-9);
        EXPECT_NEAR(v.worldToPixel(w).y, r.worldToPixel(w).y + 40, 1e-9);
    }
    // toPixels is worldToPixel as an affine map.
    const AxisMap m = v.toPixels();
    const Point q = m.apply(Point(0.3, 0.7, 0));
    EXPECT_NEAR(q.x, v.worldToPixel(glm::dvec2(0.3, 0.7)).x, 1e-9);
    EXPECT_NEAR(q.y, v.worldToPixel(glm::dvec2(0.3, 0.7)).y, 1e-9);
}

TEST(ViewTransform, ZoomInACanvasKeepsThePointUnderTheCursor) {
    const ViewTransform v = ViewTransform::fitInto({{0, 0}, {16, 10}}, PixelRect{{0, 19}, {560, 400}});
    const glm::dvec2 cursor{123.5, 321.25};
    const glm::dvec2 w = v.pixelToWorld(cursor);
    const ViewTransform z = v.zoomedAbout(cursor, 2.5);
    EXPECT_NEAR(z.worldToPixel(w).x, cursor.x, 1e-9);
    EXPECT_NEAR(z.worldToPixel(w).y, cursor.y, 1e-9);
}

TEST(ViewTransform, MovedToAnotherCanvasKeepsTheWorldAtItsCentre) {
    const ViewTransform v = ViewTransform::fitInto({{0, 0}, {16, 10}}, PixelRect{{0, 19}, {560, 400}}).zoomedAbout({100, 100}, 3);
    const glm::dvec2 atCentre = v.pixelToWorld(v.canvasCentre());
    const ViewTransform m = v.movedTo(PixelRect{{0, 19}, {900, 700}});
    EXPECT_EQ(m.scale, v.scale);
    EXPECT_NEAR(m.worldToPixel(atCentre).x, 450, 1e-9);
    EXPECT_NEAR(m.worldToPixel(atCentre).y, 19 + 350, 1e-9);
}

}  // namespace
}  // namespace splinelab
