// Interpolating curves pass through their knots: the parametric quadratic at mu = 0, 1/2, 1, the parabola
// y = a2 x^2 + a1 x + a0, and the interpolating polynomial (with its oscillation).
#include <gtest/gtest.h>

#include <cmath>

#include "curves/bezier.hpp"
#include "curves/interpolate.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;

TEST(Quadratic, PassesThroughItsKnotsInTwoAndThreeDimensions) {
    for (const auto& K : {std::array<Point, 3>{Point(0, 0, 0), Point(2, 3, 0), Point(5, 1, 0)},
                          std::array<Point, 3>{Point(1, -1, 2), Point(0, 4, -3), Point(7, 2, 5)}}) {
        const QuadraticCoeffs q = quadraticThrough(K[0], K[1], K[2]);
        EXPECT_LT(dist(q.eval(0.0), K[0]), 1e-13);
        EXPECT_LT(dist(q.eval(0.5), K[1]), 1e-13);
        EXPECT_LT(dist(q.eval(1.0), K[2]), 1e-13);
        // a0 = P0, a1 = 4P1 - 3P0 - P2, a2 = 2P0 - 4P1 + 2P2: solved by hand from the three conditions.
        EXPECT_EQ(q.a1, 4.0 * K[1] - 3.0 * K[0] - K[2]);
        EXPECT_EQ(q.a2, 2.0 * K[0] - 4.0 * K[1] + 2.0 * K[2]);
        const auto B = quadraticToBezier(K[0], K[1], K[2]);
        for (int k = 0; k <= 10; ++k)
            EXPECT_LT(dist(bezierEval(B, k / 10.0), q.eval(k / 10.0)), 1e-12);
        const auto back = bezierToQuadratic(B);
        for (int i = 0; i < 3; ++i) EXPECT_LT(dist(back[static_cast<size_t>(i)], K[static_cast<size_t>(i)]), 1e-12);
    }
}

TEST(Parabola, CoefficientsOfAKnownParabola) {
    // y = 2x^2 - 3x + 1 sampled at x = -1, 0.5, 4.
    auto y = [](double x) { return 2 * x * x - 3 * x + 1; };
    const auto p = parabolaThrough(Point(-1, y(-1), 0), Point(0.5, y(0.5), 0), Point(4, y(4), 0));
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(p->a2, 2.0, 1e-13);
    EXPECT_NEAR(p->a1, -3.0, 1e-13);
    EXPECT_NEAR(p->a0, 1.0, 1e-13);
}

TEST(Parabola, KnotsInAnyOrderAndBezierFormWithLinearX) {
    const Point a(5, 1, 0), b(-2, 4, 0), c(1, -3, 0);
    const auto p = parabolaThrough(a, b, c);
    ASSERT_TRUE(p.has_value());
    for (const Point& k : {a, b, c}) EXPECT_NEAR(p->eval(k.x), k.y, 1e-12);
    const auto B = parabolaToBezier(*p, -2, 5);
    for (int k = 0; k <= 10; ++k) {
        const double mu = k / 10.0;
        const Point q = bezierEval(B, mu);
        EXPECT_NEAR(q.x, -2 + 7 * mu, 1e-12);
        EXPECT_NEAR(q.y, p->eval(q.x), 1e-11);
    }
}

TEST(Parabola, EqualXIsRefused) {
    EXPECT_FALSE(parabolaThrough(Point(1, 0, 0), Point(1, 2, 0), Point(3, 1, 0)).has_value());
}

TEST(Polynomial, PassesThroughItsKnotsAtEquispacedMu) {
    std::vector<Point> K;
    for (int i = 0; i <= 7; ++i) K.push_back(Point(i * i, std::sin(i), i % 3));
    for (int i = 0; i <= 7; ++i) EXPECT_EQ(polynomialEval(K, i / 7.0), K[static_cast<size_t>(i)]);
}

TEST(Polynomial, ReproducesACubicExactly) {
    // Knots sampled from a cubic: the degree-5 interpolant must be that cubic everywhere.
    auto f = [](double m) { return Point(1 + 2 * m - m * m * m, 3 * m * m, 0); };
    std::vector<Point> K;
    for (int i = 0; i <= 5; ++i) K.push_back(f(i / 5.0));
    for (int k = 0; k <= 37; ++k) {
        const double mu = k / 37.0;
        EXPECT_LT(dist(polynomialEval(K, mu), f(mu)), 1e-13);
        const Point df(2 - 3 * mu * mu, 6 * mu, 0);
        EXPECT_LT(dist(polynomialDeriv(K, mu), df), 1e-11) << mu;
    }
    EXPECT_LT(dist(polynomialDeriv(K, 0.4), Point(2 - 3 * 0.16, 2.4, 0)), 1e-11);  // at a knot
}

TEST(Polynomial, RungeOscillationIsTheMathematics) {
    // 1/(1+25x^2) on [-1,1] at 11 equispaced nodes: the interpolation error peaks at about 1.9156 near the
    // ends (Runge's phenomenon; e.g. Trefethen, Approximation Theory and Approximation Practice, ch. 13).
    std::vector<Point> K;
    const int n = 10;
    for (int i = 0; i <= n; ++i) {
        const double x = -1 + 2.0 * i / n;
        K.push_back(Point(x, 1 / (1 + 25 * x * x), 0));
    }
    double worst = 0;
    for (int k = 0; k <= 4000; ++k) {
        const Point p = polynomialEval(K, k / 4000.0);
        EXPECT_NEAR(p.x, -1 + 2 * (k / 4000.0), 1e-13);  // x(mu) is linear: the polynomial reproduces it
        worst = std::max(worst, std::abs(p.y - 1 / (1 + 25 * p.x * p.x)));
    }
    EXPECT_NEAR(worst, 1.9156, 2e-3);
}

TEST(Polynomial, BezierFormIsExact) {
    for (int n = 1; n <= 12; ++n) {
        std::vector<Point> K;
        for (int i = 0; i <= n; ++i) K.push_back(Point(std::cos(i * 1.3) * 100, std::sin(i * 0.7) * 100, i));
        const auto B = polynomialToBezier(K);
        ASSERT_EQ(B.size(), K.size());
        for (int k = 0; k <= 20; ++k) {
            const double mu = k / 20.0;
            EXPECT_LT(dist(bezierEval(B, mu), polynomialEval(K, mu)), 1e-9 * 100) << n << " " << mu;
        }
        const auto back = bezierToPolynomialKnots(B);
        for (size_t i = 0; i < K.size(); ++i) EXPECT_LT(dist(back[i], K[i]), 1e-9 * 100);
    }
}
