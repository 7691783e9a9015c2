// Measurements against independent computations: closed-form lengths, dense sums, analytic roots, designed joints.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "curves/bernstein_poly.hpp"
#include "curves/bezier.hpp"
#include "curves/curve.hpp"
#include "curves/measure.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;
using splinelab::test::makeCurve;

namespace {

// Power form a_0 + a_1 mu + ... to Bernstein form: b_i = sum_{j <= i} C(i,j) / C(n,j) a_j (written here from the
// change of basis, not from the library).
std::vector<double> powerToBernstein(const std::vector<double>& a) {
    const int n = static_cast<int>(a.size()) - 1;
    auto C = [](int nn, int k) {
        double r = 1;
        for (int j = 1; j <= k; ++j) r = r * (nn - k + j) / j;
        return r;
    };
    std::vector<double> b(a.size(), 0.0);
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= i; ++j) b[static_cast<size_t>(i)] += C(i, j) / C(n, j) * a[static_cast<size_t>(j)];
    return b;
}

std::vector<double> polyFromRoots(const std::vector<double>& roots) {
    std::vector<double> p{1.0};
    for (double r : roots) {
        std::vector<double> q(p.size() + 1, 0.0);
        for (size_t i = 0; i < p.size(); ++i) {
            q[i + 1] += p[i];
            q[i] -= r * p[i];
        }
        p = q;
    }
    return p;
}

// The polyline through 2^k + 1 evenly spaced parameters, Richardson-extrapolated from k - 1 to k (error O(h^4)).
double denseLength(const Curve& c, double t0, double t1, int k = 18) {
    auto poly = [&](int n) {
        long double s = 0;
        Point prev = curveEval(c, t0);
        for (int i = 1; i <= n; ++i) {
            const Point p = curveEval(c, t0 + (t1 - t0) * i / n);
            s += dist(prev, p);
            prev = p;
        }
        return s;
    };
    const long double coarse = poly(1 << (k - 1)), fine = poly(1 << k);
    return static_cast<double>((4 * fine - coarse) / 3);
}

double diag(const Bounds3& b) { return dist(b.min, b.max); }

std::vector<Curve> everyKind() {
    Curve closed = makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(200, 40, 0), Point(260, 220, 0), Point(40, 180, 0)});
    closed.closed = true;
    return {
        makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(100, 200, 0), Point(300, 250, 0), Point(400, 0, 0), Point(500, 90, 0)}),
        makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(50, 100, 0), Point(100, 100, 0), Point(150, 0, 0),
                                            Point(200, -100, 0), Point(250, -30, 0), Point(300, 0, 0)}),
        makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(100, 150, 0), Point(250, 100, 0), Point(300, 0, 0)}),
        closed,
        makeCurve(CurveKind::Quadratic, {Point(0, 0, 0), Point(150, 200, 0), Point(300, 50, 0)}),
        makeCurve(CurveKind::Parabola, {Point(40, 10, 0), Point(-20, 80, 0), Point(100, -30, 0)}),
        makeCurve(CurveKind::Polynomial, {Point(0, 0, 0), Point(80, 120, 0), Point(160, -40, 0), Point(240, 90, 0), Point(320, 0, 0)}),
        makeCurve(CurveKind::Quadratic, {Point(0, 0, 5), Point(150, 200, -20), Point(300, 50, 30)}, 3),
        makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(10, 15, 5), Point(25, 10, -5), Point(5, -10, 20)}, 3),
    };
}

MeasurePiece quarterCircle(double R, int quadrant) {
    const double w = std::sqrt(0.5);
    const Point a(R, 0, 0), b(R, R, 0), c(0, R, 0);
    auto rot = [&](const Point& p) {
        Point q = p;
        for (int k = 0; k < quadrant; ++k) q = Point(-q.y, q.x, 0);
        return q;
    };
    return {{rot(a), rot(b), rot(c)}, {1.0, w, 1.0}, double(quadrant), double(quadrant + 1)};
}

}  // namespace

TEST(BernsteinRoots, FindsDesignedRootsOfEveryMultiplicityThatChangesSign) {
    const std::vector<double> simple = powerToBernstein(polyFromRoots({0.2, 0.5, 0.7, 0.9, 1.7}));
    const std::vector<double> r = bernsteinRoots(simple);
    ASSERT_EQ(r.size(), 4u);
    EXPECT_NEAR(r[0], 0.2, 1e-13);
    EXPECT_NEAR(r[1], 0.5, 1e-13);
    EXPECT_NEAR(r[2], 0.7, 1e-13);
    EXPECT_NEAR(r[3], 0.9, 1e-13);
    // A triple root changes sign: it is found (to the cube root of rounding).
    const std::vector<double> triple = bernsteinRoots(powerToBernstein(polyFromRoots({0.4, 0.4, 0.4, 0.8})));
    ASSERT_GE(triple.size(), 2u);
    EXPECT_NEAR(triple.front(), 0.4, 1e-5);
    EXPECT_NEAR(triple.back(), 0.8, 1e-12);
    // Quadratics in closed form, both roots and a root at an end.
    const std::vector<double> q = bernsteinRoots(powerToBernstein(polyFromRoots({0.25, 0.75})));
    ASSERT_EQ(q.size(), 2u);
    EXPECT_NEAR(q[0], 0.25, 1e-15);
    EXPECT_NEAR(q[1], 0.75, 1e-15);
    EXPECT_EQ(bernsteinRoots(powerToBernstein(polyFromRoots({0.0, 3.0, 4.0}))).front(), 0.0);
    EXPECT_TRUE(bernsteinRoots(std::vector<double>{0, 0, 0, 0}).empty());
    EXPECT_TRUE(bernsteinRoots(std::vector<double>{1, 2, -0.1, 3}).size() % 2 == 0);  // only pairs, if any
}

TEST(BernsteinPoly, ProductAndDifferenceAgreeWithPointwiseValues) {
    const std::vector<double> a{1, -2, 3}, b{0.5, 4, -1, 2};
    const BernsteinPoly p = bernsteinProduct(a, b), d = bernsteinDifference(a, b);
    for (double mu : {0.0, 0.13, 0.5, 0.77, 1.0}) {
        EXPECT_NEAR(bernsteinValue(p, mu), bernsteinValue(a, mu) * bernsteinValue(b, mu), 1e-14);
        EXPECT_NEAR(bernsteinValue(d, mu), bernsteinValue(a, mu) - bernsteinValue(b, mu), 1e-14);
    }
}

TEST(ArcLength, StraightCubicsHaveTheirChordSumAsLength) {
    // Control points on a line at fractions 0, 0.1, 0.7, 1: monotone along it, so the length is the chord, 500.
    const Point A(0, 0, 0), B(300, 400, 0);
    auto along = [&](double f) { return A + f * (B - A); };
    EXPECT_NEAR(curveLength(makeCurve(CurveKind::Bezier, {along(0), along(0.1), along(0.7), along(1)})), 500.0, 500 * 1e-12);
    // Fractions 0, 1.5, -0.5, 1: it runs past both ends and back. s(mu) = the Bernstein sum; its turning points are
    // the roots of s'(mu) = 3 [1.5 (1-mu)^2 - 4 mu (1-mu) + 1.5 mu^2] = 3 (7 mu^2 - 7 mu + 1.5), solved here.
    const double a = 7.0, b = -7.0, c = 1.5, disc = std::sqrt(b * b - 4 * a * c);
    const double r1 = (-b - disc) / (2 * a), r2 = (-b + disc) / (2 * a);
    auto s = [](double mu) {
        const double u = 1 - mu;
        return 3 * u * u * mu * 1.5 + 3 * u * mu * mu * (-0.5) + mu * mu * mu;
    };
    const double expected = 500.0 * (std::abs(s(r1)) + std::abs(s(r2) - s(r1)) + std::abs(1.0 - s(r2)));
    const double got = curveLength(makeCurve(CurveKind::Bezier, {along(0), along(1.5), along(-0.5), along(1)}));
    EXPECT_NEAR(got, expected, expected * 1e-9);  // two cusps in t: the kink of |C'| is where the bound is absolute
}

TEST(ArcLength, QuadraticBezierMatchesItsClosedForm) {
    for (const auto& P : std::vector<std::array<Point, 3>>{{Point(0, 0, 0), Point(100, 200, 0), Point(300, 50, 0)},
                                                            {Point(0, 0, 0), Point(1000, 1, 0), Point(0, 2, 0)},
                                                            {Point(-5, 3, 1), Point(7, -2, 4), Point(1, 9, -6)}}) {
        // |B'(t)|^2 = A t^2 + B t + C with a = P0 - 2P1 + P2, b = 2 (P1 - P0): A = 4 a.a, B = 4 a.b, C = b.b.
        const Point av = P[0] - 2.0 * P[1] + P[2], bv = 2.0 * (P[1] - P[0]);
        const long double A = 4 * glm::dot(av, av), B = 4 * glm::dot(av, bv), C = glm::dot(bv, bv);
        auto F = [&](long double t) {
            const long double q = std::sqrt(A * t * t + B * t + C);
            return (2 * A * t + B) * q / (4 * A) +
                   (4 * A * C - B * B) / (8 * A * std::sqrt(A)) * std::log(2 * std::sqrt(A) * q + 2 * A * t + B);
        };
        const double expected = static_cast<double>(F(1) - F(0));
        const Curve c = makeCurve(CurveKind::Bezier, {P[0], P[1], P[2]}, 3);
        EXPECT_NEAR(curveLength(c), expected, expected * 1e-9);
    }
}

TEST(ArcLength, ParabolaMatchesItsClosedForm) {
    // y = x^2 through (-1, 1), (0, 0), (2, 4): length = [u sqrt(1 + u^2) + asinh u] / 4 with u = 2x.
    const Curve c = makeCurve(CurveKind::Parabola, {Point(-1, 1, 0), Point(0, 0, 0), Point(2, 4, 0)});
    auto F = [](double x) { const double u = 2 * x; return (u * std::sqrt(1 + u * u) + std::asinh(u)) / 4; };
    EXPECT_NEAR(curveLength(c), F(2) - F(-1), (F(2) - F(-1)) * 1e-12);
}

TEST(ArcLength, EveryKindAgreesWithADenseSum) {
    for (const Curve& c : everyKind()) {
        const Domain d = curveDomain(c);
        const double dense = denseLength(c, d.t0, d.t1);
        EXPECT_NEAR(curveLength(c), dense, dense * 1e-9) << kindName(c.kind);
    }
}

TEST(ArcLength, RationalQuarterCirclesMakeTwoPiR) {
    const double R = 7.5;
    std::vector<MeasurePiece> pieces;
    for (int q = 0; q < 4; ++q) pieces.push_back(quarterCircle(R, q));
    const ArcLength full(piecedCurve(pieces, 2, true, true));
    EXPECT_NEAR(full.total(), 2 * std::numbers::pi * R, 1e-12 * R);
    // The quarter circle's rational parametrisation is not by angle: its length to mu is R * angle(mu).
    const ArcLength one(piecedCurve({quarterCircle(R, 0)}, 2));
    for (double mu : {0.1, 0.5, 0.8}) {
        const double u = 1 - mu, w = std::sqrt(0.5);
        const double den = u * u + 2 * w * u * mu + mu * mu;
        const double x = (u * u * R + 2 * w * u * mu * R) / den, y = (2 * w * u * mu * R + mu * mu * R) / den;
        EXPECT_NEAR(one.at(mu), R * std::atan2(y, x), 1e-11 * R);
    }
}

TEST(ArcLength, AtAndParamAtAreInversesAndMatchPartialSums) {
    for (const Curve& c : everyKind()) {
        const ArcLength L(c);
        const Domain d = curveDomain(c);
        for (double f : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0}) {
            const double t = d.t0 + f * (d.t1 - d.t0);
            const double s = L.at(t);
            EXPECT_NEAR(s, f == 0 ? 0.0 : denseLength(c, d.t0, t, 16), 1e-9 * L.total()) << kindName(c.kind) << " " << f;
            EXPECT_NEAR(L.at(L.paramAt(s)), s, 1e-12 * L.total());
            EXPECT_NEAR(L.paramAt(s), t, 1e-9 * (d.t1 - d.t0)) << kindName(c.kind);
        }
        EXPECT_EQ(L.paramAt(-1), d.t0);
        EXPECT_EQ(L.paramAt(L.total() * 2), d.t1);
    }
}

TEST(Bounds, ContainDenseSamplesAndAreTouchedByThem) {
    for (const Curve& c : everyKind()) {
        const Bounds3 b = curveBounds(piecedCurve(c));
        const double size = diag(b);
        Point lo(INFINITY), hi(-INFINITY);
        for (const FlatVertex& v : sampleCurve(c, 200001)) {
            for (int a = 0; a < 3; ++a) {
                EXPECT_GE(v.p[a], b.min[a] - 1e-12 * size) << kindName(c.kind);
                EXPECT_LE(v.p[a], b.max[a] + 1e-12 * size) << kindName(c.kind);
            }
            lo = glm::min(lo, v.p);
            hi = glm::max(hi, v.p);
        }
        for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(lo[a], b.min[a], 1e-8 * size) << kindName(c.kind) << " axis " << a;
            EXPECT_NEAR(hi[a], b.max[a], 1e-8 * size) << kindName(c.kind) << " axis " << a;
        }
        if (c.dim == 2) {
            EXPECT_EQ(b.min.z, 0.0);
        }
    }
}

TEST(Extrema, AtTheAnalyticRootsOfADesignedCubic) {
    // x = 300 mu, y = 48 (mu^3 / 3 - mu^2 / 2 + 3 mu / 16): y' = 48 (mu - 1/4)(mu - 3/4).
    const std::vector<double> y = powerToBernstein({0, 48 * 3.0 / 16, -24, 16});
    const Curve c = makeCurve(CurveKind::Bezier, {Point(0, y[0], 0), Point(100, y[1], 0), Point(200, y[2], 0), Point(300, y[3], 0)});
    const std::vector<Extremum> e = curveExtrema(piecedCurve(c));
    ASSERT_EQ(e.size(), 2u);
    EXPECT_NEAR(e[0].t, 0.25, 1e-14);
    EXPECT_NEAR(e[1].t, 0.75, 1e-14);
    EXPECT_EQ(e[0].axis, 1);
    EXPECT_EQ(e[1].axis, 1);
    EXPECT_TRUE(e[0].maximum);  // y' = 48 (mu - 1/4)(mu - 3/4) is + then - then +
    EXPECT_FALSE(e[1].maximum);
    EXPECT_NEAR(e[0].point.y, 48 * (1 / 192.0 - 1 / 32.0 + 3 / 64.0), 1e-12);
    // x = 4 mu (1 - mu) turns at 1/2; y = mu is monotone.
    const std::vector<Extremum> q = curveExtrema(piecedCurve(makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(2, 0.5, 0), Point(0, 1, 0)})));
    ASSERT_EQ(q.size(), 1u);
    EXPECT_EQ(q[0].t, 0.5);
    EXPECT_EQ(q[0].axis, 0);
    EXPECT_EQ(q[0].point, Point(1, 0.5, 0));
}

TEST(Extrema, AJointWhereTheOneSidedSlopesDifferInSignAndNotTheDomainEnds) {
    const Curve c = makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 2, 0), Point(3, 3, 0),
                                                        Point(4, 2, 0), Point(5, 1, 0), Point(6, 0, 0)});
    const std::vector<Extremum> e = curveExtrema(piecedCurve(c));
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].t, 1.0);
    EXPECT_EQ(e[0].axis, 1);
    EXPECT_EQ(e[0].point, Point(3, 3, 0));
    EXPECT_TRUE(e[0].maximum);
    // A rational circle: y max at t = 1, x min at t = 2, y min at t = 3; t = 0 (x max) is the domain's start.
    std::vector<MeasurePiece> pieces;
    for (int q = 0; q < 4; ++q) pieces.push_back(quarterCircle(2.0, q));
    const std::vector<Extremum> circle = curveExtrema(piecedCurve(pieces, 2, true, true));
    ASSERT_EQ(circle.size(), 3u);
    EXPECT_EQ(circle[0].t, 1.0);
    EXPECT_EQ(circle[0].axis, 1);
    EXPECT_EQ(circle[1].t, 2.0);
    EXPECT_EQ(circle[1].axis, 0);
    EXPECT_EQ(circle[2].t, 3.0);
    EXPECT_EQ(circle[2].axis, 1);
}

TEST(Inflections, AtTheDesignedSignChangesOnly) {
    // Point-symmetric about (1.5, 0): the one inflection is at mu = 1/2, there.
    const auto s = curveInflections(piecedCurve(makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 1, 0), Point(2, -1, 0), Point(3, 0, 0)})));
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(s[0].t, 0.5, 1e-15);
    EXPECT_NEAR(dist(s[0].point, Point(1.5, 0, 0)), 0.0, 1e-14);
    // x = mu, y = (mu - 0.3)^3: C' x C'' = y'' = 6 (mu - 0.3).
    const std::vector<double> y = powerToBernstein(polyFromRoots({0.3, 0.3, 0.3}));
    const auto c = curveInflections(piecedCurve(makeCurve(CurveKind::Bezier, {Point(0, y[0], 0), Point(1 / 3.0, y[1], 0), Point(2 / 3.0, y[2], 0), Point(1, y[3], 0)})));
    ASSERT_EQ(c.size(), 1u);
    EXPECT_NEAR(c[0].t, 0.3, 1e-14);
    // Straight (a rotated line with unevenly spaced control points): none; a convex arc: none; 3D: none.
    EXPECT_TRUE(curveInflections(piecedCurve(makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(0.3, 0.7, 0), Point(2.1, 4.9, 0), Point(3, 7, 0)}))).empty());
    std::vector<MeasurePiece> arc;
    for (int q = 0; q < 4; ++q) arc.push_back(quarterCircle(3.0, q));
    EXPECT_TRUE(curveInflections(piecedCurve(arc, 2, true, true)).empty());
    EXPECT_TRUE(curveInflections(piecedCurve(everyKind().back())).empty());
    // At a joint between a right-turning and a left-turning patch.
    const auto j = curveInflections(piecedCurve(makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 1, 0), Point(3, 0, 0),
                                                                                      Point(4, -1, 0), Point(5, -1, 0), Point(6, 0, 0)})));
    ASSERT_EQ(j.size(), 1u);
    EXPECT_EQ(j[0].t, 1.0);
}

// Issue 24, item 5: an inflection is a sign change of the signed curvature strictly inside the domain.
TEST(Inflections, ANaturalCubicsEndsAreNone) {
    // The natural cubic's second derivative is zero at both ends by construction: the curvature is zero there, and
    // an end cannot be a sign change. The knots (the bundled examples' natural cubics) have no three collinear. The
    // inflections are exactly the sign changes of x'y'' - y'x'' over a dense grid, C'' by central differences of the
    // curve's own derivative (another route than the pieces).
    const std::vector<std::vector<Point>> knotSets{
        {Point(60, 300, 0), Point(180, 440, 0), Point(300, 280, 0), Point(420, 420, 0), Point(540, 300, 0)},
        {Point(0, -3, 0), Point(3, -1.5, 0), Point(6, -2.5, 0), Point(9, -1.5, 0), Point(12, -3, 0)},
        {Point(1, 6.5, 0), Point(3.5, 9, 0), Point(6, 7, 0), Point(8, 8.5, 0), Point(11, 6, 0), Point(15, 8.5, 0)}};
    for (const auto& knots : knotSets) {
        const Curve c = makeCurve(CurveKind::NaturalCubic, knots);
        const Domain d = curveDomain(c);
        const auto got = curveInflections(piecedCurve(c));
        auto cross = [&](double t) {
            const double h = 1e-6;
            const Point v = curveDeriv(c, t), a = (curveDeriv(c, t + h) - curveDeriv(c, t - h)) / (2 * h);
            return v.x * a.y - v.y * a.x;
        };
        std::vector<double> dense;
        const int n = 40000;
        double prev = cross(d.t0 + 1e-3);
        for (int i = 1; i <= n; ++i) {
            const double t = d.t0 + 1e-3 + (d.t1 - d.t0 - 2e-3) * i / n, v = cross(t);
            if (v * prev < 0) dense.push_back(t);
            prev = v;
        }
        ASSERT_GE(dense.size(), 1u);
        ASSERT_EQ(got.size(), dense.size()) << knots.front().x;
        for (size_t k = 0; k < got.size(); ++k) {
            EXPECT_NEAR(got[k].t, dense[k], 2 * (d.t1 - d.t0) / n) << k;
            EXPECT_GT(got[k].t, d.t0 + 0.1);
            EXPECT_LT(got[k].t, d.t1 - 0.1);
        }
    }
}

TEST(Inflections, AStraightTwoKnotCurveHasNone) {
    // A two-knot hermite and catmull-rom are the line from one knot to the other: C' x C'' is zero identically.
    for (CurveKind k : {CurveKind::Hermite, CurveKind::CatmullRom})
        for (const Point& end : {Point(3, 1, 0), Point(1, 0, 0), Point(-7.3, 250.1, 0)})
            EXPECT_TRUE(curveInflections(piecedCurve(makeCurve(k, {Point(0.2, 0.1, 0), end}))).empty()) << kindName(k);
}

TEST(Inflections, AnSCurveHasOneWhereTheCrossProductsNumeratorVanishes) {
    // For a cubic with legs a, b, c: x'y'' - y'x'' = 18 (A (1 - mu)^2 + B mu (1 - mu) + C mu^2), A = a x b,
    // B = a x c, C = b x c; here -5, -2, 8: one root in (0, 1), of (A - B + C) mu^2 + (B - 2 A) mu + A.
    const std::vector<Point> P{Point(0, 0, 0), Point(1, 2, 0), Point(2, -1, 0), Point(4, 1, 0)};
    auto cr = [](const Point& u, const Point& v) { return u.x * v.y - u.y * v.x; };
    const double A = cr(P[1] - P[0], P[2] - P[1]), B = cr(P[1] - P[0], P[3] - P[2]), C = cr(P[2] - P[1], P[3] - P[2]);
    const double qa = A - B + C, qb = B - 2 * A, qc = A;
    const double mu = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
    ASSERT_GT(mu, 0.4);
    ASSERT_LT(mu, 0.5);
    const auto got = curveInflections(piecedCurve(makeCurve(CurveKind::Bezier, P)));
    ASSERT_EQ(got.size(), 1u);
    EXPECT_NEAR(got[0].t, mu, 1e-14);
}

TEST(Inflections, AStraightPatchBetweenOppositeBendsHoldsOne) {
    // A right-turning patch (legs' crosses -0.5, -1.5, -1), a straight patch, a left-turning one (0.5, 1, 0.5): the
    // curvature changes sign across the straight patch, and the one inflection is inside it, at its middle.
    const Curve c = makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 1.5, 0), Point(3, 1, 0),
                                                         Point(4, 1, 0), Point(5, 1, 0), Point(6, 1, 0),
                                                         Point(7, 1, 0), Point(8, 1.5, 0), Point(9, 2.5, 0)});
    const auto got = curveInflections(piecedCurve(c));
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].t, 1.5);
    EXPECT_NEAR(dist(got[0].point, Point(4.5, 1, 0)), 0.0, 1e-14);
    // The same bend on both sides: no sign change, none.
    Curve same = c;
    for (size_t i = 7; i < 10; ++i) same.points[i].y = 2 - same.points[i].y;
    EXPECT_TRUE(curveInflections(piecedCurve(same)).empty());
}

// The k-th derivative of a B-spline at a knot from the left or the right, written here from the definitions
// (the derivative's control points p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1}) on the knots without their ends, then
// de Boor's recursion on the span left or right of t), independently of the library's Bezier pieces.
Point bsplineDerivativeAt(std::vector<Point> P, std::vector<double> u, int p, int k, double t, bool fromLeft) {
    for (int d = 0; d < k; ++d) {
        std::vector<Point> Q;
        for (size_t i = 0; i + 1 < P.size(); ++i) {
            const double den = u[i + static_cast<size_t>(p) + 1] - u[i + 1];
            Q.push_back(den > 0 ? (double(p) / den) * (P[i + 1] - P[i]) : Point(0.0));
        }
        P = Q;
        u = std::vector<double>(u.begin() + 1, u.end() - 1);
        --p;
    }
    // The span [u_s, u_{s+1}) holding t (from the right), or (u_s, u_{s+1}] (from the left).
    size_t s = static_cast<size_t>(p);
    while (s + 1 < P.size() && (fromLeft ? u[s + 1] < t : u[s + 1] <= t)) ++s;
    std::vector<Point> d(P.begin() + static_cast<long>(s) - p, P.begin() + static_cast<long>(s) + 1);
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const size_t i = s - static_cast<size_t>(p) + static_cast<size_t>(j);
            const double a = (t - u[i]) / (u[i + static_cast<size_t>(p) + 1 - static_cast<size_t>(r)] - u[i]);
            d[static_cast<size_t>(j)] = (1 - a) * d[static_cast<size_t>(j) - 1] + a * d[static_cast<size_t>(j)];
        }
    return d[static_cast<size_t>(p)];
}

TEST(Joints, ABSplinesSimpleKnotIsCOfDegreeMinusOne) {
    // Degree p at a simple knot: C^(p-1), and the p-th derivatives jump. Measure reports C3 for degree 4 and C4
    // for degree 5 (not C2, where it used to stop), each checked against the one-sided derivatives above.
    for (int p : {4, 5}) {
        Curve c = makeCurve(CurveKind::BSpline, {Point(0, 0, 0), Point(1, 2, 0), Point(3, 1, 0), Point(4, 3, 0),
                                                 Point(6, 0, 0), Point(7, 2, 0), Point(8, 1, 0), Point(9, 3, 0)});
        c.degree = p;
        c.knots.assign(static_cast<size_t>(p) + 1, 0.0);
        const std::vector<double> inner = p == 4 ? std::vector<double>{1.0, 2.5, 3.0} : std::vector<double>{1.0, 2.5};
        c.knots.insert(c.knots.end(), inner.begin(), inner.end());
        c.knots.resize(c.points.size() + static_cast<size_t>(p) + 1, 4.0);
        ASSERT_FALSE(curveProblem(c).has_value()) << *curveProblem(c);
        const auto joints = curveJointContinuity(piecedCurve(c));
        ASSERT_EQ(joints.size(), inner.size());
        for (size_t k = 0; k < inner.size(); ++k) {
            const double t = inner[k];
            EXPECT_EQ(joints[k].t, t);
            for (int order = 0; order <= p; ++order) {
                const Point l = bsplineDerivativeAt(c.points, c.knots, p, order, t, true);
                const Point r = bsplineDerivativeAt(c.points, c.knots, p, order, t, false);
                const double size = std::max(dist(l, Point(0.0)), dist(r, Point(0.0)));
                if (order < p) EXPECT_LE(dist(l, r), 1e-12 * size) << "degree " << p << " order " << order;
                else EXPECT_GT(dist(l, r), 0.1 * size) << "degree " << p << ": the p-th derivative jumps";
            }
            EXPECT_EQ(joints[k].parametric, p - 1) << "degree " << p << " at t = " << t;
            EXPECT_EQ(joints[k].geometric, p - 1) << "degree " << p << " at t = " << t;
            EXPECT_EQ(continuityName(joints[k].parametric), 'C' + std::to_string(p - 1));
        }
    }
}

TEST(Joints, ContinuityClassesOfDesignedChains) {
    auto joint = [](std::vector<Point> pts) {
        const auto j = curveJointContinuity(piecedCurve(makeCurve(CurveKind::BezierSpline, std::move(pts))));
        EXPECT_EQ(j.size(), 1u);
        return j.empty() ? JointContinuity{} : j[0];
    };
    const Point a(0, 0, 0), b(1, 1, 0), c(2, 1, 0), k(3, 0, 0);
    // Equal handles: C1 (the second derivatives are (0, -6) and (0, 6)), G1.
    JointContinuity j = joint({a, b, c, k, Point(4, -1, 0), Point(5, -1, 0), Point(6, 0, 0)});
    EXPECT_EQ(j.t, 1.0);
    EXPECT_EQ(j.point, k);
    EXPECT_EQ(j.parametric, 1);
    EXPECT_EQ(j.geometric, 1);
    // Collinear, unequal: G1 only.
    j = joint({a, b, c, k, Point(5, -2, 0), Point(6, -1, 0), Point(7, 0, 0)});
    EXPECT_EQ(j.parametric, 0);
    EXPECT_EQ(j.geometric, 1);
    // A corner.
    j = joint({a, b, c, k, Point(4, 1, 0), Point(5, -1, 0), Point(6, 0, 0)});
    EXPECT_EQ(j.parametric, 0);
    EXPECT_EQ(j.geometric, 0);
    // One cubic split at 1/2 into two unit patches: C2 (and G2). Split at 1/3: the speeds differ (G2, C0).
    const std::vector<Point> cubic{Point(0, 0, 0), Point(40, 90, 0), Point(120, -30, 0), Point(200, 60, 0)};
    for (double at : {0.5, 1.0 / 3.0}) {
        const BezierHalves h = bezierSplit(cubic, at);
        std::vector<Point> chain = h.left;
        chain.insert(chain.end(), h.right.begin() + 1, h.right.end());
        j = joint(chain);
        // At 1/2 the two halves are the same cubic: every derivative agrees, C3 (the degree: no higher is claimed).
        EXPECT_EQ(j.parametric, at == 0.5 ? 3 : 0) << at;
        EXPECT_EQ(j.geometric, at == 0.5 ? 3 : 2) << at;
    }
}

TEST(Joints, HermiteIsC1AndAClosedCurveReportsItsClosingKnotFirst) {
    const std::vector<Curve> kinds = everyKind();
    const auto open = curveJointContinuity(piecedCurve(kinds[2]));
    ASSERT_EQ(open.size(), 2u);
    for (const auto& j : open) EXPECT_GE(j.parametric, 1);
    EXPECT_EQ(open[0].t, 1.0);
    const auto closed = curveJointContinuity(piecedCurve(kinds[3]));
    ASSERT_EQ(closed.size(), 4u);
    EXPECT_EQ(closed[0].t, 0.0);
    EXPECT_EQ(closed[0].point, kinds[3].points[0]);
    for (const auto& j : closed) EXPECT_GE(j.parametric, 1);
    // Single polynomials have none; a rational circle is G2 at each of its four joints.
    for (size_t i : {0u, 4u, 5u, 6u, 7u}) EXPECT_TRUE(curveJointContinuity(piecedCurve(kinds[i])).empty()) << i;
    std::vector<MeasurePiece> pieces;
    for (int q = 0; q < 4; ++q) pieces.push_back(quarterCircle(5.0, q));
    const auto circle = curveJointContinuity(piecedCurve(pieces, 2, true, true));
    ASSERT_EQ(circle.size(), 4u);
    for (const auto& j : circle) EXPECT_EQ(j.geometric, 2);
}

TEST(Curvature, MaximaOfDesignedCurvesAndNullAtACusp) {
    // y = x^2: 2 at the vertex x = 0.
    auto m = curveMaxCurvature(piecedCurve(makeCurve(CurveKind::Parabola, {Point(-1, 1, 0), Point(0, 0, 0), Point(2, 4, 0)})));
    ASSERT_TRUE(m.has_value());
    EXPECT_NEAR(m->curvature, 2.0, 1e-12);
    EXPECT_NEAR(m->t, 0.0, 1e-6);
    // x = 2 mu, y = 4 mu (1 - mu): |x' y''| / |x'|^3 = 16 / 8 at mu = 1/2.
    m = curveMaxCurvature(piecedCurve(makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 2, 0), Point(2, 0, 0)})));
    ASSERT_TRUE(m.has_value());
    EXPECT_NEAR(m->curvature, 2.0, 1e-12);
    EXPECT_NEAR(m->t, 0.5, 1e-6);
    // A circle of radius 4: 1/4 everywhere.
    std::vector<MeasurePiece> pieces;
    for (int q = 0; q < 4; ++q) pieces.push_back(quarterCircle(4.0, q));
    m = curveMaxCurvature(piecedCurve(pieces, 2, true, true));
    ASSERT_TRUE(m.has_value());
    EXPECT_NEAR(m->curvature, 0.25, 1e-13);
    // x' = 3 (1 - 2 mu)^2, y' = 3 (1 - 2 mu): zero speed at mu = 1/2.
    EXPECT_FALSE(curveMaxCurvature(piecedCurve(makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(1, 0, 0)}))).has_value());
    // Elsewhere: no dense sample exceeds it, and the densest come within 1e-6 of it.
    for (const Curve& c : everyKind()) {
        const auto got = curveMaxCurvature(piecedCurve(c));
        ASSERT_TRUE(got.has_value()) << kindName(c.kind);
        double best = 0;
        const Domain d = curveDomain(c);
        std::vector<double> ts = curveJoints(c);  // one-sided limits at the joints, where the curvature may jump
        const int n = 100000;
        for (int i = 0; i <= n; ++i) ts.push_back(d.t0 + (d.t1 - d.t0) * i / n);
        // One-sided differences of the curve's own derivative (a different route from the pieces' jets), the
        // midpoint's offset from t removed by Richardson extrapolation, so that a joint's one-sided limit is seen.
        auto kappa = [&](double t, double side, double h) {
            const double far = t + side * h, mid = t + side * h / 2;
            const Point v = curveDeriv(c, mid), acc = side * (curveDeriv(c, far) - curveDeriv(c, t)) / h;  // C' is continuous
            const double sp = std::sqrt(glm::dot(v, v));
            return std::sqrt(glm::dot(glm::cross(v, acc), glm::cross(v, acc))) / (sp * sp * sp);
        };
        const double h = 1e-5 * (d.t1 - d.t0);
        for (double t : ts)
            for (double side : {-1.0, 1.0})
                if (t + side * h >= d.t0 && t + side * h <= d.t1)
                    best = std::max(best, 2 * kappa(t, side, h / 2) - kappa(t, side, h));
        EXPECT_NEAR(got->curvature, best, 1e-5 * best) << kindName(c.kind);
        EXPECT_GE(got->curvature, best * (1 - 1e-6)) << kindName(c.kind);
    }
}

TEST(Curvature, SignedPlanarCurvatureTurnsWithTheCurve) {
    // y = x^2 traced left to right turns counter-clockwise: +2 / (1 + 4 x^2)^(3/2); traced right to left, clockwise.
    const Curve up = makeCurve(CurveKind::Bezier, {Point(-1, 1, 0), Point(0, -1, 0), Point(1, 1, 0)});  // x = 2mu-1
    const Curve down = makeCurve(CurveKind::Bezier, {Point(1, 1, 0), Point(0, -1, 0), Point(-1, 1, 0)});
    const PiecedCurve pu = piecedCurve(up), pd = piecedCurve(down);
    MeasurePiece a, b;
    pu.piece(0, a);
    pd.piece(0, b);
    for (double mu : {0.0, 0.2, 0.5, 0.9}) {
        const double x = 2 * mu - 1, k = 2 / std::pow(1 + 4 * x * x, 1.5);
        EXPECT_NEAR(signedPlanarCurvature(pieceJet(a, mu)), k, 1e-12);
        EXPECT_NEAR(signedPlanarCurvature(pieceJet(b, 1 - mu)), -k, 1e-12);
    }
    // A 3D curve: the curvature of its (x, y) projection; zero speed: NaN.
    const Curve helixLike = makeCurve(CurveKind::Bezier, {Point(-1, 1, 0), Point(0, -1, 5), Point(1, 1, -3)}, 3);
    const PiecedCurve ph = piecedCurve(helixLike);
    ph.piece(0, a);
    EXPECT_NEAR(signedPlanarCurvature(pieceJet(a, 0.5)), 2, 1e-12);
    EXPECT_TRUE(std::isnan(signedPlanarCurvature(Jet{Point(0.0), Point(0.0), Point(1, 0, 0)})));
}

TEST(Curvature, CombSamplesOfANurbsCircleAreOneOverItsRadius) {
    const double R = 2.5, w = std::sqrt(0.5);
    Curve c = makeCurve(CurveKind::BSpline, {Point(R, 0, 0), Point(R, R, 0), Point(0, R, 0), Point(-R, R, 0), Point(-R, 0, 0),
                                             Point(-R, -R, 0), Point(0, -R, 0), Point(R, -R, 0), Point(R, 0, 0)});
    c.degree = 2;
    c.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    c.weights = {1, w, 1, w, 1, w, 1, w, 1};
    ASSERT_FALSE(curveProblem(c));
    const std::vector<CurvatureSample> s = curvatureCombSamples(piecedCurve(c), 8, 1000);
    ASSERT_EQ(s.size(), 4u * 9u);  // four pieces, both ends of each
    for (size_t i = 0; i < s.size(); ++i) {
        const CurvatureSample& k = s[i];
        EXPECT_EQ(k.run, i / 9);
        EXPECT_DOUBLE_EQ(k.t, static_cast<double>(i / 9) + static_cast<double>(i % 9) / 8);
        EXPECT_NEAR(k.curvature, 1 / R, 1e-12) << "t = " << k.t;  // counter-clockwise
        EXPECT_NEAR(std::hypot(k.point.x, k.point.y), R, 1e-12);
        EXPECT_NEAR(k.normal.x, -k.point.x / R, 1e-12);  // the left normal points to the centre
        EXPECT_NEAR(k.normal.y, -k.point.y / R, 1e-12);
    }
    // Beyond maxSamples: that many, evenly spaced over the whole domain, one run.
    const std::vector<CurvatureSample> few = curvatureCombSamples(piecedCurve(c), 8, 5);
    ASSERT_EQ(few.size(), 5u);
    for (size_t i = 0; i < few.size(); ++i) {
        EXPECT_DOUBLE_EQ(few[i].t, static_cast<double>(i));
        EXPECT_EQ(few[i].run, 0u);
    }
}
