// Flattening keeps its tolerance on hard curves, checked by dense evaluation with an independent Bernstein sum;
// its segment count stays near the optimum integral of sqrt(|curvature| / (8 tol)) ds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "curves/bezier.hpp"
#include "curves/flatten.hpp"
#include "curves/flatten_reference.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;

namespace {

// Worst distance of the true curve (independent Bernstein sum) from the polyline segment standing for it, at
// `samples` + 1 parameters per segment.
double worstDeviation(const std::vector<Point>& P, const std::vector<FlatVertex>& poly, double t0 = 0.0,
                      double t1 = 1.0, int samples = 200) {
    double worst = 0;
    for (size_t i = 0; i + 1 < poly.size(); ++i)
        for (int s = 0; s <= samples; ++s) {
            const double t = poly[i].t + (poly[i + 1].t - poly[i].t) * s / samples;
            const Point p = splinelab::test::bernsteinSumLD(P, (t - t0) / (t1 - t0));
            worst = std::max(worst, splinelab::test::segmentDistance(p, poly[i].p, poly[i + 1].p));
        }
    return worst;
}

double pointScale(const std::vector<Point>& P) {
    double scale = 1;
    for (const Point& p : P) scale = std::max(scale, dist(p, Point(0.0)));
    return scale;
}

// The whole contract: ends exact, parameters strictly increasing, vertices on the curve, the tolerance kept.
std::vector<FlatVertex> expectGoodFlattening(const std::vector<Point>& P, double tol, const char* what,
                                             int samples = 200) {
    std::vector<FlatVertex> out;
    flattenBezier(P, tol, 0.0, 1.0, out);
    EXPECT_GE(out.size(), 2u) << what;
    if (out.size() < 2) return out;
    EXPECT_EQ(out.front().t, 0.0) << what;
    EXPECT_EQ(out.back().t, 1.0) << what;
    EXPECT_EQ(out.front().p, P.front()) << what;
    EXPECT_EQ(out.back().p, P.back()) << what;
    for (size_t i = 1; i < out.size(); ++i) EXPECT_GT(out[i].t, out[i - 1].t) << what << " at vertex " << i;
    const double scale = pointScale(P);
    for (const FlatVertex& v : out) {
        EXPECT_TRUE(std::isfinite(v.p.x) && std::isfinite(v.p.y) && std::isfinite(v.p.z)) << what;
        EXPECT_LT(dist(v.p, splinelab::test::bernsteinSumLD(P, v.t)), 1e-12 * scale) << what << " vertex off the curve";
    }
    EXPECT_LE(worstDeviation(P, out, 0.0, 1.0, samples), tol * (1 + 1e-9)) << what;
    return out;
}

std::vector<Point> randomCubic(std::mt19937& rng, double size) {
    std::uniform_real_distribution<double> u(0, size);
    return {Point(u(rng), u(rng), 0), Point(u(rng), u(rng), 0), Point(u(rng), u(rng), 0), Point(u(rng), u(rng), 0)};
}

}  // namespace

TEST(Flatten, HardCurvesKeepTheTolerance) {
    expectGoodFlattening({Point(0, 0, 0), Point(300, 300, 0), Point(0, 300, 0), Point(300, 0, 0)}, 0.25, "cusp");
    expectGoodFlattening({Point(0, 0, 0), Point(400, 300, 0), Point(-100, 300, 0), Point(300, 0, 0)}, 0.25, "loop");
    expectGoodFlattening({Point(0, 0, 0), Point(300, 300, 0), Point(1e-6, 300, 0), Point(300, 0, 0)}, 0.25,
                         "near cusp");
    expectGoodFlattening({Point(0, 0, 0), Point(1000, 0, 0), Point(-500, 0, 0), Point(10, 0, 0)}, 0.25,
                         "collinear hairpin");
    expectGoodFlattening({Point(0, 0, 0), Point(1000, 1e-3, 0), Point(-500, 0, 0), Point(10, 1e-3, 0)}, 0.25,
                         "nearly collinear hairpin");
    expectGoodFlattening({Point(0, 0, 0), Point(1000, 0, 0), Point(0, 0, 0)}, 0.25, "quadratic hairpin");
    expectGoodFlattening({Point(0, 0, 0), Point(500, 1000, 0), Point(1000, 0, 0)}, 0.25, "quadratic");
    expectGoodFlattening({Point(0, 0, 0), Point(1, 1, 0), Point(2, 2, 0), Point(3, 3, 0)}, 0.25, "straight line");
    expectGoodFlattening({Point(5, 5, 0), Point(5, 5, 0), Point(5, 5, 0), Point(5, 5, 0)}, 0.25, "all points equal");
    expectGoodFlattening({Point(5, 5, 0), Point(5, 5, 0), Point(5, 5, 0)}, 0.25, "all points equal, quadratic");
    expectGoodFlattening({Point(0, 0, 0), Point(0, 0, 0), Point(100, 50, 0), Point(100, 50, 0)}, 0.25,
                         "coincident control points");
    expectGoodFlattening({Point(0, 0, 0), Point(100, 50, 0), Point(0, 0, 0), Point(0, 0, 0)}, 0.25,
                         "closed on itself");
    expectGoodFlattening({Point(0, 0, 0), Point(1e5, 2e5, 0), Point(-1e5, 2e5, 0), Point(1e5, 0, 0)}, 0.25, "1e5 wide");
    expectGoodFlattening({Point(0, 0, 0), Point(0.1, 0.3, 0), Point(0.2, -0.1, 0), Point(0.3, 0, 0)}, 0.25,
                         "smaller than a pixel");
    expectGoodFlattening({Point(1e6, 1e6, 0), Point(1e6 + 300, 1e6 + 300, 0), Point(1e6, 1e6 + 300, 0),
                          Point(1e6 + 300, 1e6, 0)},
                         0.25, "far from the origin");
    expectGoodFlattening({Point(0, 0, 0), Point(100, 0, 50), Point(100, 100, -50), Point(0, 100, 0)}, 0.1, "3D");
    expectGoodFlattening({Point(0, 0, 0), Point(1e5, 0, 1e5), Point(-1e5, 1e5, 0), Point(0, 0, 1e5)}, 0.25,
                         "3D, 1e5 wide");
    expectGoodFlattening({Point(0, 0, 0), Point(400, 300, 0), Point(-100, 300, 0), Point(300, 0, 0)}, 1e-4,
                         "loop at a fine tolerance", 16);
    std::vector<Point> high;
    for (int i = 0; i <= 20; ++i) high.push_back(Point(i * 10, (i % 2) * 200, 0));
    expectGoodFlattening(high, 0.25, "degree 20 zigzag");
    std::vector<Point> hairpin5{Point(0, 0, 0), Point(1000, 0, 0), Point(-800, 0, 0), Point(900, 0, 0),
                                Point(-300, 0, 0), Point(50, 0, 0)};
    expectGoodFlattening(hairpin5, 0.25, "degree 5 collinear hairpins");
}

TEST(Flatten, DegreeFiveAndThirtyKeepTheTolerance) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1000);
    for (int c = 0; c < 20; ++c) {
        std::vector<Point> P;
        for (int i = 0; i <= 5; ++i) P.push_back(Point(u(rng), u(rng), 0));
        expectGoodFlattening(P, 0.25, "random degree 5", 32);
    }
    std::vector<Point> P;
    for (int i = 0; i <= 30; ++i) P.push_back(Point(u(rng), u(rng), u(rng)));
    expectGoodFlattening(P, 0.25, "random degree 30 in 3D", 32);
}

TEST(Flatten, SeededRandomCubicsKeepTheTolerance) {
    std::mt19937 rng(2026);
    for (int c = 0; c < 2000; ++c) expectGoodFlattening(randomCubic(rng, 1000), 0.25, "random", 48);
}

TEST(Flatten, SeededRandomCubicsAreWithinTwentyPercentOfTheOptimum) {
    // Near-optimality as a count (not a timing): the bound is 1.2x; the method lands near 1.15x.
    std::mt19937 rng(5);
    double ours = 0, optimum = 0;
    std::vector<FlatVertex> out;
    for (int c = 0; c < 2000; ++c) {
        const std::vector<Point> P = randomCubic(rng, 1000);
        out.clear();
        flattenBezier(P, 0.25, 0, 1, out);
        ours += static_cast<double>(out.size() - 1);
        optimum += flatteningOptimumSegments(P, 0.25);
    }
    EXPECT_LE(ours, 1.2 * optimum);
    EXPECT_GE(ours, 0.98 * optimum);  // below the optimum would mean the optimum is mis-computed
}

TEST(Flatten, OptimumOfAParabolaMatchesItsIntegral) {
    // y = x^2 on [-1, 1] as a quadratic Bezier: sqrt(kappa) ds = sqrt(2) (1 + 4 x^2)^(-1/4) dx.
    const std::vector<Point> P{Point(-1, 1, 0), Point(0, -1, 0), Point(1, 1, 0)};
    double integral = 0;
    const int n = 200000;  // Simpson, written here independently of the library
    for (int i = 0; i <= n; ++i) {
        const double x = -1.0 + 2.0 * i / n;
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        integral += w * std::sqrt(2.0) * std::pow(1 + 4 * x * x, -0.25);
    }
    integral *= (2.0 / n) / 3.0;
    const double tol = 1e-3;
    EXPECT_NEAR(flatteningOptimumSegments(P, tol), integral / std::sqrt(8 * tol), 1e-6 * integral);
    EXPECT_EQ(flatteningOptimumSegments(std::vector<Point>{Point(0.0), Point(1, 1, 0), Point(2, 2, 0)}, tol), 0.0);
}

TEST(Flatten, DegenerateInputIsBoundedAndNaNFree) {
    std::vector<FlatVertex> out;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    // A non-finite control point: no proof can hold, so the chord; nothing loops.
    flattenBezier(std::vector<Point>{Point(0, 0, 0), Point(nan, 0, 0), Point(1, 1, 0), Point(2, 0, 0)}, 0.25, 0, 1, out);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out.back().t, 1.0);
    out.clear();
    flattenBezier(std::vector<Point>{Point(0, 0, 0), Point(inf, 0, 0), Point(2, 0, 0)}, 0.25, 0, 1, out);
    EXPECT_EQ(out.size(), 2u);
    // A tolerance of zero or NaN: as fine as the segment cap allows, and no more.
    for (double tol : {0.0, nan, -1.0}) {
        out.clear();
        flattenBezier(std::vector<Point>{Point(0, 0, 0), Point(1, 2, 0), Point(3, 2, 0), Point(4, 0, 0)}, tol, 0, 1, out);
        EXPECT_GE(out.size(), 2u);
        EXPECT_LE(out.size(), (1u << 20) + 2u);
        for (size_t i = 1; i < out.size(); ++i) ASSERT_GT(out[i].t, out[i - 1].t);
    }
    // An infinite tolerance: one segment.
    out.clear();
    flattenBezier(std::vector<Point>{Point(0, 0, 0), Point(1, 2, 0), Point(3, 2, 0), Point(4, 0, 0)}, inf, 0, 1, out);
    EXPECT_EQ(out.size(), 2u);
    // One point, and a line.
    out.clear();
    flattenBezier(std::vector<Point>{Point(1, 2, 3)}, 0.25, 0, 1, out);
    EXPECT_EQ(out.size(), 1u);
    out.clear();
    flattenBezier(std::vector<Point>{Point(1, 2, 3), Point(4, 5, 6)}, 0.25, 0, 1, out);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[1].p, Point(4, 5, 6));
}

TEST(Flatten, ACurveTooLargeForItsToleranceStopsAtTheCap) {
    // 1e12 wide at 0.25 would need ~1e7 segments: the cap (2^20 per piece) bounds time and memory instead.
    const std::vector<Point> P{Point(0, 0, 0), Point(1e12, 2e12, 0), Point(-1e12, 2e12, 0), Point(1e12, 0, 0)};
    std::vector<FlatVertex> out;
    flattenBezier(P, 0.25, 0, 1, out);
    EXPECT_LE(out.size(), (1u << 20) + 2u);
    EXPECT_EQ(out.back().t, 1.0);
    for (size_t i = 1; i < out.size(); ++i) ASSERT_GT(out[i].t, out[i - 1].t);
}

TEST(Flatten, ParameterRangeIsMappedAndChainsDoNotRepeatJoints) {
    const std::vector<Point> a{Point(0, 0, 0), Point(1, 2, 0), Point(3, 2, 0), Point(4, 0, 0)};
    const std::vector<Point> b{Point(4, 0, 0), Point(5, -2, 0), Point(7, -2, 0), Point(8, 0, 0)};
    std::vector<FlatVertex> out;
    flattenBezier(a, 0.01, 0.0, 1.0, out, true);
    const size_t first = out.size();
    flattenBezier(b, 0.01, 1.0, 2.0, out, false);
    EXPECT_EQ(out[first - 1].t, 1.0);
    EXPECT_GT(out[first].t, 1.0);
    EXPECT_EQ(out.back().t, 2.0);
    for (size_t i = 1; i < out.size(); ++i) EXPECT_GT(out[i].t, out[i - 1].t);
}

TEST(Flatten, FarParameterRangesStayStrictlyIncreasing) {
    // Patch 99999 of a long chain: parameters near 1e5 have a gap of 1.5e-11, far coarser than a fine flattening.
    const std::vector<Point> P{Point(0, 0, 0), Point(1e5, 2e5, 0), Point(-1e5, 2e5, 0), Point(1e5, 0, 0)};
    std::vector<FlatVertex> out;
    flattenBezier(P, 1e-3, 99999.0, 100000.0, out);
    EXPECT_EQ(out.front().t, 99999.0);
    EXPECT_EQ(out.back().t, 100000.0);
    for (size_t i = 1; i < out.size(); ++i) ASSERT_GT(out[i].t, out[i - 1].t);
    EXPECT_LE(worstDeviation(P, out, 99999.0, 100000.0, 8), 1e-3 * (1 + 1e-6));
}

TEST(WangFormula, UniformSegmentsWithinTolerance) {
    const std::vector<Point> P{Point(0, 0, 0), Point(400, 300, 0), Point(-100, 300, 0), Point(300, 0, 0)};
    const int n = wangSegmentCount(P, 0.25);
    std::vector<FlatVertex> poly;
    for (int i = 0; i <= n; ++i) poly.push_back({bezierEval(P, double(i) / n), double(i) / n});
    EXPECT_LE(flatteningDeviation(P, poly, 0, 1), 0.25);
    EXPECT_EQ(wangSegmentCount(std::vector<Point>{Point(0.0), Point(1, 1, 0)}, 0.25), 1);
}

TEST(WangFormula, UniformFlattenerHasWangsCountEvenSpacingAndTheTolerance) {
    std::mt19937 rng(11);
    for (int c = 0; c < 50; ++c) {
        const std::vector<Point> P = randomCubic(rng, 1000);
        std::vector<FlatVertex> out;
        flattenBezierUniformWang(P, 0.25, 0, 1, out);
        ASSERT_EQ(out.size(), static_cast<size_t>(wangSegmentCount(P, 0.25)) + 1);
        for (size_t i = 0; i < out.size(); ++i) {
            EXPECT_NEAR(out[i].t, double(i) / (out.size() - 1), 1e-15);
            EXPECT_LT(dist(out[i].p, splinelab::test::bernsteinSumLD(P, out[i].t)), 1e-9);
        }
        EXPECT_LE(worstDeviation(P, out, 0, 1, 16), 0.25 * (1 + 1e-9));
        // Ours never needs more segments than the uniform flattening that Wang's bound proves.
        std::vector<FlatVertex> adaptive;
        flattenBezier(P, 0.25, 0, 1, adaptive);
        EXPECT_LE(adaptive.size(), out.size());
    }
}

namespace {
// Fills the stack below the caller with one byte (0xFF makes every double a NaN), so that a read of memory the
// flattener never wrote shows up as a different result.
[[gnu::noinline]] void scribbleStack(unsigned char byte) {
    volatile unsigned char buf[256 * 1024];
    for (size_t i = 0; i < sizeof buf; ++i) buf[i] = byte;
}

[[gnu::noinline]] std::vector<FlatVertex> flattenAfterScribble(const std::vector<Point>& P, unsigned char byte) {
    scribbleStack(byte);
    std::vector<FlatVertex> out;
    flattenBezier(P, 0.25, 0.0, 1.0, out);
    return out;
}
}  // namespace

TEST(Flatten, ResultDoesNotDependOnWhatTheStackHeld) {
    // A scratch value read before it is written (once, panel 0's running count) made the vertices depend on the
    // caller's stack: the same curve must give the same bits whatever memory held before.
    std::mt19937 rng(11);
    for (int c = 0; c < 200; ++c) {
        const std::vector<Point> P = randomCubic(rng, 1000);
        const std::vector<FlatVertex> a = flattenAfterScribble(P, 0x00), b = flattenAfterScribble(P, 0xFF),
                                      d = flattenAfterScribble(P, 0x3C);
        ASSERT_EQ(a.size(), b.size()) << "curve " << c;
        ASSERT_EQ(a.size(), d.size()) << "curve " << c;
        for (size_t i = 0; i < a.size(); ++i) {
            ASSERT_EQ(a[i].t, b[i].t) << "curve " << c << " vertex " << i;
            ASSERT_EQ(a[i].t, d[i].t) << "curve " << c << " vertex " << i;
            ASSERT_EQ(a[i].p, b[i].p) << "curve " << c << " vertex " << i;
        }
    }
}
