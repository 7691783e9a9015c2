// The facts at one parameter (curveFactsAt) against closed forms: the parabola y = x^2 as a quadratic Bezier, whose
// tangent, signed curvature 2 / (1 + 4x^2)^(3/2) and arc length are known, a straight cubic, a circle's NURBS and a
// cusp.
#include <gtest/gtest.h>

#include <cmath>

#include "curves/arc_length.hpp"
#include "curves/measure.hpp"
#include "curves/pieced_curve.hpp"
#include "test_support.hpp"

namespace splinelab {
namespace {

// The arc length of y = x^2 from 0 to u: u/2 sqrt(1 + 4u^2) + asinh(2u)/4.
double parabolaLength(double u) { return u / 2 * std::sqrt(1 + 4 * u * u) + std::asinh(2 * u) / 4; }

TEST(CurveFacts, ParabolaMatchesItsClosedForms) {
    // x = 2t - 1, y = (2t - 1)^2.
    const Curve c = test::makeCurve(CurveKind::Bezier, {Point(-1, 1, 0), Point(0, -1, 0), Point(1, 1, 0)});
    const PiecedCurve pc = piecedCurve(c);
    const ArcLength len(pc);
    for (double t : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
        const double x = 2 * t - 1;
        const CurvePointFacts f = curveFactsAt(pc, len, t);
        EXPECT_DOUBLE_EQ(f.t, t);
        EXPECT_NEAR(f.point.x, x, 1e-15);
        EXPECT_NEAR(f.point.y, x * x, 1e-15);
        const double s = std::sqrt(1 + 4 * x * x);
        EXPECT_NEAR(f.tangent.x, 1 / s, 1e-14);
        EXPECT_NEAR(f.tangent.y, 2 * x / s, 1e-14);
        EXPECT_NEAR(f.curvature, 2 / (s * s * s), 1e-13) << "turning left: positive";
        EXPECT_NEAR(f.arcLength, parabolaLength(x) - parabolaLength(-1), 1e-9 * len.total());
    }
    // Reversed, it turns right: the sign flips.
    const Curve r = test::makeCurve(CurveKind::Bezier, {Point(1, 1, 0), Point(0, -1, 0), Point(-1, 1, 0)});
    const PiecedCurve pr = piecedCurve(r);
    EXPECT_NEAR(curveFactsAt(pr, ArcLength(pr), 0.5).curvature, -2, 1e-13);
}

TEST(CurveFacts, StraightCubicAndAJointLookAhead) {
    // Evenly spaced control points: C(t) = (3t, 4t), length 5t, no curvature.
    const Curve line = test::makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 4.0 / 3, 0), Point(2, 8.0 / 3, 0), Point(3, 4, 0)});
    const PiecedCurve pc = piecedCurve(line);
    const CurvePointFacts f = curveFactsAt(pc, ArcLength(pc), 0.4);
    EXPECT_NEAR(f.arcLength, 2.0, 1e-12);
    EXPECT_NEAR(f.tangent.x, 0.6, 1e-15);
    EXPECT_NEAR(f.tangent.y, 0.8, 1e-15);
    EXPECT_NEAR(f.curvature, 0, 1e-15);
    // A corner at t = 1: the readout there is the second patch's (heading down), and t beyond the domain clamps.
    const Curve corner = test::makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(3, 0, 0),
                                                                   Point(3, -1, 0), Point(3, -2, 0), Point(3, -3, 0)});
    const PiecedCurve pk = piecedCurve(corner);
    const ArcLength lk(pk);
    const CurvePointFacts j = curveFactsAt(pk, lk, 1.0);
    EXPECT_NEAR(j.tangent.y, -1, 1e-15);
    EXPECT_NEAR(j.arcLength, 3, 1e-12);
    EXPECT_DOUBLE_EQ(curveFactsAt(pk, lk, 7.0).t, 2.0);
    EXPECT_NEAR(curveFactsAt(pk, lk, 7.0).arcLength, 6, 1e-12);
}

TEST(CurveFacts, ACircleHasCurvatureOneOverRadiusAndACuspNone) {
    // A quarter circle of radius 2 as a rational quadratic: weights 1, 1/sqrt(2), 1.
    Curve q;
    q.kind = CurveKind::BSpline;
    q.degree = 2;
    q.points = {Point(2, 0, 0), Point(2, 2, 0), Point(0, 2, 0)};
    q.weights = {1, std::sqrt(0.5), 1};
    ASSERT_FALSE(curveProblem(q)) << *curveProblem(q);
    const PiecedCurve pq = piecedCurve(q);
    const ArcLength lq(pq);
    for (double t : {0.2, 0.5, 0.9}) {
        const CurvePointFacts f = curveFactsAt(pq, lq, t);
        EXPECT_NEAR(std::hypot(f.point.x, f.point.y), 2, 1e-14);
        EXPECT_NEAR(f.curvature, 0.5, 1e-12);
        EXPECT_NEAR(f.arcLength, 2 * std::atan2(f.point.y, f.point.x), 1e-9);
        EXPECT_NEAR(f.tangent.x * f.point.x + f.tangent.y * f.point.y, 0, 1e-14) << "perpendicular to the radius";
    }
    // x' = 3 (1 - 2t)^2, y' = 3 (1 - 2t): the speed vanishes at t = 1/2.
    const Curve cusp = test::makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(1, 0, 0)});
    const PiecedCurve pc = piecedCurve(cusp);
    const CurvePointFacts f = curveFactsAt(pc, ArcLength(pc), 0.5);
    EXPECT_TRUE(std::isnan(f.curvature));
    EXPECT_EQ(f.tangent, Point(0.0));
}

// A table refreshed after its curve's points moved measures the new curve: a bezier-spline along the line y = x,
// its control points unevenly spaced, so that the length from the start to (s, s) is sqrt(2) s. Moving a patch's
// handles along the line changes its speed, not its length; moving the last joint lengthens the last piece.
TEST(CurveFacts, ARefreshedTableMeasuresTheMovedPieces) {
    Curve c;
    c.kind = CurveKind::BezierSpline;
    for (int k = 0; k <= 3 * 50; ++k) {
        const double s = k + 0.3 * std::sin(k);  // uneven spacing: the speed varies along the line
        c.points.push_back(Point(s, s, 0.0));
    }
    const PiecedCurve pc = piecedCurve(c);
    ArcLength length(pc);
    EXPECT_NEAR(length.total(), std::sqrt(2.0) * c.points.back().x, 1e-9);
    // Patch 20's handles and patch 49's end move along the line; only those pieces are integrated again.
    c.points[61] = Point(60.5, 60.5, 0.0);
    c.points[62] = Point(61.9, 61.9, 0.0);
    c.points[150] = c.points[149] + Point(7.0, 7.0, 0.0);
    const std::pair<size_t, size_t> ranges[] = {{20, 21}, {49, 50}};
    length.refreshPieces(ranges);
    EXPECT_NEAR(length.total(), std::sqrt(2.0) * c.points.back().x, 1e-9);
    for (double t : {20.4, 35.5, 49.5}) {
        const Point p = curvePointAt(pc, t);
        EXPECT_NEAR(length.at(t), std::sqrt(2.0) * p.x, 1e-9) << t;
    }
}

}  // namespace
}  // namespace splinelab
