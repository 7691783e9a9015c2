// The four-point Bezier equals the cubic patch with the lecture's coefficients a0..a3.
#include <gtest/gtest.h>

#include "curves/bezier.hpp"
#include "curves/cubic.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;

TEST(CubicPatch, LectureCoefficientsOfTheFourPointBezier) {
    const std::array<Point, 4> P{Point(0, 0, 1), Point(1, 3, -2), Point(4, 3, 0), Point(5, -1, 2)};
    const CubicCoeffs c = bezierToCubicCoeffs(P);
    // a3 = P3 - 3P2 + 3P1 - P0, a2 = 3P2 - 6P1 + 3P0, a1 = 3P1 - 3P0, a0 = P0, written out by hand:
    EXPECT_EQ(c.a3, Point(5 - 12 + 3 - 0, -1 - 9 + 9 - 0, 2 - 0 - 6 - 1));
    EXPECT_EQ(c.a2, Point(12 - 6 + 0, 9 - 18 + 0, 0 + 12 + 3));
    EXPECT_EQ(c.a1, Point(3, 9, -9));
    EXPECT_EQ(c.a0, Point(0, 0, 1));
    for (int k = 0; k <= 16; ++k) {
        const double mu = k / 16.0;
        EXPECT_LT(dist(c.eval(mu), splinelab::test::bernsteinSumLD(P, mu)), 1e-12);
    }
}

TEST(CubicPatch, BackToBezierIsTheInverse) {
    const std::array<Point, 4> P{Point(10, -3, 0), Point(2, 7, 0), Point(-4, 1, 0), Point(8, 8, 0)};
    const auto Q = cubicCoeffsToBezier(bezierToCubicCoeffs(P));
    for (int i = 0; i < 4; ++i) EXPECT_LT(dist(P[static_cast<size_t>(i)], Q[static_cast<size_t>(i)]), 1e-13);
}

TEST(CubicPatch, DerivativeIsThePowerRule) {
    const CubicCoeffs c{Point(1, 0, 0), Point(2, 1, 0), Point(-1, 3, 0), Point(0.5, -2, 0)};
    const double h = 1e-6;
    for (double mu : {0.0, 0.3, 0.8}) {
        const Point fd = (c.eval(mu + h) - c.eval(mu - h)) / (2 * h);
        EXPECT_LT(dist(c.deriv(mu), fd), 1e-8);
    }
}
