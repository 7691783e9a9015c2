// Picking in pixels: the nearest point within the radius, the selected curve's first, handles, hidden curves,
// and the nearest place on a curve.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <glm/geometric.hpp>

#include "editor/model/curve_edits.hpp"
#include "editor/model/picking.hpp"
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


// The nearest distance in pixels from the whole curve, flattened in world units 250 times finer than pickCurve
// does and with nothing left out (every point of the curve within 0.001 px of this polyline).
double denseDistancePx(const Curve& c, const ViewTransform& view, glm::dvec2 pixel) {
    const std::vector<FlatVertex> poly = flattenCurve(c, view.pixelsToWorld(1e-3));
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < poly.size(); ++i) {
        const glm::dvec2 a = view.worldToPixel(poly[i].p), b = view.worldToPixel(poly[i + 1].p), ab = b - a;
        const double l2 = glm::dot(ab, ab);
        const double s = l2 > 0 ? std::clamp(glm::dot(pixel - a, ab) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, glm::length(a + s * ab - pixel));
    }
    return best;
}

TEST(PickCurve, LongCurvesInAnyViewAgreeWithADenseSearch) {
    // pickCurve refines only the pieces near the pixel; what it finds must be what a search of the whole curve
    // finds, zoomed in or out, near the curve or off it, on Hermite and bezier-spline chains.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1), off(-12, 12);
    int hits = 0, misses = 0;
    for (int trial = 0; trial < 40; ++trial) {
        std::vector<Point> pts;
        Point p(500, 300, 0);
        const int count = trial % 2 ? 301 : 200;
        for (int i = 0; i < count; ++i) {
            p += Point(60 * (u(rng) - 0.5), 60 * (u(rng) - 0.5), 0);
            pts.push_back(p);
        }
        const Curve c = makeCurve(trial % 2 ? CurveKind::BezierSpline : CurveKind::Hermite, pts);
        ASSERT_FALSE(curveProblem(c));
        const ViewTransform fitted = ViewTransform::fit(Box2{{-500, -700}, {1500, 1300}}, {1600, 1000});
        const double t = u(rng) * (curveDomain(c).t1 - curveDomain(c).t0) + curveDomain(c).t0;
        const ViewTransform view = fitted.zoomedAbout(fitted.worldToPixel(curveEval(c, t)), 1 + 60 * u(rng));
        const glm::dvec2 pixel = view.worldToPixel(curveEval(c, t)) + glm::dvec2(off(rng), off(rng));
        const double ref = denseDistancePx(c, view, pixel);
        const auto hit = pickCurve(std::vector<Curve>{c}, view, pixel, 8);
        if (ref < 8 - 0.01) {
            ASSERT_TRUE(hit) << "trial " << trial << ": " << ref << " px away";
            EXPECT_NEAR(hit->distancePx, ref, 0.002) << "trial " << trial;  // the reference is within 0.001 px
            EXPECT_NEAR(glm::length(view.worldToPixel(hit->position) - pixel), hit->distancePx, 1e-9);
            ++hits;
        } else if (ref > 8 + 0.01) {
            EXPECT_FALSE(hit) << "trial " << trial << ": " << ref << " px away";
            ++misses;
        }
    }
    EXPECT_GT(hits, 10);  // both outcomes were exercised
    EXPECT_GT(misses, 5);
}

}  // namespace
}  // namespace splinelab
