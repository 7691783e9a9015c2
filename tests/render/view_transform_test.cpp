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

}  // namespace
}  // namespace splinelab
