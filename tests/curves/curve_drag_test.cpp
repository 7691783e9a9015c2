// Dragging the curve itself: the minimum-norm change against its closed form, computed here from Bernstein and
// Cox-de Boor basis values of this file's own: the point lands on the target, the change has the least norm.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "curves/bspline.hpp"
#include "curves/curve_drag.hpp"
#include "curves/joint_modes.hpp"
#include "test_support.hpp"

namespace splinelab {
namespace {

using test::dist;

double changeNorm(const Curve& before, const Curve& after) {
    double s = 0;
    for (size_t i = 0; i < before.points.size(); ++i) {
        const double d = dist(before.points[i], after.points[i]);
        s += d * d;
    }
    return std::sqrt(s);
}

// N_i,p(t) by the textbook recursion with 0/0 = 0, written here (right-continuous: t strictly inside a span).
double basisN(const std::vector<double>& u, size_t i, int p, double t) {
    if (p == 0) return u[i] <= t && t < u[i + 1] ? 1.0 : 0.0;
    double a = 0, b = 0;
    if (u[i + p] > u[i]) a = (t - u[i]) / (u[i + p] - u[i]) * basisN(u, i, p - 1, t);
    if (u[i + p + 1] > u[i + 1]) b = (u[i + p + 1] - t) / (u[i + p + 1] - u[i + 1]) * basisN(u, i + 1, p - 1, t);
    return a + b;
}

TEST(CurveDrag, BezierMatchesTheClosedForm) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-100, 100), ut(0.02, 0.98);
    for (int n : {1, 2, 3, 5, 8}) {
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<Point> pts;
            for (int i = 0; i <= n; ++i) pts.push_back(Point(u(rng), u(rng), 0));
            const Curve c = test::makeCurve(CurveKind::Bezier, pts);
            const double t = ut(rng);
            const Point target(u(rng), u(rng), 0);
            const Point d = target - test::bernsteinSumLD(pts, t);
            Curve moved = c;
            ASSERT_TRUE(dragCurveTo(moved, t, target));
            long double sum2 = 0;
            for (int i = 0; i <= n; ++i) sum2 += test::bernsteinLD(n, i, t) * test::bernsteinLD(n, i, t);
            for (int i = 0; i <= n; ++i) {  // dP_i = d B_i(t) / sum_j B_j(t)^2
                const Point expected = pts[size_t(i)] + d * double(test::bernsteinLD(n, i, t) / sum2);
                EXPECT_LT(dist(moved.points[size_t(i)], expected), 1e-9) << "n " << n << " i " << i;
            }
            EXPECT_LT(dist(curveEval(moved, t), target), 1e-12 * (1 + dist(target, Point(0.0))));
            EXPECT_NEAR(changeNorm(c, moved), std::hypot(d.x, d.y) / std::sqrt(double(sum2)), 1e-9 * (1 + std::hypot(d.x, d.y)));
        }
    }
}

// Any other change that puts C(t) on the target is at least as large: add a move of the points that keeps C(t)
// (orthogonal to the weights) and the norm grows.
TEST(CurveDrag, OtherChangesThatReachTheTargetAreLarger) {
    const std::vector<Point> pts = {{0, 0, 0}, {30, 80, 0}, {70, 90, 0}, {100, 0, 0}};
    const Curve c = test::makeCurve(CurveKind::Bezier, pts);
    const double t = 0.3;
    const Point target(40, 90, 0);
    Curve best = c;
    ASSERT_TRUE(dragCurveTo(best, t, target));
    const double bestNorm = changeNorm(c, best);
    // v with sum B_i(t) v_i = 0: v_0 = B_1, v_1 = -B_0, others 0.
    const double b0 = test::bernsteinLD(3, 0, t), b1 = test::bernsteinLD(3, 1, t);
    for (double s : {-2.0, -0.5, 0.5, 2.0}) {
        Curve other = best;
        other.points[0] += Point(s * b1, s, 0);
        other.points[1] += Point(-s * b0, -s * b0 / b1, 0);
        EXPECT_LT(dist(curveEval(other, t), target), 1e-9);
        EXPECT_GT(changeNorm(c, other), bestNorm);
    }
}

TEST(CurveDrag, BezierSplineMovesThePatchsInnerHandlesOnly) {
    Curve c = test::makeCurve(CurveKind::BezierSpline, {{0, 0, 0}, {10, 20, 0}, {30, 25, 0}, {40, 0, 0}, {55, -20, 0},
                                                         {70, -5, 0}, {80, 10, 0}});
    const double t = 1.4, mu = 0.4;
    const Point target(60, 10, 0);
    const Point d = target - curveEval(c, t);
    Curve moved = c;
    ASSERT_TRUE(dragCurveTo(moved, t, target));
    const double b1 = double(test::bernsteinLD(3, 1, mu)), b2 = double(test::bernsteinLD(3, 2, mu));
    EXPECT_LT(dist(moved.points[4], c.points[4] + d * (b1 / (b1 * b1 + b2 * b2))), 1e-12);
    EXPECT_LT(dist(moved.points[5], c.points[5] + d * (b2 / (b1 * b1 + b2 * b2))), 1e-12);
    for (size_t i : {0, 1, 2, 3, 6}) EXPECT_EQ(moved.points[i], c.points[i]);
    EXPECT_LT(dist(curveEval(moved, t), target), 1e-12 * 100);
    EXPECT_NEAR(changeNorm(c, moved), std::hypot(d.x, d.y) / std::hypot(b1, b2), 1e-9);
    // At a joint no inner handle moves the curve: refused, nothing changes.
    Curve atJoint = c;
    EXPECT_FALSE(dragCurveTo(atJoint, 1.0, target));
    EXPECT_EQ(atJoint, c);
}

TEST(CurveDrag, BezierSplineRespectsJointModes) {
    Curve c = test::makeCurve(CurveKind::BezierSpline, {{0, 0, 0}, {10, 20, 0}, {30, 25, 0}, {40, 0, 0}, {55, -20, 0},
                                                         {70, -5, 0}, {80, 10, 0}, {90, 30, 0}, {105, 20, 0}, {120, 0, 0}});
    setJointMode(c, 1, JointMode::Symmetric);
    setJointMode(c, 2, JointMode::Auto);
    const Point target(65, 20, 0);
    ASSERT_TRUE(dragCurveTo(c, 1.5, target));
    EXPECT_LT(dist(curveEval(c, 1.5), target), 1e-12 * 100) << "the opposite handles are in the other patches";
    EXPECT_LT(dist(c.points[2] + c.points[4], 2.0 * c.points[3]), 1e-12 * 100) << "joint 1 still mirrored";
    EXPECT_EQ(jointModeAt(c, 2), JointMode::Smooth) << "its handle was taken over";
    const Point a = c.points[5] - c.points[6], b = c.points[7] - c.points[6];
    EXPECT_LT(std::abs(a.x * b.y - a.y * b.x) / (std::hypot(a.x, a.y) * std::hypot(b.x, b.y)), 1e-12);
}

TEST(CurveDrag, BSplineMovesTheActivePointsByTheBasis) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-100, 100);
    for (int p : {1, 2, 3, 4}) {
        Curve c;
        c.kind = CurveKind::BSpline;
        c.degree = p;
        for (int i = 0; i < 8; ++i) c.points.push_back(Point(u(rng), u(rng), 0));
        c.knots.clear();
        const std::vector<double> knots = bsplineKnots(c);
        const Domain dom = curveDomain(c);
        for (double f : {0.13, 0.5, 0.77}) {
            const double t = dom.t0 + f * (dom.t1 - dom.t0) + 1e-3;
            const Point target(u(rng), u(rng), 0);
            const Point d = target - curveEval(c, t);
            double sum2 = 0;
            for (size_t i = 0; i < c.points.size(); ++i) sum2 += basisN(knots, i, p, t) * basisN(knots, i, p, t);
            Curve moved = c;
            ASSERT_TRUE(dragCurveTo(moved, t, target));
            for (size_t i = 0; i < c.points.size(); ++i)
                EXPECT_LT(dist(moved.points[i], c.points[i] + d * (basisN(knots, i, p, t) / sum2)), 1e-9)
                    << "p " << p << " i " << i;
            EXPECT_LT(dist(curveEval(moved, t), target), 1e-12 * 100);
            EXPECT_NEAR(changeNorm(c, moved), std::hypot(d.x, d.y) / std::sqrt(sum2), 1e-9);
        }
    }
}

TEST(CurveDrag, RationalAndClosedBSplinesLandOnTheTarget) {
    Curve c;
    c.kind = CurveKind::BSpline;
    c.degree = 2;
    c.points = {{0, 0, 0}, {50, 80, 0}, {100, 0, 0}, {80, -60, 0}, {20, -60, 0}};
    c.weights = {1, 3, 0.5, 2, 1};
    for (bool closed : {false, true}) {
        c.closed = closed;
        ASSERT_FALSE(curveProblem(c)) << *curveProblem(c);
        const Domain dom = curveDomain(c);
        const double t = dom.t0 + 0.37 * (dom.t1 - dom.t0);
        double wsum = 0;
        for (const ControlWeight& w : curveDragWeights(c, t)) wsum += w.weight;
        EXPECT_NEAR(wsum, 1.0, 1e-14) << "the rational basis sums to 1";
        Curve moved = c;
        ASSERT_TRUE(dragCurveTo(moved, t, Point(10, 10, 0)));
        EXPECT_LT(dist(curveEval(moved, t), Point(10, 10, 0)), 1e-12 * 100);
    }
}

TEST(CurveDrag, InterpolatingKindsHaveNoWeights) {
    const Curve h = test::makeCurve(CurveKind::Hermite, {{0, 0, 0}, {10, 10, 0}, {20, 0, 0}});
    EXPECT_TRUE(curveDragWeights(h, 0.5).empty());
    Curve moved = h;
    EXPECT_FALSE(dragCurveTo(moved, 0.5, Point(3, 3, 0)));
}

}  // namespace
}  // namespace splinelab
