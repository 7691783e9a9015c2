// The natural cubic spline against the mathematics: zero second derivatives at natural ends, C2 at every knot,
// the tridiagonal system's residual, clamped and periodic ends, the windowed solve, and the refusals.
#include <gtest/gtest.h>

#include <random>

#include "curves/curve.hpp"
#include "curves/natural_cubic.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;
using splinelab::test::makeCurve;

namespace {

// Second derivative of a cubic Bezier piece (on its unit parameter) at its start and at its end.
Point secondAtStart(const BezierPiece& b) { return 6.0 * (b.ctrl[0] - 2.0 * b.ctrl[1] + b.ctrl[2]); }
Point secondAtEnd(const BezierPiece& b) { return 6.0 * (b.ctrl[3] - 2.0 * b.ctrl[2] + b.ctrl[1]); }
Point firstAtStart(const BezierPiece& b) { return 3.0 * (b.ctrl[1] - b.ctrl[0]); }
Point firstAtEnd(const BezierPiece& b) { return 3.0 * (b.ctrl[3] - b.ctrl[2]); }

std::vector<Point> randomKnots(size_t n, int dim, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-100, 100);
    std::vector<Point> K(n);
    for (Point& k : K) k = Point(U(rng), U(rng), dim == 3 ? U(rng) : 0.0);
    return K;
}

void expectC2(const Curve& c, double eps) {
    const std::vector<BezierPiece> pieces = curveBezierPieces(c);
    ASSERT_EQ(pieces.size(), c.closed ? c.points.size() : c.points.size() - 1);
    for (size_t i = 0; i < pieces.size(); ++i) {
        EXPECT_LT(dist(curveEval(c, static_cast<double>(i)), c.points[i]), eps);  // interpolates
        const size_t j = (i + 1) % pieces.size();
        if (j == 0 && !c.closed) break;
        EXPECT_LT(dist(firstAtEnd(pieces[i]), firstAtStart(pieces[j])), eps) << "C1 at knot " << i + 1;
        EXPECT_LT(dist(secondAtEnd(pieces[i]), secondAtStart(pieces[j])), eps) << "C2 at knot " << i + 1;
    }
}

}  // namespace

TEST(NaturalCubic, SecondDerivativesVanishAtTheEndsAndAreContinuousAtEveryKnot) {
    for (int dim : {2, 3})
        for (size_t n : {2u, 3u, 4u, 7u, 30u}) {
            const Curve c = makeCurve(CurveKind::NaturalCubic, randomKnots(n, dim, static_cast<unsigned>(n)), dim);
            ASSERT_FALSE(curveProblem(c));
            EXPECT_EQ(curveDomain(c).t1, static_cast<double>(n - 1));
            const std::vector<BezierPiece> pieces = curveBezierPieces(c);
            EXPECT_LT(dist(secondAtStart(pieces.front()), Point(0.0)), 1e-11);
            EXPECT_LT(dist(secondAtEnd(pieces.back()), Point(0.0)), 1e-11);
            expectC2(c, 1e-11);
        }
}

TEST(NaturalCubic, TheTridiagonalSystemHasNoResidual) {
    const std::vector<Point> K = randomKnots(12, 3, 4);
    const std::vector<Point> D = naturalCubicDerivatives(K, {}, false);
    const size_t n = K.size();
    EXPECT_LT(dist(2.0 * D[0] + D[1], 3.0 * (K[1] - K[0])), 1e-12);
    for (size_t i = 1; i + 1 < n; ++i) EXPECT_LT(dist(D[i - 1] + 4.0 * D[i] + D[i + 1], 3.0 * (K[i + 1] - K[i - 1])), 1e-12) << i;
    EXPECT_LT(dist(D[n - 2] + 2.0 * D[n - 1], 3.0 * (K[n - 1] - K[n - 2])), 1e-12);
    const std::vector<Point> C = naturalCubicDerivatives(K, {}, true);
    for (size_t i = 0; i < n; ++i)
        EXPECT_LT(dist(C[(i + n - 1) % n] + 4.0 * C[i] + C[(i + 1) % n], 3.0 * (K[(i + 1) % n] - K[(i + n - 1) % n])), 1e-12) << i;
}

TEST(NaturalCubic, ClosedForms) {
    // Knots on a line at equal steps: the spline is that line (D = the step).
    Curve line = makeCurve(CurveKind::NaturalCubic, {Point(1, 2, 0), Point(4, 6, 0), Point(7, 10, 0), Point(10, 14, 0)});
    for (int k = 0; k <= 30; ++k) EXPECT_LT(dist(curveEval(line, k / 10.0), Point(1 + 3 * k / 10.0, 2 + 4 * k / 10.0, 0)), 1e-13);
    // y = 0, 1, 0 at t = 0, 1, 2: the second derivative at the middle is M_1 = 6 (y0 - 2 y1 + y2) / 4 = -3.
    const Curve bump = makeCurve(CurveKind::NaturalCubic, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 0)});
    EXPECT_NEAR(secondAtStart(curveBezierPieces(bump)[1]).y, -3.0, 1e-14);
    // Two knots: the straight segment.
    const Curve two = makeCurve(CurveKind::NaturalCubic, {Point(0, 0, 0), Point(3, 3, 0)});
    EXPECT_LT(dist(curveEval(two, 0.25), Point(0.75, 0.75, 0)), 1e-15);
}

TEST(NaturalCubic, ClampedEndsTakeTheGivenTangent) {
    Curve c = makeCurve(CurveKind::NaturalCubic, randomKnots(6, 2, 9));
    c.endTangents = {Point(50, -20, 0), std::nullopt};
    ASSERT_FALSE(curveProblem(c));
    std::vector<BezierPiece> pieces = curveBezierPieces(c);
    EXPECT_LT(dist(firstAtStart(pieces.front()), Point(50, -20, 0)), 1e-12);
    EXPECT_LT(dist(curveDeriv(c, 0.0), Point(50, -20, 0)), 1e-12);
    EXPECT_LT(dist(secondAtEnd(pieces.back()), Point(0.0)), 1e-11);  // the other end stays natural
    expectC2(c, 1e-11);
    c.endTangents = {std::nullopt, Point(0, 30, 0)};
    pieces = curveBezierPieces(c);
    EXPECT_LT(dist(firstAtEnd(pieces.back()), Point(0, 30, 0)), 1e-12);
    EXPECT_LT(dist(secondAtStart(pieces.front()), Point(0.0)), 1e-11);
}

TEST(NaturalCubic, ClosedIsPeriodicAndC2AllRound) {
    Curve c = makeCurve(CurveKind::NaturalCubic, randomKnots(5, 3, 2), 3);
    c.closed = true;
    ASSERT_FALSE(curveProblem(c));
    EXPECT_EQ(curveDomain(c).t1, 5.0);
    expectC2(c, 1e-11);
    EXPECT_LT(dist(curveEval(c, 5.0), c.points[0]), 1e-12);
}

TEST(NaturalCubic, OneKnotsWindowedSolveEqualsTheWholeSystem) {
    for (int closed = 0; closed < 2; ++closed) {
        Curve c = makeCurve(CurveKind::NaturalCubic, randomKnots(1000, 2, 17));
        c.closed = closed;
        c.endTangents = closed ? std::array<std::optional<Point>, 2>{} : std::array<std::optional<Point>, 2>{Point(5, 5, 0), std::nullopt};
        const std::vector<Point> D = naturalCubicDerivatives(c.points, c.endTangents, c.closed);
        for (size_t i : {0u, 1u, 39u, 40u, 41u, 500u, 958u, 959u, 960u, 998u, 999u})
            EXPECT_LT(dist(naturalCubicDerivativeAt(c, i), D[i]), 1e-12) << i << " closed " << closed;
    }
}

TEST(NaturalCubic, Refusals) {
    auto issue = [](const Curve& c) {
        const auto i = curveIssue(c);
        return i ? i->place + " | " + i->message : std::string("none");
    };
    Curve c = makeCurve(CurveKind::NaturalCubic, {Point(0.0)});
    EXPECT_EQ(issue(c), "points | a natural-cubic needs at least 2 knots, got 1");
    c.points.push_back(Point(1, 0, 0));
    c.closed = true;
    EXPECT_EQ(issue(c), "points | a closed natural-cubic needs at least 3 knots, got 2");
    c.points.push_back(Point(1, 1, 0));
    c.endTangents[1] = Point(1, 0, 0);
    EXPECT_EQ(issue(c), "end_tangents | a closed natural-cubic has no ends");
    c.closed = false;
    c.endTangents[1] = Point(1, 0, 2);
    EXPECT_EQ(issue(c), "end_tangents[1] | not a finite 2D vector");
    c.endTangents[1] = Point(NAN, 0, 0);
    EXPECT_EQ(issue(c), "end_tangents[1] | not a finite 2D vector");
    c.endTangents[1].reset();
    EXPECT_EQ(issue(c), "none");
    Curve h = makeCurve(CurveKind::Hermite, {Point(0.0), Point(1, 0, 0)});
    h.endTangents[0] = Point(1, 0, 0);
    EXPECT_EQ(issue(h), "end_tangents | only natural-cubic curves have end tangents");
}
