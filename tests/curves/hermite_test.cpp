// Cubic Hermite patches: the lecture's matrix and its inverse (with the misprint corrected), patch end
// conditions, central-difference gradients, and the exact Bezier-chain form.
#include <gtest/gtest.h>

#include "curves/bezier.hpp"
#include "curves/hermite.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;

TEST(HermiteMatrix, TimesItsInverseIsTheIdentity) {
    const Mat4 I = multiply(hermiteMatrix(), hermiteInverseMatrix());
    const Mat4 J = multiply(hermiteInverseMatrix(), hermiteMatrix());
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            EXPECT_EQ(I[i][j], i == j ? 1.0 : 0.0);
            EXPECT_EQ(J[i][j], i == j ? 1.0 : 0.0);
        }
}

TEST(HermiteMatrix, InverseThirdRowIsMinusThreeMinusTwoThreeMinusOne) {
    const Mat4 inv = hermiteInverseMatrix();
    EXPECT_EQ(inv[2], (std::array<double, 4>{-3, -2, 3, -1}));
}

TEST(HermiteMatrix, TheLecturesMisprintedRowIsNotAnInverse) {
    Mat4 misprinted = hermiteInverseMatrix();
    misprinted[2] = {-3, -2, -3, -1};
    const Mat4 P = multiply(hermiteMatrix(), misprinted);
    bool identity = true;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) identity = identity && P[i][j] == (i == j ? 1.0 : 0.0);
    EXPECT_FALSE(identity);
}

TEST(HermitePatch, MeetsItsKnotsAndGradients) {
    const Point p0(1, 2, 3), t0(4, -1, 0), p1(-2, 5, 1), t1(0, 3, -2);
    const CubicCoeffs c = hermitePatchCoeffs(p0, t0, p1, t1);
    EXPECT_LT(dist(c.eval(0), p0), 1e-14);
    EXPECT_LT(dist(c.eval(1), p1), 1e-14);
    EXPECT_LT(dist(c.deriv(0), t0), 1e-14);
    EXPECT_LT(dist(c.deriv(1), t1), 1e-14);
    // The closed form: a2 = -3 P0 - 2 P'0 + 3 P1 - P'1, a3 = 2 P0 + P'0 - 2 P1 + P'1.
    EXPECT_LT(dist(c.a2, -3.0 * p0 - 2.0 * t0 + 3.0 * p1 - t1), 1e-14);
    EXPECT_LT(dist(c.a3, 2.0 * p0 + t0 - 2.0 * p1 + t1), 1e-14);
}

TEST(HermiteTangents, CentralDifferencesInsideOneSidedAtOpenEnds) {
    const std::vector<Point> K{Point(0, 0, 0), Point(1, 2, 0), Point(3, 3, 0), Point(6, 1, 0)};
    const auto T = centralDifferenceTangents(K, false);
    EXPECT_EQ(T[0], K[1] - K[0]);
    EXPECT_EQ(T[1], (K[2] - K[0]) / 2.0);
    EXPECT_EQ(T[2], (K[3] - K[1]) / 2.0);
    EXPECT_EQ(T[3], K[3] - K[2]);
    const auto C = centralDifferenceTangents(K, true);
    EXPECT_EQ(C[0], (K[1] - K[3]) / 2.0);
    EXPECT_EQ(C[3], (K[0] - K[2]) / 2.0);
}

TEST(HermiteTangents, GivenOnesOverrideTheDefaultPerKnot) {
    const std::vector<Point> K{Point(0, 0, 0), Point(1, 2, 0), Point(3, 3, 0)};
    const std::vector<std::optional<Point>> given{std::nullopt, Point(9, 9, 0), std::nullopt};
    const auto T = resolveTangents(K, given, false);
    EXPECT_EQ(T[0], K[1] - K[0]);
    EXPECT_EQ(T[1], Point(9, 9, 0));
    EXPECT_EQ(T[2], K[2] - K[1]);
}

TEST(HermiteChain, BezierHandlesAreAThirdOfTheGradient) {
    const std::vector<Point> K{Point(0, 0, 0), Point(3, 3, 1), Point(6, 0, 2)};
    const std::vector<Point> T{Point(3, 0, 0), Point(0, 3, 0), Point(3, 3, 3)};
    const auto chain = hermiteToBezierChain(K, T, false);
    ASSERT_EQ(chain.size(), 7u);
    EXPECT_EQ(chain[1], K[0] + T[0] / 3.0);
    EXPECT_EQ(chain[2], K[1] - T[1] / 3.0);
    EXPECT_EQ(chain[4], K[1] + T[1] / 3.0);
    for (int j = 0; j < 2; ++j) {
        const CubicCoeffs c = hermitePatchCoeffs(K[static_cast<size_t>(j)], T[static_cast<size_t>(j)],
                                                 K[static_cast<size_t>(j) + 1], T[static_cast<size_t>(j) + 1]);
        for (int k = 0; k <= 10; ++k) {
            const double mu = k / 10.0;
            const std::span<const Point> patch(chain.data() + 3 * j, 4);
            EXPECT_LT(dist(c.eval(mu), splinelab::test::bernsteinSumLD(patch, mu)), 1e-12);
        }
    }
}

TEST(HermiteChain, ClosedSplineHasOnePatchPerKnotAndEndsWhereItStarts) {
    const std::vector<Point> K{Point(0, 0, 0), Point(4, 0, 0), Point(4, 4, 0), Point(0, 4, 0)};
    const auto T = centralDifferenceTangents(K, true);
    const auto chain = hermiteToBezierChain(K, T, true);
    ASSERT_EQ(chain.size(), 13u);
    EXPECT_EQ(chain.front(), chain.back());
    const auto back = bezierChainToHermite(chain);
    ASSERT_TRUE(back.has_value());
    EXPECT_TRUE(back->closed);
    ASSERT_EQ(back->knots.size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_LT(dist(back->knots[i], K[i]), 1e-12);
        EXPECT_LT(dist(back->tangents[i], T[i]), 1e-12);
    }
}

TEST(HermiteChain, RoundTripAndRefusalOfAKinkedChain) {
    const std::vector<Point> K{Point(0, 0, 0), Point(3, 3, 0), Point(6, 0, 0)};
    const std::vector<Point> T{Point(1, 2, 0), Point(2, -1, 0), Point(0, -3, 0)};
    auto chain = hermiteToBezierChain(K, T, false);
    const auto h = bezierChainToHermite(chain);
    ASSERT_TRUE(h.has_value());
    EXPECT_FALSE(h->closed);
    for (size_t i = 0; i < 3; ++i) EXPECT_LT(dist(h->tangents[i], T[i]), 1e-12);
    chain[4] += Point(0, 1, 0);  // a kink at the joint: one gradient per knot cannot describe it
    EXPECT_FALSE(bezierChainToHermite(chain).has_value());
}

TEST(HermitePatchCount, OpenAndClosed) {
    EXPECT_EQ(hermitePatchCount(5, false), 4);
    EXPECT_EQ(hermitePatchCount(5, true), 5);
    EXPECT_EQ(hermitePatchCount(1, false), 0);
}
