// Catmull-Rom curves against the mathematics: the Barry-Goldman pyramid, alpha 0 equal to the hermite kind with its
// default gradients, no cusp for the centripetal curve where the uniform one loops, coincident knots, refusals.
#include <gtest/gtest.h>

#include <random>

#include <glm/geometric.hpp>

#include "curves/catmull_rom.hpp"
#include "curves/curve.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;
using splinelab::test::makeCurve;

namespace {

Curve catmullRom(std::vector<Point> K, double alpha, bool closed = false, int dim = 2) {
    Curve c = makeCurve(CurveKind::CatmullRom, std::move(K), dim);
    c.alpha = alpha;
    c.closed = closed;
    return c;
}

// The Barry-Goldman pyramid at t in [t1, t2], written here from its definition (three linear levels).
Point barryGoldman(const Point& P0, const Point& P1, const Point& P2, const Point& P3, double alpha, double t) {
    const double t0 = 0, t1 = t0 + std::pow(glm::length(P1 - P0), alpha), t2 = t1 + std::pow(glm::length(P2 - P1), alpha),
                 t3 = t2 + std::pow(glm::length(P3 - P2), alpha);
    t = t1 + t * (t2 - t1);
    const Point A1 = (t1 - t) / (t1 - t0) * P0 + (t - t0) / (t1 - t0) * P1;
    const Point A2 = (t2 - t) / (t2 - t1) * P1 + (t - t1) / (t2 - t1) * P2;
    const Point A3 = (t3 - t) / (t3 - t2) * P2 + (t - t2) / (t3 - t2) * P3;
    const Point B1 = (t2 - t) / (t2 - t0) * A1 + (t - t0) / (t2 - t0) * A2;
    const Point B2 = (t3 - t) / (t3 - t1) * A2 + (t - t1) / (t3 - t1) * A3;
    return (t2 - t) / (t2 - t1) * B1 + (t - t1) / (t2 - t1) * B2;
}

std::vector<Point> randomKnots(size_t n, int dim, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-100, 100);
    std::vector<Point> K(n);
    for (Point& k : K) k = Point(U(rng), U(rng), dim == 3 ? U(rng) : 0.0);
    return K;
}

}  // namespace

TEST(CatmullRom, EverySegmentIsTheBarryGoldmanCubic) {
    for (double alpha : {0.0, 0.25, 0.5, 1.0})
        for (int dim : {2, 3}) {
            const std::vector<Point> K = randomKnots(7, dim, 3);
            const Curve c = catmullRom(K, alpha, false, dim);
            ASSERT_FALSE(curveProblem(c));
            EXPECT_EQ(curveDomain(c).t1, 6.0);
            for (size_t j = 1; j + 2 < K.size(); ++j)
                for (int k = 0; k <= 20; ++k) {
                    const double s = k / 20.0;
                    EXPECT_LT(dist(curveEval(c, j + s), barryGoldman(K[j - 1], K[j], K[j + 1], K[j + 2], alpha, s)), 1e-10)
                        << "alpha " << alpha << " segment " << j << " s " << s;
                }
            // The open ends use the phantoms 2 P_0 - P_1 and 2 P_(n-1) - P_(n-2).
            const size_t n = K.size();
            for (int k = 0; k <= 20; ++k) {
                const double s = k / 20.0;
                EXPECT_LT(dist(curveEval(c, s), barryGoldman(2.0 * K[0] - K[1], K[0], K[1], K[2], alpha, s)), 1e-10);
                EXPECT_LT(dist(curveEval(c, n - 2 + s), barryGoldman(K[n - 3], K[n - 2], K[n - 1], 2.0 * K[n - 1] - K[n - 2], alpha, s)),
                          1e-10);
            }
            for (size_t i = 0; i < n; ++i) EXPECT_LT(dist(curveEval(c, static_cast<double>(i)), K[i]), 1e-12);  // interpolates
        }
}

TEST(CatmullRom, AlphaZeroIsHermiteWithItsDefaultGradients) {
    for (int closed = 0; closed < 2; ++closed) {
        const std::vector<Point> K = randomKnots(6, 2, 7);
        const Curve c = catmullRom(K, 0.0, closed);
        Curve h = makeCurve(CurveKind::Hermite, K);
        h.closed = closed;
        const std::vector<BezierPiece> a = curveBezierPieces(c), b = curveBezierPieces(h);
        ASSERT_EQ(a.size(), b.size());
        for (size_t j = 0; j < a.size(); ++j)
            for (size_t k = 0; k < 4; ++k) EXPECT_LT(dist(a[j].ctrl[k], b[j].ctrl[k]), 1e-12) << j << "," << k;
        for (int k = 0; k <= 100; ++k) {
            const double t = curveDomain(c).t1 * k / 100.0;
            EXPECT_LT(dist(curveEval(c, t), curveEval(h, t)), 1e-12);
        }
    }
}

TEST(CatmullRom, CentripetalHasNoCuspWhereUniformLoops) {
    // Two close knots between two far ones: the uniform curve's tangents are far longer than the middle segment.
    const std::vector<Point> K{Point(0, 0, 0), Point(10, 10, 0), Point(11, 10, 0), Point(21, 0, 0)};
    auto minSpeed = [](const Curve& c, size_t j) {
        double v = 1e300;
        for (int k = 1; k < 1000; ++k) v = std::min(v, glm::length(curveDeriv(c, j + k / 1000.0)));
        return v;
    };
    // The middle segment's x: uniform goes backwards (a loop), so x is not monotone; centripetal's is.
    auto xMonotone = [](const Curve& c) {
        for (int k = 0; k < 1000; ++k)
            if (curveEval(c, 1 + (k + 1) / 1000.0).x < curveEval(c, 1 + k / 1000.0).x) return false;
        return true;
    };
    const Curve uniform = catmullRom(K, 0.0), centripetal = catmullRom(K, 0.5);
    EXPECT_FALSE(xMonotone(uniform));
    EXPECT_TRUE(xMonotone(centripetal));
    // Inside every segment the centripetal curve's speed is bounded away from zero (relative to the chord).
    for (size_t j = 0; j < 3; ++j) EXPECT_GT(minSpeed(centripetal, j), 0.1 * glm::length(K[j + 1] - K[j])) << j;
}

TEST(CatmullRom, CoincidentKnotsGiveADefinedCurve) {
    for (double alpha : {0.0, 0.5, 1.0}) {
        const Curve c = catmullRom({Point(0, 0, 0), Point(0, 0, 0), Point(10, 5, 0), Point(10, 5, 0), Point(20, 0, 0)}, alpha);
        ASSERT_FALSE(curveProblem(c));
        for (int k = 0; k <= 400; ++k) {
            const Point p = curveEval(c, 4.0 * k / 400.0), d = curveDeriv(c, 4.0 * k / 400.0);
            EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(d.x) && std::isfinite(d.y)) << alpha << " " << k;
        }
        for (const BezierPiece& b : curveBezierPieces(c))
            for (const Point& q : b.ctrl) EXPECT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
        if (alpha > 0) {
            EXPECT_LT(dist(curveEval(c, 0.5), Point(0, 0, 0)), 1e-15);  // between equal knots: that point
        }
        EXPECT_LT(dist(curveEval(c, 3.0), Point(10, 5, 0)), 1e-12);
    }
}

TEST(CatmullRom, ClosedWrapsAround) {
    const std::vector<Point> K = randomKnots(5, 2, 1);
    const Curve c = catmullRom(K, 0.5, true);
    ASSERT_FALSE(curveProblem(c));
    EXPECT_EQ(curveDomain(c).t1, 5.0);
    EXPECT_LT(dist(curveEval(c, 5.0), K[0]), 1e-12);
    EXPECT_LT(dist(curveDeriv(c, 0.0) / glm::length(curveDeriv(c, 0.0)), curveDeriv(c, 5.0) / glm::length(curveDeriv(c, 5.0))), 1e-12);
    for (int k = 0; k <= 20; ++k)
        EXPECT_LT(dist(curveEval(c, 4 + k / 20.0), barryGoldman(K[3], K[4], K[0], K[1], 0.5, k / 20.0)), 1e-10);
}

TEST(CatmullRom, Refusals) {
    auto issue = [](const Curve& c) {
        const auto i = curveIssue(c);
        return i ? i->place + " | " + i->message : std::string("none");
    };
    Curve c = catmullRom({Point(0.0)}, 0.5);
    EXPECT_EQ(issue(c), "points | a catmull-rom needs at least 2 knots, got 1");
    c.points.push_back(Point(1, 0, 0));
    c.closed = true;
    EXPECT_EQ(issue(c), "points | a closed catmull-rom needs at least 3 knots, got 2");
    c.closed = false;
    c.alpha = 1.5;
    EXPECT_EQ(issue(c), "alpha | expected a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got 1.5");
    c.alpha = -0.25;
    EXPECT_EQ(issue(c), "alpha | expected a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got -0.25");
    c.alpha = NAN;
    EXPECT_EQ(issue(c), "alpha | expected a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got nan");
    c.alpha = 1.0;
    EXPECT_EQ(issue(c), "none");
    Curve b = makeCurve(CurveKind::Bezier, {Point(0.0), Point(1, 0, 0)});
    b.alpha = 0.0;
    EXPECT_EQ(issue(b), "alpha | only catmull-rom curves have alpha");
}
