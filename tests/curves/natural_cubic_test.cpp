// The natural cubic spline against the mathematics: zero second derivatives at natural ends, C2 at every knot,
// the tridiagonal system's residual, clamped and periodic ends, the windowed solve, a drag's windowed update, and the
// refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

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

namespace {

// The rows of the system written out here from natural_cubic.hpp's definition, and the largest residual of D.
double largestResidual(const Curve& c, const std::vector<Point>& D) {
    const std::vector<Point>& K = c.points;
    const size_t n = K.size();
    double worst = 0;
    for (size_t i = 0; i < n; ++i) {
        Point lhs, rhs;
        if (!c.closed && i == 0 && c.endTangents[0]) lhs = D[0], rhs = *c.endTangents[0];
        else if (!c.closed && i == 0) lhs = 2.0 * D[0] + D[1], rhs = 3.0 * (K[1] - K[0]);
        else if (!c.closed && i == n - 1 && c.endTangents[1]) lhs = D[n - 1], rhs = *c.endTangents[1];
        else if (!c.closed && i == n - 1) lhs = D[n - 2] + 2.0 * D[n - 1], rhs = 3.0 * (K[n - 1] - K[n - 2]);
        else {
            const size_t a = (i + n - 1) % n, b = (i + 1) % n;
            lhs = D[a] + 4.0 * D[i] + D[b];
            rhs = 3.0 * (K[b] - K[a]);
        }
        worst = std::max(worst, dist(lhs, rhs));
    }
    return worst;
}

double sizeOf(const std::vector<Point>& K) {
    Point lo = K[0], hi = K[0];
    for (const Point& k : K) lo = glm::min(lo, k), hi = glm::max(hi, k);
    return glm::length(hi - lo);
}

enum class Ends { Natural, Clamped, Closed };
const char* endsName(Ends e) { return e == Ends::Natural ? "natural" : e == Ends::Clamped ? "clamped" : "closed"; }

Curve movingCurve(size_t n, Ends ends, unsigned seed) {
    Curve c = makeCurve(CurveKind::NaturalCubic, randomKnots(n, 2, seed));
    c.closed = ends == Ends::Closed;
    if (ends == Ends::Clamped) c.endTangents = {Point(40, -70, 0), Point(-25, 90, 0)};
    return c;
}

// A run of knots [first, last] to move (inside 0 .. n-1): one knot, or a run up to 100 long (wider than the
// window), starting near the first knot, ending near the last, or anywhere.
std::pair<size_t, size_t> randomRun(size_t n, std::mt19937& rng) {
    std::uniform_int_distribution<int> where(0, 2), len(0, 3);
    const size_t span = len(rng) == 0 ? std::uniform_int_distribution<size_t>(1, std::min<size_t>(n, 100))(rng)
                                      : 1;
    const size_t most = n - span;  // first can be 0 .. n - span
    size_t first = 0;
    switch (where(rng)) {
        case 0: first = std::uniform_int_distribution<size_t>(0, std::min<size_t>(most, 3))(rng); break;
        case 1: first = most - std::uniform_int_distribution<size_t>(0, std::min<size_t>(most, 3))(rng); break;
        default: first = std::uniform_int_distribution<size_t>(0, most)(rng); break;
    }
    return {first, first + span - 1};
}

void moveRun(Curve& c, size_t first, size_t last, std::mt19937& rng) {
    std::uniform_real_distribution<double> U(-60, 60);
    for (size_t i = first; i <= last; ++i) c.points[i] += Point(U(rng), U(rng), 0.0);
}

}  // namespace

// A drag's update: the rows near the moved knots solved again with the old derivatives at the cuts. After many
// moves (one knot or a run, at the ends and inside) it is the whole system's solution: equal to a fresh solve to
// 1e-12 of the curve's size, and the rows (written out above) hold.
TEST(NaturalCubic, UpdatedDerivativesAfterManyMovesEqualTheWholeSolve) {
    for (Ends ends : {Ends::Natural, Ends::Clamped, Ends::Closed})
        for (size_t n : {10u, 200u, 5000u}) {
            Curve c = movingCurve(n, ends, static_cast<unsigned>(n) + 3);
            std::vector<Point> D = naturalCubicDerivatives(c.points, c.endTangents, c.closed);
            std::mt19937 rng(static_cast<unsigned>(n) * 7 + static_cast<unsigned>(ends));
            const int moves = n == 5000 ? 150 : 400;
            double worstD = 0, worstResidual = 0;
            for (int m = 0; m < moves; ++m) {
                const auto [first, last] = randomRun(n, rng);
                moveRun(c, first, last, rng);
                updateNaturalCubicDerivatives(c, first, last, D);
                const double size = sizeOf(c.points);
                const std::vector<Point> fresh = naturalCubicDerivatives(c.points, c.endTangents, c.closed);
                for (size_t i = 0; i < n; ++i) worstD = std::max(worstD, dist(D[i], fresh[i]) / size);
                worstResidual = std::max(worstResidual, largestResidual(c, D) / size);
            }
            EXPECT_LT(worstD, 1e-12) << endsName(ends) << " n " << n;
            EXPECT_LT(worstResidual, 1e-12) << endsName(ends) << " n " << n;
        }
}

// The rows an update solves again: beyond them (the cuts included) the kept derivatives do not change at all, and
// the window is no wider than the moved run plus 2 W + 3 rows.
TEST(NaturalCubic, AnUpdateChangesOnlyTheRowsOfItsWindow) {
    for (Ends ends : {Ends::Natural, Ends::Clamped, Ends::Closed}) {
        const size_t n = 2000;
        Curve c = movingCurve(n, ends, 21);
        std::vector<Point> D = naturalCubicDerivatives(c.points, c.endTangents, c.closed);
        std::mt19937 rng(5);
        for (int m = 0; m < 100; ++m) {
            const auto [first, last] = randomRun(n, rng);
            moveRun(c, first, last, rng);
            const std::vector<Point> before = D;
            updateNaturalCubicDerivatives(c, first, last, D);
            const NaturalCubicRows rows = naturalCubicRowsMovedBy(c, first, last);
            ASSERT_FALSE(rows.whole);
            EXPECT_LE(rows.hi - rows.lo + 1, static_cast<long>(last - first + 2 * kNaturalCubicWindow + 3));
            const auto ln = static_cast<long>(n);
            for (long i = 0; i < ln; ++i) {
                // Solved: strictly between the cuts (counted round a closed curve), or an open curve's end row.
                const long k = ((i - rows.lo) % ln + ln) % ln;
                const bool endRow = !c.closed && ((i == 0 && rows.lo == 0) || (i == ln - 1 && rows.hi == ln - 1));
                const bool solved = endRow || (k > 0 && k < rows.hi - rows.lo);
                if (!solved) {
                    ASSERT_EQ(D[static_cast<size_t>(i)], before[static_cast<size_t>(i)]) << endsName(ends) << " " << i;
                }
            }
        }
    }
}
