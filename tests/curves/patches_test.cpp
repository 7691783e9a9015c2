// The patch vocabulary: counts, control points against the lecture's closed forms, the handle rule and its inverse,
// the patch at a parameter (joints and ends exactly), the joints, and the streamed flattening with its clip rule.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "curves/bezier.hpp"
#include "curves/hermite.hpp"
#include "curves/natural_cubic.hpp"
#include "curves/patches.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;
using splinelab::test::makeCurve;

namespace {

const std::vector<Point> kKnots = {Point(0, 0, 0), Point(100, 150, 0), Point(250, 100, 0), Point(300, 0, 0),
                                   Point(380, -60, 0)};

// The lecture's default gradient, written here from its definition: (P[i+1] - P[i-1]) / 2 inside, one-sided at open
// ends, wrapping when closed.
Point lectureGradient(const std::vector<Point>& P, size_t i, bool closed) {
    const size_t n = P.size();
    if (closed) return 0.5 * (P[(i + 1) % n] - P[(i + n - 1) % n]);
    if (i == 0) return P[1] - P[0];
    if (i == n - 1) return P[n - 1] - P[n - 2];
    return 0.5 * (P[i + 1] - P[i - 1]);
}

// The Hermite patch in the lecture's power form, with H^-1's rows written out (third row -3, -2, 3, -1).
Point hermitePowerForm(const Point& p0, const Point& t0, const Point& p1, const Point& t1, double mu) {
    const Point a0 = p0, a1 = t0, a2 = -3.0 * p0 - 2.0 * t0 + 3.0 * p1 - t1, a3 = 2.0 * p0 + t0 - 2.0 * p1 + t1;
    return a0 + mu * (a1 + mu * (a2 + mu * a3));
}

std::vector<Point> controlsOf(const CurvePatches& patches, size_t j) {
    std::vector<Point> scratch;
    const std::span<const Point> P = patches.controls(j, scratch);
    return {P.begin(), P.end()};
}

}  // namespace

TEST(PatchCount, EveryKindAsTheTableSays) {
    EXPECT_EQ(patchCount(makeCurve(CurveKind::Bezier, {Point(0.0), Point(1.0), Point(2.0), Point(3.0), Point(4.0)})), 1u);
    EXPECT_EQ(patchCount(makeCurve(CurveKind::BezierSpline, std::vector<Point>(10, Point(0.0)))), 3u);
    Curve h = makeCurve(CurveKind::Hermite, kKnots);
    EXPECT_EQ(patchCount(h), 4u);
    h.closed = true;
    EXPECT_EQ(patchCount(h), 5u);
    EXPECT_EQ(patchCount(makeCurve(CurveKind::Quadratic, {Point(0.0), Point(1, 2, 0), Point(3, 0, 0)})), 2u);
    EXPECT_EQ(patchCount(makeCurve(CurveKind::Parabola, {Point(0.0), Point(1, 2, 0), Point(3, 0, 0)})), 2u);
    EXPECT_EQ(patchCount(makeCurve(CurveKind::Polynomial, kKnots)), 4u);
    EXPECT_EQ(patchCount(makeCurve(CurveKind::Hermite, {Point(0.0)})), 0u);
}

TEST(HermiteHandle, IsKnotPlusAThirdOfTheGradientAndItsInverseUndoesIt) {
    // Exactly representable: (1, 2) + (3, -6) / 3 = (2, 0).
    EXPECT_EQ(hermiteHandle(Point(1, 2, 0), Point(3, -6, 0)), Point(2, 0, 0));
    EXPECT_EQ(hermiteHandle(Point(1, 2, 0), -Point(3, -6, 0)), Point(0, 4, 0));  // the incoming handle, knot - g / 3
    EXPECT_EQ(gradientFromHandle(Point(1, 2, 0), Point(2, 0, 0)), Point(3, -6, 0));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-1000, 1000);
    for (int i = 0; i < 1000; ++i) {
        const Point k(U(rng), U(rng), U(rng)), g(U(rng), U(rng), U(rng));
        EXPECT_LT(dist(gradientFromHandle(k, hermiteHandle(k, g)), g), 1e-12 * 3000);
        const Point h(U(rng), U(rng), U(rng));
        EXPECT_LT(dist(hermiteHandle(k, gradientFromHandle(k, h)), h), 1e-12 * 3000);
    }
}

TEST(HermitePatchControls, AreTheCubicWithTheHermiteEndsAndGradients) {
    const Point p0(1, 2, 3), g0(30, -9, 6), p1(10, -4, 0), g1(-6, 12, 3);
    const std::array<Point, 4> P = hermitePatchControls(p0, g0, p1, g1);
    EXPECT_EQ(P[0], p0);
    EXPECT_EQ(P[3], p1);
    EXPECT_EQ(P[1], Point(11, -1, 5));  // p0 + g0 / 3
    EXPECT_EQ(P[2], Point(12, -8, -1));  // p1 - g1 / 3
    // B'(0) = 3 (P1 - P0) and B'(1) = 3 (P3 - P2) are the gradients; B equals the power form everywhere.
    EXPECT_LT(dist(bezierDeriv(P, 0.0), g0), 1e-12);
    EXPECT_LT(dist(bezierDeriv(P, 1.0), g1), 1e-12);
    for (int k = 0; k <= 8; ++k)
        EXPECT_LT(dist(bezierEval(P, k / 8.0), hermitePowerForm(p0, g0, p1, g1, k / 8.0)), 1e-12);
}

TEST(CurvePatches, HermitePatchesAreTheLectureClosedFormOpenAndClosed) {
    for (bool closed : {false, true}) {
        Curve c = makeCurve(CurveKind::Hermite, kKnots);
        c.closed = closed;
        c.tangents.assign(kKnots.size(), std::nullopt);
        c.tangents[2] = Point(40, -30, 0);  // one explicit gradient
        const CurvePatches patches(c);
        const size_t n = kKnots.size();
        ASSERT_EQ(patches.count(), closed ? n : n - 1);
        for (size_t j = 0; j < patches.count(); ++j) {
            const size_t a = j, b = (j + 1) % n;
            const Point ga = a == 2 ? *c.tangents[2] : lectureGradient(kKnots, a, closed);
            const Point gb = b == 2 ? *c.tangents[2] : lectureGradient(kKnots, b, closed);
            const std::vector<Point> P = controlsOf(patches, j);
            ASSERT_EQ(P.size(), 4u);
            EXPECT_EQ(patches.degree(j), 3);
            EXPECT_EQ(P[0], kKnots[a]);
            EXPECT_EQ(P[3], kKnots[b]);
            EXPECT_LT(dist(P[1], kKnots[a] + ga / 3.0), 1e-12);
            EXPECT_LT(dist(P[2], kKnots[b] - gb / 3.0), 1e-12);
            EXPECT_EQ(patches.interval(j).t0, double(j));
            EXPECT_EQ(patches.interval(j).t1, double(j + 1));
            for (int k = 0; k <= 4; ++k)
                EXPECT_LT(dist(bezierEval(P, k / 4.0), hermitePowerForm(kKnots[a], ga, kKnots[b], gb, k / 4.0)), 1e-9);
        }
        // hermiteToBezierChain, the whole chain at once, is the same patches end to end.
        const std::vector<Point> chain = hermiteToBezierChain(c.points, curveTangents(c), closed);
        ASSERT_EQ(chain.size(), 3 * patches.count() + 1);
        for (size_t j = 0; j < patches.count(); ++j)
            for (size_t k = 0; k < 4; ++k) EXPECT_EQ(controlsOf(patches, j)[k], chain[3 * j + k]);
    }
}

TEST(CurvePatches, BezierSplinePatchesAreTheirFourPoints) {
    std::vector<Point> pts;
    for (int i = 0; i < 10; ++i) pts.push_back(Point(i * 10.0, (i % 3) * 7.0, 0));
    const Curve c = makeCurve(CurveKind::BezierSpline, pts);
    const CurvePatches patches(c);
    ASSERT_EQ(patches.count(), 3u);
    for (size_t j = 0; j < 3; ++j) {
        const std::vector<Point> P = controlsOf(patches, j);
        EXPECT_EQ(P, std::vector<Point>(pts.begin() + 3 * j, pts.begin() + 3 * j + 4));
        const BezierPiece piece = patches.patch(j);
        EXPECT_EQ(piece.ctrl, P);
        EXPECT_EQ(piece.t0, double(j));
        EXPECT_EQ(piece.t1, double(j + 1));
    }
}

TEST(CurvePatches, EveryPatchIsTheCurveOnItsInterval) {
    const std::vector<Curve> curves = {
        makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(100, 200, 0), Point(300, 250, 0), Point(400, 0, 0), Point(500, 90, 0)}),
        makeCurve(CurveKind::Quadratic, {Point(0, 0, 5), Point(150, 200, -20), Point(300, 50, 30)}, 3),
        makeCurve(CurveKind::Parabola, {Point(40, 10, 0), Point(-20, 80, 0), Point(100, -30, 0)}),
        makeCurve(CurveKind::Polynomial, kKnots),
        makeCurve(CurveKind::Hermite, kKnots),
    };
    for (const Curve& c : curves) {
        const CurvePatches patches(c);
        ASSERT_GE(patches.count(), 1u);
        for (size_t j = 0; j < patches.count(); ++j) {
            const std::vector<Point> P = controlsOf(patches, j);
            EXPECT_EQ(patches.degree(j), static_cast<int>(P.size()) - 1);
            const Domain d = patches.interval(j);
            for (int k = 0; k <= 10; ++k) {
                const double mu = k / 10.0;
                EXPECT_LT(dist(splinelab::test::bernsteinSumLD(P, mu), curveEval(c, d.t0 + mu * (d.t1 - d.t0))), 1e-9 * 500)
                    << kindName(c.kind) << " patch " << j << " mu " << mu;
            }
        }
    }
}

TEST(PatchAt, JointsBelongToThePatchTheyStartAndTheEndToTheLast) {
    const Curve c = makeCurve(CurveKind::Hermite, kKnots);  // 4 unit patches on [0, 4]
    const CurvePatches patches(c);
    for (size_t j = 0; j < 4; ++j) {
        const PatchAt at = patches.at(double(j));
        EXPECT_EQ(at.index, j);
        EXPECT_EQ(at.mu, 0.0);
        EXPECT_EQ(patches.at(j + 0.25).index, j);
        EXPECT_EQ(patches.at(j + 0.25).mu, 0.25);
    }
    EXPECT_EQ(patches.at(4.0).index, 3u);
    EXPECT_EQ(patches.at(4.0).mu, 1.0);
    EXPECT_EQ(patches.at(7.5).index, 3u);  // clamped to the domain
    EXPECT_EQ(patches.at(7.5).mu, 1.0);
    EXPECT_EQ(patches.at(-1.0).index, 0u);
    EXPECT_EQ(patches.at(-1.0).mu, 0.0);
    EXPECT_EQ(patches.at(std::nan("")).index, 0u);
    EXPECT_EQ(unitPatchAt(std::nextafter(3.0, 0.0), 4).index, 2u);

    // Unequal intervals: the quadratic's two halves, the polynomial's knot intervals.
    const Curve q = makeCurve(CurveKind::Quadratic, {Point(0.0), Point(1, 2, 0), Point(3, 0, 0)});
    const CurvePatches qp(q);
    EXPECT_EQ(qp.at(0.5).index, 1u);
    EXPECT_EQ(qp.at(0.5).mu, 0.0);
    EXPECT_EQ(qp.at(0.25).index, 0u);
    EXPECT_EQ(qp.at(0.25).mu, 0.5);
    EXPECT_EQ(qp.at(1.0).index, 1u);
    EXPECT_EQ(qp.at(1.0).mu, 1.0);
    const Curve poly = makeCurve(CurveKind::Polynomial, kKnots);  // knots at 0, 1/4, 1/2, 3/4, 1
    const CurvePatches pp(poly);
    EXPECT_EQ(pp.at(0.5).index, 2u);
    EXPECT_EQ(pp.at(0.5).mu, 0.0);
    EXPECT_EQ(pp.at(0.625).index, 2u);
    EXPECT_DOUBLE_EQ(pp.at(0.625).mu, 0.5);
    // Parabola: t is x; its patches run between the knots in the order of x.
    const Curve par = makeCurve(CurveKind::Parabola, {Point(40, 10, 0), Point(-20, 80, 0), Point(100, -30, 0)});
    const CurvePatches parp(par);
    EXPECT_EQ(parp.at(40.0).index, 1u);
    EXPECT_EQ(parp.at(40.0).mu, 0.0);
    EXPECT_EQ(parp.at(10.0).index, 0u);
    EXPECT_DOUBLE_EQ(parp.at(10.0).mu, 0.5);
}

TEST(PatchAt, TheConstructionShowsThePatchHoldingMuTimesK) {
    std::vector<Point> pts(10);
    for (int i = 0; i < 10; ++i) pts[i] = Point(i, i * i, 0);
    const CurvePatches patches(makeCurve(CurveKind::BezierSpline, pts));  // k = 3
    EXPECT_EQ(patches.atConstructionMu(0.0).index, 0u);
    EXPECT_EQ(patches.atConstructionMu(1.0 / 3.0).index, 1u);  // (1/3) 3 = 1 exactly: the joint starts patch 1
    EXPECT_EQ(patches.atConstructionMu(1.0 / 3.0).mu, 0.0);
    EXPECT_EQ(patches.atConstructionMu(0.5).index, 1u);
    EXPECT_EQ(patches.atConstructionMu(0.5).mu, 0.5);
    EXPECT_EQ(patches.atConstructionMu(1.0).index, 2u);
    EXPECT_EQ(patches.atConstructionMu(1.0).mu, 1.0);
    EXPECT_EQ(patches.atConstructionMu(2.0).index, 2u);  // clamped
    // A single Bezier: the construction's mu is the curve's.
    const CurvePatches one(makeCurve(CurveKind::Bezier, {Point(0.0), Point(1, 1, 0), Point(2, 0, 0)}));
    EXPECT_EQ(one.atConstructionMu(0.3).index, 0u);
    EXPECT_EQ(one.atConstructionMu(0.3).mu, 0.3);
}

TEST(Joints, AreThePatchBoundariesWithTheirPoints) {
    Curve c = makeCurve(CurveKind::Hermite, kKnots);
    for (bool closed : {false, true}) {
        c.closed = closed;
        const CurvePatches patches(c);
        ASSERT_EQ(patches.jointCount(), patches.count() + 1);
        for (size_t i = 0; i < patches.jointCount(); ++i) {
            EXPECT_EQ(patches.jointParameter(i), double(i));
            EXPECT_EQ(patches.jointPoint(i), kKnots[i % kKnots.size()]);
        }
        EXPECT_EQ(patches.closed(), closed);
        EXPECT_EQ(curveJoints(c).size(), patches.jointCount());
    }
    const Curve q = makeCurve(CurveKind::Quadratic, {Point(0.0), Point(1, 2, 0), Point(3, 0, 0)});
    const CurvePatches qp(q);
    ASSERT_EQ(qp.jointCount(), 3u);
    EXPECT_EQ(qp.jointParameter(1), 0.5);
    EXPECT_EQ(qp.jointPoint(1), Point(1, 2, 0));  // the middle knot, at mu = 1/2
    EXPECT_EQ(curveJoints(q), (std::vector<double>{0.0, 0.5, 1.0}));
    EXPECT_FALSE(qp.closed());
}

TEST(ClipRule, AllBeyondOneAndTheSameSide) {
    const Box2 box{{0, 0}, {10, 10}};
    const std::vector<Point> left = {Point(-1, -5, 0), Point(-2, 20, 0), Point(-0.5, 5, 0)};
    EXPECT_TRUE(allBeyondOneSide(left, box));
    const std::vector<Point> above = {Point(-5, 11, 0), Point(50, 12, 0)};
    EXPECT_TRUE(allBeyondOneSide(above, box));
    // Beyond two different sides (left, then below): the hull crosses the corner region, not provably out of sight.
    const std::vector<Point> corner = {Point(-1, 5, 0), Point(5, -1, 0)};
    EXPECT_FALSE(allBeyondOneSide(corner, box));
    const std::vector<Point> onEdge = {Point(0, 5, 0), Point(-3, 5, 0)};  // touching counts as inside
    EXPECT_FALSE(allBeyondOneSide(onEdge, box));
}

TEST(FlattenPatches, IsEachPatchsFlattenBezierWithTheClipRule) {
    std::vector<Point> knots;
    for (int i = 0; i < 12; ++i) knots.push_back(Point(i * 40.0, (i % 2 ? 60.0 : -30.0) + i, 0));
    Curve c = makeCurve(CurveKind::Hermite, knots);
    const AxisMap map{Point(2.0, -2.0, 1.0), Point(10.0, 400.0, 0.0)};
    const Box2 clip{{0, 0}, {400, 800}};  // x in pixels covers about the first five knots
    const double tol = 0.25;
    const CurvePatches patches(c);
    size_t clippedCount = 0, seen = 0;
    flattenPatches(patches, PatchFlattening{tol, map, clip}, [&](const FlatPatch& fp) {
        EXPECT_EQ(fp.index, seen++);
        std::vector<Point> mapped;
        for (const Point& p : controlsOf(patches, fp.index)) mapped.push_back(map.apply(p));
        const Domain d = patches.interval(fp.index);
        EXPECT_EQ(fp.clipped, allBeyondOneSide(mapped, clip));
        std::vector<FlatVertex> expected;
        if (fp.clipped) {
            ++clippedCount;
            expected = {{mapped.front(), d.t0}, {mapped.back(), d.t1}};
            // What the rule hides is really out of the box: the curve itself, sampled densely.
            for (int k = 0; k <= 64; ++k) {
                const Point p = map.apply(curveEval(c, d.t0 + k / 64.0));
                EXPECT_FALSE(p.x >= clip.min.x && p.x <= clip.max.x && p.y >= clip.min.y && p.y <= clip.max.y);
            }
        } else {
            flattenBezier(mapped, tol, d.t0, d.t1, expected, true);
        }
        ASSERT_EQ(fp.vertices.size(), expected.size());
        for (size_t i = 0; i < expected.size(); ++i) {
            EXPECT_EQ(fp.vertices[i].p, expected[i].p);
            EXPECT_EQ(fp.vertices[i].t, expected[i].t);
        }
    });
    EXPECT_EQ(seen, patches.count());
    EXPECT_GT(clippedCount, 0u);
    EXPECT_LT(clippedCount, patches.count());

    // A range of patches only, and the whole curve: the patches end to end with each joint once.
    seen = 0;
    flattenPatches(patches, PatchFlattening{tol, map, clip}, [&](const FlatPatch& fp) { EXPECT_EQ(fp.index, 3 + seen++); }, 3, 6);
    EXPECT_EQ(seen, 3u);
    std::vector<FlatVertex> joined;
    flattenPatches(patches, PatchFlattening{tol, map, clip}, [&](const FlatPatch& fp) {
        if (fp.index > 0) {
            EXPECT_EQ(joined.back().t, fp.vertices.front().t);
            EXPECT_EQ(joined.back().p, fp.vertices.front().p);
        }
        joined.insert(joined.end(), fp.vertices.begin() + (fp.index ? 1 : 0), fp.vertices.end());
    });
    const std::vector<FlatVertex> whole = flattenCurveMapped(c, tol, map, clip);
    ASSERT_EQ(whole.size(), joined.size());
    for (size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(whole[i].t, joined[i].t);
}

TEST(FlattenPatches, AHighDegreePolynomialIsSampledKnotIntervalByKnotInterval) {
    std::vector<Point> knots;
    for (int i = 0; i <= 30; ++i) knots.push_back(Point(i * 10.0, std::sin(i * 0.4) * 50.0, 0));
    const Curve c = makeCurve(CurveKind::Polynomial, knots);
    const CurvePatches patches(c);
    ASSERT_EQ(patches.count(), 30u);
    std::vector<FlatVertex> joined;
    flattenPatches(patches, PatchFlattening{0.1, AxisMap{}, std::nullopt}, [&](const FlatPatch& fp) {
        EXPECT_EQ(fp.vertices.front().t, fp.index / 30.0);
        EXPECT_EQ(fp.vertices.back().t, (fp.index + 1) / 30.0);
        for (const FlatVertex& v : fp.vertices) EXPECT_EQ(v.p, curveEval(c, v.t));  // on the barycentric form itself
        joined.insert(joined.end(), fp.vertices.begin() + (fp.index ? 1 : 0), fp.vertices.end());
    });
    const std::vector<FlatVertex> whole = flattenCurve(c, 0.1);
    ASSERT_EQ(whole.size(), joined.size());
    for (size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(whole[i].t, joined[i].t);
}

// Which patches a moved point changes, found by moving it and comparing every patch's control points before and
// after: every changed patch must be among patchesTouchedBy's (which may name a few more, never fewer).
TEST(PatchesTouchedBy, NamesEveryPatchAMovedPointChanges) {
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-100, 100);
    for (int round = 0; round < 60; ++round) {
        const bool spline = round % 3 == 0;
        const size_t n = spline ? 3 * (1 + round % 5) + 1 : 2 + static_cast<size_t>(round % 9);
        std::vector<Point> pts;
        for (size_t i = 0; i < n; ++i) pts.push_back(Point(u(gen), u(gen), 0));
        Curve c = makeCurve(spline ? CurveKind::BezierSpline : CurveKind::Hermite, pts);
        c.closed = !spline && n >= 3 && round % 2 == 1;
        const CurvePatches before(c);
        for (size_t k = 0; k < n; ++k) {
            Curve moved = c;
            moved.points[k] += Point(7.5, -3.25, 0);
            const CurvePatches after(moved);
            const auto ranges = patchesTouchedBy(c, k, k);
            auto named = [&](size_t j) {
                for (const PatchRange& r : ranges)
                    if (j >= r.first && j < r.last) return true;
                return false;
            };
            ASSERT_EQ(before.count(), after.count());
            for (size_t j = 0; j < before.count(); ++j) {
                const auto a = before.patch(j).ctrl, b = after.patch(j).ctrl;
                bool changed = false;
                for (size_t q = 0; q < a.size(); ++q) changed = changed || !(a[q] == b[q]);
                EXPECT_TRUE(!changed || named(j)) << "round " << round << " point " << k << " patch " << j;
            }
            // And no more than the rule: a hermite knot reaches four patches, a spline point at most two.
            size_t total = 0;
            for (const PatchRange& r : ranges) total += r.last - r.first;
            EXPECT_LE(total, spline ? 2u : 4u);
        }
    }
}

// A natural cubic's move reaches every patch, decaying about 0.268 a knot away: patchesTouchedBy names those that
// change by more than 1e-15 of the curve's size (rounding aside, the others change by under 6e-23 of the move),
// found by moving runs of knots (one or several, at the ends and inside; open, clamped, closed) and comparing
// every patch of a whole solve before and after. The patches made from kept derivatives (updated by
// updateNaturalCubicDerivatives) are those of the whole solve.
TEST(PatchesTouchedBy, NamesEveryNaturalCubicPatchThatMovesAboveRounding) {
    std::mt19937 gen(8);
    std::uniform_real_distribution<double> u(-100, 100);
    for (int variant = 0; variant < 3; ++variant)
        for (size_t n : {10u, 200u, 5000u}) {
            std::vector<Point> pts;
            for (size_t i = 0; i < n; ++i) pts.push_back(Point(u(gen), u(gen), 0));
            Curve c = makeCurve(CurveKind::NaturalCubic, pts);
            c.closed = variant == 2;
            if (variant == 1) c.endTangents = {Point(30, 10, 0), Point(-5, 60, 0)};
            const double size = std::sqrt(2.0) * 200;  // the knots' box, at most
            std::vector<Point> D = naturalCubicDerivatives(c.points, c.endTangents, c.closed);
            const int moves = n == 5000 ? 40 : 120;
            for (int m = 0; m < moves; ++m) {
                const size_t span = m % 4 == 0 ? std::min<size_t>(n, 1 + static_cast<size_t>(m) % 60) : 1;
                const size_t most = n - span;
                const size_t first = m % 3 == 0 ? std::min<size_t>(most, static_cast<size_t>(m) % 3)
                                   : m % 3 == 1 ? most - std::min<size_t>(most, static_cast<size_t>(m) % 4)
                                                : std::uniform_int_distribution<size_t>(0, most)(gen);
                const size_t last = first + span - 1;
                const CurvePatches before(c);
                std::vector<std::vector<Point>> was(before.count());
                for (size_t j = 0; j < before.count(); ++j) was[j] = before.patch(j).ctrl;
                for (size_t i = first; i <= last; ++i) c.points[i] += Point(u(gen), u(gen), 0);
                const CurvePatches after(c);
                const auto ranges = patchesTouchedBy(c, first, last);
                auto named = [&](size_t j) {
                    for (const PatchRange& r : ranges)
                        if (j >= r.first && j < r.last) return true;
                    return false;
                };
                ASSERT_EQ(was.size(), after.count());
                for (size_t j = 0; j < after.count(); ++j) {
                    const std::vector<Point> now = after.patch(j).ctrl;
                    double moved = 0;
                    for (size_t q = 0; q < 4; ++q) moved = std::max(moved, dist(was[j][q], now[q]));
                    ASSERT_TRUE(moved <= 1e-15 * size || named(j))
                        << "variant " << variant << " n " << n << " knots " << first << ".." << last << " patch " << j
                        << " moved " << moved;
                }
                size_t total = 0;
                for (const PatchRange& r : ranges) total += r.last - r.first;
                EXPECT_LE(total, span + 2 * kNaturalCubicWindow + 1);
                updateNaturalCubicDerivatives(c, first, last, D);
                const CurvePatches kept(c, &D);
                ASSERT_EQ(kept.count(), after.count());
                for (size_t j = 0; j < after.count(); ++j) {
                    const std::vector<Point> a = after.patch(j).ctrl, b = kept.patch(j).ctrl;
                    for (size_t q = 0; q < 4; ++q) ASSERT_LT(dist(a[q], b[q]), 1e-12 * size) << "patch " << j;
                }
            }
        }
}
