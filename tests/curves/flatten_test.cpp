// Flattening keeps its tolerance on hard curves, checked by dense evaluation with an independent Bernstein sum.
#include <gtest/gtest.h>

#include <random>

#include "curves/bezier.hpp"
#include "curves/flatten.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;

namespace {

// Worst distance of the true curve (independent Bernstein sum) from the polyline segment standing for it.
double worstDeviation(const std::vector<Point>& P, const std::vector<FlatVertex>& poly) {
    double worst = 0;
    for (size_t i = 0; i + 1 < poly.size(); ++i)
        for (int s = 0; s <= 200; ++s) {
            const double t = poly[i].t + (poly[i + 1].t - poly[i].t) * s / 200.0;
            worst = std::max(worst, splinelab::test::segmentDistance(splinelab::test::bernsteinSumLD(P, t),
                                                                     poly[i].p, poly[i + 1].p));
        }
    return worst;
}

void expectGoodFlattening(const std::vector<Point>& P, double tol, const char* what) {
    std::vector<FlatVertex> out;
    flattenBezier(P, tol, 0.0, 1.0, out);
    ASSERT_GE(out.size(), 2u) << what;
    EXPECT_EQ(out.front().t, 0.0) << what;
    EXPECT_EQ(out.back().t, 1.0) << what;
    EXPECT_EQ(out.front().p, P.front()) << what;
    EXPECT_LT(dist(out.back().p, P.back()), 1e-9 * (1 + dist(P.back(), Point(0.0)))) << what;
    for (size_t i = 1; i < out.size(); ++i) EXPECT_GT(out[i].t, out[i - 1].t) << what;
    double scale = 1;
    for (const Point& p : P) scale = std::max(scale, dist(p, Point(0.0)));
    for (const FlatVertex& v : out)
        EXPECT_LT(dist(v.p, splinelab::test::bernsteinSumLD(P, v.t)), 1e-12 * scale) << what << " vertex off the curve";
    EXPECT_LE(worstDeviation(P, out), tol * (1 + 1e-9)) << what;
}

}  // namespace

TEST(Flatten, HardCurvesKeepTheTolerance) {
    expectGoodFlattening({Point(0, 0, 0), Point(300, 300, 0), Point(0, 300, 0), Point(300, 0, 0)}, 0.25, "cusp");
    expectGoodFlattening({Point(0, 0, 0), Point(400, 300, 0), Point(-100, 300, 0), Point(300, 0, 0)}, 0.25, "loop");
    expectGoodFlattening({Point(0, 0, 0), Point(1000, 0, 0), Point(-500, 0, 0), Point(10, 0, 0)}, 0.25,
                         "collinear hairpin");
    expectGoodFlattening({Point(0, 0, 0), Point(1, 1, 0), Point(2, 2, 0), Point(3, 3, 0)}, 0.25, "straight line");
    expectGoodFlattening({Point(5, 5, 0), Point(5, 5, 0), Point(5, 5, 0), Point(5, 5, 0)}, 0.25, "all points equal");
    expectGoodFlattening({Point(0, 0, 0), Point(0, 0, 0), Point(100, 50, 0), Point(100, 50, 0)}, 0.25,
                         "coincident control points");
    expectGoodFlattening({Point(0, 0, 0), Point(1e5, 2e5, 0), Point(-1e5, 2e5, 0), Point(1e5, 0, 0)}, 0.25, "1e5 wide");
    expectGoodFlattening({Point(0, 0, 0), Point(0.1, 0.3, 0), Point(0.2, -0.1, 0), Point(0.3, 0, 0)}, 0.25,
                         "smaller than a pixel");
    expectGoodFlattening({Point(0, 0, 0), Point(100, 0, 50), Point(100, 100, -50), Point(0, 100, 0)}, 0.1, "3D");
    std::vector<Point> high;
    for (int i = 0; i <= 20; ++i) high.push_back(Point(i * 10, (i % 2) * 200, 0));
    expectGoodFlattening(high, 0.25, "degree 20 zigzag");
}

TEST(Flatten, SeededRandomCubicsKeepTheTolerance) {
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> u(0, 1000);
    for (int c = 0; c < 200; ++c) {
        const std::vector<Point> P{Point(u(rng), u(rng), 0), Point(u(rng), u(rng), 0), Point(u(rng), u(rng), 0),
                                   Point(u(rng), u(rng), 0)};
        expectGoodFlattening(P, 0.25, "random");
    }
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
}

TEST(WangFormula, UniformSegmentsWithinTolerance) {
    const std::vector<Point> P{Point(0, 0, 0), Point(400, 300, 0), Point(-100, 300, 0), Point(300, 0, 0)};
    const int n = wangSegmentCount(P, 0.25);
    std::vector<FlatVertex> poly;
    for (int i = 0; i <= n; ++i) poly.push_back({bezierEval(P, double(i) / n), double(i) / n});
    EXPECT_LE(flatteningDeviation(P, poly, 0, 1), 0.25);
    EXPECT_EQ(wangSegmentCount(std::vector<Point>{Point(0.0), Point(1, 1, 0)}, 0.25), 1);
}
