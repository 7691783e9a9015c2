// Where a curve depends on one of its points (curvePointSupport), found independently: move P_i, evaluate both curves
// on a fine grid, and the parameters where the curve moved must be exactly the support, for every kind and form.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "curves/curve.hpp"
#include "curves/patches.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;
using splinelab::test::makeCurve;

namespace {

// Samples per unit of t: every knot of these curves is a multiple of 1/2, so each sample is at least 0.37 / 64 off a
// knot, where a degree-4 basis function is still 5e-11.
constexpr int kPerUnit = 64;

size_t patchesInside(const Curve& c, const std::vector<Domain>& ranges) {
    size_t n = 0;
    for (const PatchRange& r : patchesWithin(CurvePatches(c), ranges)) n += r.last - r.first;
    return n;
}

bool inRanges(const std::vector<Domain>& ranges, double t) {
    for (const Domain& r : ranges)
        if (r.t0 <= t && t <= r.t1) return true;
    return false;
}

std::string show(const std::vector<Domain>& ranges) {
    std::ostringstream s;
    for (const Domain& r : ranges) s << "[" << r.t0 << ", " << r.t1 << "] ";
    return s.str();
}

// The support is well formed, and the grid parameters where moving P_i by delta moves the curve are exactly those in it.
void expectSupportIsWhereItMoves(const Curve& c, size_t i, Point delta = Point(0.31, -0.47, 0.0)) {
    ASSERT_FALSE(curveProblem(c)) << *curveProblem(c);
    const std::vector<Domain> ranges = curvePointSupport(c, i);
    const Domain d = curveDomain(c);
    for (size_t r = 0; r < ranges.size(); ++r) {
        EXPECT_LT(ranges[r].t0, ranges[r].t1) << "point " << i << ": " << show(ranges);
        EXPECT_GE(ranges[r].t0, d.t0);
        EXPECT_LE(ranges[r].t1, d.t1);
        if (r > 0) {
            EXPECT_LT(ranges[r - 1].t1, ranges[r].t0) << "point " << i << ": " << show(ranges);
        }
    }
    // The patches inside are whole and cover the ranges exactly.
    double covered = 0, length = 0;
    const CurvePatches patches(c);
    for (const PatchRange& pr : patchesWithin(patches, ranges))
        for (size_t j = pr.first; j < pr.last; ++j) {
            const Domain pd = patches.interval(j);
            covered += pd.t1 - pd.t0;
            EXPECT_TRUE(inRanges(ranges, pd.t0) && inRanges(ranges, pd.t1)) << "patch " << j << " " << show(ranges);
        }
    for (const Domain& r : ranges) length += r.t1 - r.t0;
    EXPECT_NEAR(covered, length, 1e-12) << "point " << i << ": " << show(ranges);
    Curve moved = c;
    moved.points[i] += delta;
    ASSERT_FALSE(curveProblem(moved)) << *curveProblem(moved);
    const Domain dm = curveDomain(moved);
    ASSERT_EQ(dm.t0, d.t0);
    ASSERT_EQ(dm.t1, d.t1);
    int mismatches = 0;
    const int grid = kPerUnit * static_cast<int>(std::ceil(d.t1 - d.t0));
    for (int j = 0; j < grid && mismatches < 5; ++j) {
        const double t = d.t0 + (d.t1 - d.t0) * (j + 0.37) / grid;
        // Outside the support the evaluation must not see P_i at all: the same bits.
        const bool moves = dist(curveEval(c, t), curveEval(moved, t)) > 0.0;
        if (moves != inRanges(ranges, t)) {
            ++mismatches;
            ADD_FAILURE() << kindName(c.kind) << (c.closed ? " closed" : "") << ", point " << i << " at t = " << t
                          << ": the curve " << (moves ? "moves" : "stays") << ", support " << show(ranges);
        }
    }
}

void expectEveryPoint(const Curve& c) {
    for (size_t i = 0; i < c.points.size(); ++i) expectSupportIsWhereItMoves(c, i);
}

std::vector<Point> wiggle(size_t n) {
    std::vector<Point> pts;
    for (size_t k = 0; k < n; ++k) {
        const double a = static_cast<double>(k);
        pts.emplace_back(a + 0.3 * std::sin(1.7 * a), 2.0 * std::cos(0.9 * a) + 0.1 * a, 0.0);
    }
    return pts;
}

Curve bspline(size_t m, int p, bool closed = false, std::vector<double> knots = {}, std::vector<double> weights = {}) {
    Curve c = makeCurve(CurveKind::BSpline, wiggle(m));
    c.degree = p;
    c.closed = closed;
    c.knots = std::move(knots);
    c.weights = std::move(weights);
    return c;
}

Curve kindOf(CurveKind k, size_t n, bool closed = false) {
    Curve c = makeCurve(k, wiggle(n));
    c.closed = closed;
    return c;
}

}  // namespace

TEST(PointSupport, BSplineDefaultKnotsIsTheBasisSupport) {
    for (int p = 1; p <= 4; ++p) expectEveryPoint(bspline(10, p));
    // Clamped uniform knots [0 x4, 1, ..., 8, 9 x4]: P6 moves t in [u_6, u_10] = [3, 7], 4 of the 9 spans.
    const Curve c = bspline(12, 3);
    const std::vector<Domain> r = curvePointSupport(c, 6);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].t0, 3.0);
    EXPECT_EQ(r[0].t1, 7.0);
    EXPECT_EQ(patchesInside(c, r), 4u);
    EXPECT_EQ(patchCount(c), 9u);
    const std::vector<Domain> first = curvePointSupport(c, 0);  // the clamped end: span 0 only
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].t0, 0.0);
    EXPECT_EQ(first[0].t1, 1.0);
}

TEST(PointSupport, ClosedBSplineWrapsRoundTheLoop) {
    expectEveryPoint(bspline(7, 3, true));
    expectEveryPoint(bspline(6, 2, true));
    expectEveryPoint(bspline(4, 3, true));  // m = p + 1: every point reaches the whole loop
    expectEveryPoint(bspline(3, 2, true));
    // Periodic knots u_k = k - p on [0, 7]: P1 is on N_1 ([-2, 2]) and N_8 ([5, 9]).
    const Curve c = bspline(7, 3, true);
    const std::vector<Domain> r = curvePointSupport(c, 1);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].t0, 0.0);
    EXPECT_EQ(r[0].t1, 2.0);
    EXPECT_EQ(r[1].t0, 5.0);
    EXPECT_EQ(r[1].t1, 7.0);
    EXPECT_EQ(patchesInside(c, r), 4u);  // p + 1 spans, two of them on each side of t = 0
    const std::vector<Domain> whole = curvePointSupport(bspline(4, 3, true), 2);
    ASSERT_EQ(whole.size(), 1u);
    EXPECT_EQ(whole[0].t0, 0.0);
    EXPECT_EQ(whole[0].t1, 4.0);
}

TEST(PointSupport, CustomKnotsAndNurbs) {
    // An interior double knot, clamped ends: P3 is on N_3 over [u_3, u_7] = [0, 4], the spans [0, 1], [1, 2.5], [2.5, 4].
    const Curve doubled = bspline(8, 3, false, {0, 0, 0, 0, 1, 1, 2.5, 4, 5, 5, 5, 5});
    expectEveryPoint(doubled);
    EXPECT_EQ(patchesInside(doubled, curvePointSupport(doubled, 3)), 3u);
    EXPECT_EQ(patchCount(doubled), 4u);
    // Unclamped: the domain [u_2, u_5] = [2, 5] cuts the first and last supports.
    const Curve unclamped = bspline(5, 2, false, {0, 1, 2, 3, 4, 5, 6, 7});
    expectEveryPoint(unclamped);
    const std::vector<Domain> r = curvePointSupport(unclamped, 0);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].t0, 2.0);
    EXPECT_EQ(r[0].t1, 3.0);
    // u_2 = u_3 = 2 is the domain's start: N_0 lives on [0, 2] only, so P0 does not move the curve at all.
    const Curve idle = bspline(4, 2, false, {0, 1, 2, 2, 3, 4, 5});
    EXPECT_TRUE(curvePointSupport(idle, 0).empty());
    expectEveryPoint(idle);
    // Rational: w_i N_i P_i / sum w N is the only term with P_i.
    expectEveryPoint(bspline(8, 3, false, {}, {1, 0.5, 2, 1, 0.7, 3, 1, 1}));
    expectEveryPoint(bspline(6, 2, true, {}, {1, 0.7071, 1, 0.7071, 1, 2}));
    expectEveryPoint(bspline(8, 3, false, {0, 0, 0, 0, 1, 1, 2.5, 4, 5, 5, 5, 5}, {1, 2, 1, 0.5, 1, 1, 3, 1}));
}

TEST(PointSupport, ThreeDimensionalMoveAlongZ) {
    Curve c = bspline(9, 3);
    c.dim = 3;
    for (size_t i = 0; i < c.points.size(); ++i) expectSupportIsWhereItMoves(c, i, Point(0, 0, 0.8));
}

TEST(PointSupport, HermiteKnotReachesPatchesIMinus2ToIPlus1) {
    expectEveryPoint(kindOf(CurveKind::Hermite, 8));
    expectEveryPoint(kindOf(CurveKind::Hermite, 2));
    expectEveryPoint(kindOf(CurveKind::Hermite, 3));
    expectEveryPoint(kindOf(CurveKind::Hermite, 7, true));
    expectEveryPoint(kindOf(CurveKind::Hermite, 4, true));
    expectEveryPoint(kindOf(CurveKind::Hermite, 3, true));
    const std::vector<Domain> r = curvePointSupport(kindOf(CurveKind::Hermite, 8), 4);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].t0, 2.0);
    EXPECT_EQ(r[0].t1, 6.0);
    // A neighbour with its own gradient no longer uses P_i: its far patch stays.
    Curve given = kindOf(CurveKind::Hermite, 8);
    given.tangents.assign(8, std::nullopt);
    given.tangents[3] = Point(1, 0, 0);
    given.tangents[6] = Point(0, 1, 0);
    expectEveryPoint(given);
    const std::vector<Domain> g = curvePointSupport(given, 4);
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0].t0, 3.0);
    EXPECT_EQ(g[0].t1, 6.0);
    given.closed = true;
    expectEveryPoint(given);
}

TEST(PointSupport, CatmullRomKnotReachesSegmentsIMinus2ToIPlus1) {
    for (double alpha : {0.0, 0.5, 1.0}) {
        Curve c = kindOf(CurveKind::CatmullRom, 8);
        c.alpha = alpha;
        expectEveryPoint(c);
        c.closed = true;
        expectEveryPoint(c);
    }
    expectEveryPoint(kindOf(CurveKind::CatmullRom, 2));
    expectEveryPoint(kindOf(CurveKind::CatmullRom, 3, true));
    expectEveryPoint(kindOf(CurveKind::CatmullRom, 5, true));
    const std::vector<Domain> r = curvePointSupport(kindOf(CurveKind::CatmullRom, 6, true), 0);
    ASSERT_EQ(r.size(), 2u);  // segments 4, 5 and 0, 1 of the loop
    EXPECT_EQ(r[0].t0, 0.0);
    EXPECT_EQ(r[0].t1, 2.0);
    EXPECT_EQ(r[1].t0, 4.0);
    EXPECT_EQ(r[1].t1, 6.0);
}

TEST(PointSupport, BezierSplineJointAndHandles) {
    const Curve c = kindOf(CurveKind::BezierSpline, 10);
    expectEveryPoint(c);
    const std::vector<Domain> joint = curvePointSupport(c, 3), handle = curvePointSupport(c, 5);
    ASSERT_EQ(joint.size(), 1u);
    EXPECT_EQ(joint[0].t0, 0.0);
    EXPECT_EQ(joint[0].t1, 2.0);
    ASSERT_EQ(handle.size(), 1u);
    EXPECT_EQ(handle[0].t0, 1.0);
    EXPECT_EQ(handle[0].t1, 2.0);
}

TEST(PointSupport, GlobalKindsDependEverywhere) {
    expectEveryPoint(kindOf(CurveKind::Bezier, 5));
    expectEveryPoint(kindOf(CurveKind::Polynomial, 5));
    expectEveryPoint(kindOf(CurveKind::Quadratic, 3));
    expectEveryPoint(kindOf(CurveKind::NaturalCubic, 7));
    expectEveryPoint(kindOf(CurveKind::NaturalCubic, 6, true));
    Curve clamped = kindOf(CurveKind::NaturalCubic, 6);
    clamped.endTangents = {Point(1, 0, 0), std::nullopt};
    expectEveryPoint(clamped);
    // A parabola's domain is its knots' x range: move the knots in y only.
    const Curve parabola = makeCurve(CurveKind::Parabola, {Point(0, 1, 0), Point(1, 3, 0), Point(3, 2, 0)});
    for (size_t i = 0; i < 3; ++i) expectSupportIsWhereItMoves(parabola, i, Point(0, 0.5, 0));
    const std::vector<Domain> r = curvePointSupport(kindOf(CurveKind::NaturalCubic, 7), 3);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].t0, 0.0);
    EXPECT_EQ(r[0].t1, 6.0);
}
