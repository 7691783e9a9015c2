// Bezier identities from the lecture: Bernstein weights, de Casteljau = Bernstein blend, end conditions,
// derivative, splitting and degree elevation.
#include <gtest/gtest.h>

#include <random>

#include "curves/bezier.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;

namespace {
std::vector<Point> randomPoints(int count, unsigned seed, double scale = 100.0, bool is3d = false) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-scale, scale);
    std::vector<Point> P(static_cast<size_t>(count));
    for (Point& p : P) p = Point(u(rng), u(rng), is3d ? u(rng) : 0.0);
    return P;
}
}  // namespace

TEST(Bernstein, WeightsAreNonNegativeAndSumToOne) {
    for (int n = 0; n <= 40; ++n)
        for (double mu : {0.0, 1e-9, 0.1, 0.25, 1.0 / 3.0, 0.5, 0.77, 0.999, 1.0}) {
            const std::vector<double> w = bernsteinWeights(n, mu);
            ASSERT_EQ(w.size(), static_cast<size_t>(n + 1));
            double sum = 0;
            for (double x : w) {
                EXPECT_GE(x, 0.0);
                sum += x;
            }
            EXPECT_NEAR(sum, 1.0, 1e-14) << "n=" << n << " mu=" << mu;
        }
}

TEST(Bernstein, WeightIsBinomialTimesPowersOfMuAndOneMinusMu) {
    for (int n = 1; n <= 12; ++n)
        for (int i = 0; i <= n; ++i)
            for (double mu : {0.0, 0.2, 0.5, 0.9, 1.0}) {
                const double expected = static_cast<double>(splinelab::test::bernsteinLD(n, i, mu));
                EXPECT_NEAR(bernsteinWeight(n, i, mu), expected, 1e-15);
                EXPECT_NEAR(bernsteinWeights(n, mu)[static_cast<size_t>(i)], expected, 1e-15);
            }
}

TEST(Bernstein, LectureMisprintIMinusMuIsNotTheWeight) {
    // The lecture prints (i - mu)^(N-i); with it the weights would not sum to one.
    const int n = 3;
    const double mu = 0.3;
    double misprinted = 0;
    for (int i = 0; i <= n; ++i) misprinted += binomial(n, i) * std::pow(mu, i) * std::pow(i - mu, n - i);
    double correct = 0;
    for (int i = 0; i <= n; ++i) correct += bernsteinWeight(n, i, mu);
    EXPECT_NEAR(correct, 1.0, 1e-15);
    EXPECT_GT(std::abs(misprinted - 1.0), 0.05);
}

TEST(Binomial, SmallValues) {
    EXPECT_EQ(binomial(4, 2), 6.0);
    EXPECT_EQ(binomial(10, 3), 120.0);
    EXPECT_EQ(binomial(30, 15), 155117520.0);
    EXPECT_EQ(binomial(5, -1), 0.0);
    EXPECT_EQ(binomial(5, 6), 0.0);
}

TEST(DeCasteljau, EqualsBernsteinBlend) {
    for (int count = 2; count <= 16; ++count) {
        const auto P = randomPoints(count, 7u + static_cast<unsigned>(count), 100.0, true);
        for (int k = 0; k <= 20; ++k) {
            const double mu = k / 20.0;
            const Point ref = splinelab::test::bernsteinSumLD(P, mu);
            EXPECT_LT(dist(bezierEval(P, mu), ref), 1e-11) << count << " " << mu;
            EXPECT_LT(dist(bernsteinBlend(P, mu), ref), 1e-11);
        }
    }
}

TEST(DeCasteljau, StableAtDegreeThirtyAndSixty) {
    for (int count : {31, 61}) {
        const auto P = randomPoints(count, 99u, 1000.0);
        for (int k = 0; k <= 50; ++k) {
            const double mu = k / 50.0;
            EXPECT_LT(dist(bezierEval(P, mu), splinelab::test::bernsteinSumLD(P, mu)), 1e-9) << count << " " << mu;
        }
    }
}

TEST(DeCasteljau, ExpandedCubicHasThreeMuSquaredOneMinusMuOnP2) {
    // P(mu) = (1-mu)^3 P0 + 3 mu (1-mu)^2 P1 + 3 mu^2 (1-mu) P2 + mu^3 P3 (the lecture misprints the P2 term).
    const auto P = randomPoints(4, 3u);
    for (double mu : {0.1, 0.35, 0.5, 0.8}) {
        const double u = 1 - mu;
        const Point expanded = u * u * u * P[0] + 3 * mu * u * u * P[1] + 3 * mu * mu * u * P[2] + mu * mu * mu * P[3];
        EXPECT_LT(dist(bezierEval(P, mu), expanded), 1e-12);
    }
}

TEST(DeCasteljau, LevelsShrinkByOneAndEndAtThePoint) {
    const auto P = randomPoints(6, 5u);
    const double mu = 0.3;
    const auto levels = deCasteljauLevels(P, mu);
    ASSERT_EQ(levels.size(), 6u);
    for (size_t k = 0; k < levels.size(); ++k) ASSERT_EQ(levels[k].size(), 6 - k);
    for (size_t k = 1; k < levels.size(); ++k)
        for (size_t i = 0; i < levels[k].size(); ++i)
            EXPECT_LT(dist(levels[k][i], (1 - mu) * levels[k - 1][i] + mu * levels[k - 1][i + 1]), 1e-12);
    EXPECT_LT(dist(levels.back()[0], splinelab::test::bernsteinSumLD(P, mu)), 1e-12);
}

TEST(Bezier, InterpolatesEndsAndEndSlopesFollowTheControlPolygon) {
    for (int count = 2; count <= 10; ++count) {
        const auto P = randomPoints(count, 11u + static_cast<unsigned>(count));
        const int n = count - 1;
        EXPECT_EQ(bezierEval(P, 0.0), P.front());
        EXPECT_EQ(bezierEval(P, 1.0), P.back());
        EXPECT_LT(dist(bezierDeriv(P, 0.0), double(n) * (P[1] - P[0])), 1e-10);
        EXPECT_LT(dist(bezierDeriv(P, 1.0), double(n) * (P[static_cast<size_t>(n)] - P[static_cast<size_t>(n - 1)])), 1e-10);
    }
}

TEST(Bezier, DerivativeAgreesWithCentralFiniteDifferences) {
    const auto P = randomPoints(7, 21u, 10.0, true);
    const double h = 1e-5;
    for (double mu : {0.1, 0.4, 0.6, 0.9}) {
        const Point fd = (bernsteinBlend(P, mu + h) - bernsteinBlend(P, mu - h)) / (2 * h);
        EXPECT_LT(dist(bezierDeriv(P, mu), fd), 1e-5);
    }
}

TEST(Bezier, SplitHalvesReproduceTheCurve) {
    const auto P = randomPoints(5, 31u, 100.0, true);
    for (double s : {0.25, 0.5, 0.71}) {
        const BezierHalves h = bezierSplit(P, s);
        ASSERT_EQ(h.left.size(), P.size());
        ASSERT_EQ(h.right.size(), P.size());
        EXPECT_EQ(h.left.back(), h.right.front());
        for (int k = 0; k <= 10; ++k) {
            const double u = k / 10.0;
            EXPECT_LT(dist(bezierEval(h.left, u), splinelab::test::bernsteinSumLD(P, s * u)), 1e-11);
            EXPECT_LT(dist(bezierEval(h.right, u), splinelab::test::bernsteinSumLD(P, s + (1 - s) * u)), 1e-11);
        }
    }
}

TEST(Bezier, SubsegmentIsTheCurveOnAnInterval) {
    const auto P = randomPoints(4, 41u);
    const auto S = bezierSubsegment(P, 0.2, 0.7);
    for (int k = 0; k <= 10; ++k) {
        const double u = k / 10.0;
        EXPECT_LT(dist(bezierEval(S, u), splinelab::test::bernsteinSumLD(P, 0.2 + 0.5 * u)), 1e-11);
    }
}

TEST(Bezier, DegreeElevationKeepsTheCurve) {
    const auto P = randomPoints(4, 51u, 100.0, true);
    auto Q = bezierElevate(P);
    ASSERT_EQ(Q.size(), 5u);
    Q = bezierElevate(Q);
    for (int k = 0; k <= 20; ++k) {
        const double u = k / 20.0;
        EXPECT_LT(dist(bezierEval(Q, u), splinelab::test::bernsteinSumLD(P, u)), 1e-11);
    }
}

TEST(Bezier, DegenerateInputs) {
    const std::vector<Point> one{Point(3, 4, 0)};
    EXPECT_EQ(bezierEval(one, 0.5), one[0]);
    EXPECT_EQ(bezierDeriv(one, 0.5), Point(0.0));
    const std::vector<Point> same(5, Point(1, 2, 3));
    EXPECT_LT(dist(bezierEval(same, 0.37), Point(1, 2, 3)), 1e-15);
    EXPECT_EQ(bezierEval(std::vector<Point>{}, 0.5), Point(0.0));
}
