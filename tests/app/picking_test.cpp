// Picking in pixels: the nearest point within the radius, the selected curve's first, handles, hidden curves,
// and the nearest place on a curve.
#include <gtest/gtest.h>

#include "app/editor/curve_edits.hpp"
#include "app/editor/picking.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::px;

ViewTransform unitView() { return ViewTransform::fit(Box2{{0, 0}, {800, 600}}, {800, 600}); }

TEST(PickPoint, NearestWithinRadius) {
    const std::vector<Curve> curves{
        makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(110, 100, 0), Point(400, 300, 0)})};
    const ViewTransform v = unitView();
    PickOptions o;
    o.radiusPx = 8;
    auto r = pickPoint(curves, v, px(103, 101), o);
    ASSERT_TRUE(r);
    EXPECT_EQ(*r, (PointRef{0, 0, false}));
    r = pickPoint(curves, v, px(107, 100), o);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->index, 1);
    EXPECT_FALSE(pickPoint(curves, v, px(100, 109), o));  // 9 px away
    EXPECT_TRUE(pickPoint(curves, v, px(100, 108), o));   // on the radius
}

TEST(PickPoint, TheSelectedCurveComesFirst) {
    const std::vector<Curve> curves{makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(300, 100, 0)}),
                                    makeCurve(CurveKind::Bezier, {Point(105, 100, 0), Point(300, 300, 0)})};
    const ViewTransform v = unitView();
    PickOptions o;
    EXPECT_EQ(pickPoint(curves, v, px(101, 100), o)->curve, 0);  // nearest
    o.preferredCurve = 1;
    EXPECT_EQ(pickPoint(curves, v, px(101, 100), o)->curve, 1);  // selected, 4 px away, still within the radius
    EXPECT_EQ(pickPoint(curves, v, px(300, 101), o)->curve, 0);  // the selected curve has nothing here
}

TEST(PickPoint, HiddenCurvesAreNotPicked) {
    std::vector<Curve> curves{makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(300, 100, 0)})};
    curves[0].hidden = true;
    EXPECT_FALSE(pickPoint(curves, unitView(), px(100, 100), PickOptions{}));
}

TEST(PickPoint, HermiteHandles) {
    Curve c = makeCurve(CurveKind::Hermite, {Point(100, 100, 0), Point(400, 100, 0)});
    c.tangents = {Point(150, 60, 0), Point(0, 0, 0)};  // handle of knot 0 at (150, 120); knot 1's on the knot
    const std::vector<Curve> curves{c};
    PickOptions o;
    auto r = pickPoint(curves, unitView(), px(151, 121), o);
    ASSERT_TRUE(r);
    EXPECT_EQ(*r, (PointRef{0, 0, true}));
    r = pickPoint(curves, unitView(), px(400, 100), o);
    ASSERT_TRUE(r);
    EXPECT_EQ(*r, (PointRef{0, 1, false}));  // a knot wins over its own handle at equal distance
    o.handles = false;
    EXPECT_FALSE(pickPoint(curves, unitView(), px(151, 121), o));
}

TEST(PickPoint, UsesTheViewMapping) {
    // The view [0, 10] x [0, 5] in 800 x 600: scale min(80, 120) = 80 px per unit, centred vertically:
    // world (x, y) at column 80 x, row 300 - 80 (y - 2.5).
    const ViewTransform v = ViewTransform::fit(Box2{{0, 0}, {10, 5}}, {800, 600});
    const std::vector<Curve> curves{makeCurve(CurveKind::Bezier, {Point(2, 1, 0), Point(8, 4, 0)})};
    const auto r = pickPoint(curves, v, {160 + 3, 300 - 80 * (1 - 2.5) + 2}, PickOptions{});
    ASSERT_TRUE(r);
    EXPECT_EQ(r->index, 0);
}

TEST(PickCurve, NearestPlaceOnTheTrueCurve) {
    const std::vector<Curve> line{makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(700, 100, 0)})};
    const auto hit = pickCurve(line, unitView(), px(400, 103), 8);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 0.5, 1e-9);
    EXPECT_NEAR(hit->distancePx, 3, 1e-9);
    EXPECT_FALSE(pickCurve(line, unitView(), px(400, 110), 8));

    const Curve arc = makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(200, 500, 0), Point(600, 500, 0), Point(700, 100, 0)});
    const std::vector<Curve> curves{arc};
    const double t = 0.3;
    const Point p = curveEval(arc, t);
    Point n = curveDeriv(arc, t);
    n = Point(-n.y, n.x, 0) / std::hypot(n.x, n.y);
    const auto h = pickCurve(curves, unitView(), px(p.x + 2 * n.x, p.y + 2 * n.y), 8);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, t, 1e-6);
    EXPECT_NEAR(h->distancePx, 2, 1e-6);
}

}  // namespace
}  // namespace splinelab
