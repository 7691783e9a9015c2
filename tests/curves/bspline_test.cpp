// B-splines and NURBS against the mathematics: the basis' partition of unity and local support, de Boor equal to
// the Cox-de Boor sum equal to the Bezier pieces, Boehm's insertion, the exact NURBS circle, and every refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <random>

#include <glm/geometric.hpp>

#include "curves/bezier.hpp"
#include "curves/bspline.hpp"
#include "curves/curve.hpp"
#include "curves/rational.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::basisLD;
using splinelab::test::dist;

namespace {


// sum N_i,p w_i P_i / sum N_i,p w_i (w = 1 when empty).
Point sumLD(const std::vector<double>& u, int p, const std::vector<Point>& P, const std::vector<double>& w, double t) {
    long double x = 0, y = 0, z = 0, W = 0;
    for (size_t i = 0; i < P.size(); ++i) {
        const long double n = basisLD(u, i, p, t) * (w.empty() ? 1.0L : w[i]);
        x += n * P[i].x;
        y += n * P[i].y;
        z += n * P[i].z;
        W += n;
    }
    return Point(static_cast<double>(x / W), static_cast<double>(y / W), static_cast<double>(z / W));
}

Curve bspline(std::vector<Point> pts, int p, std::vector<double> knots = {}, std::vector<double> weights = {}, int dim = 2) {
    Curve c = splinelab::test::makeCurve(CurveKind::BSpline, std::move(pts), dim);
    c.degree = p;
    c.knots = std::move(knots);
    c.weights = std::move(weights);
    return c;
}

std::vector<Point> randomPoints(std::mt19937& rng, size_t n, int dim) {
    std::uniform_real_distribution<double> U(-100, 100);
    std::vector<Point> P(n);
    for (Point& q : P) q = Point(U(rng), U(rng), dim == 3 ? U(rng) : 0.0);
    return P;
}

// A clamped knot vector with some interior knots repeated (up to p times) at uneven spacing.
std::vector<double> randomKnots(std::mt19937& rng, size_t m, int p) {
    std::vector<double> u(static_cast<size_t>(p) + 1, 0.0);
    std::uniform_real_distribution<double> step(0.3, 2.0);
    std::uniform_int_distribution<int> rep(1, p);
    double x = 0;
    while (u.size() < m) {
        x += step(rng);
        for (int k = rep(rng); k > 0 && u.size() < m; --k) u.push_back(x);
    }
    x += step(rng);
    for (int k = 0; k <= p; ++k) u.push_back(x);
    return u;
}

const BezierPiece& pieceAt(const std::vector<BezierPiece>& pieces, double t) {
    for (const BezierPiece& b : pieces)
        if (t >= b.t0 && t < b.t1) return b;
    return pieces.back();
}

Point pieceEval(const BezierPiece& b, double t) {
    const double mu = (t - b.t0) / (b.t1 - b.t0);
    return b.weights.empty() ? bezierEval(b.ctrl, mu) : rationalBezierEval(b.ctrl, b.weights, mu);
}

}  // namespace

TEST(BSplineBasis, PartitionOfUnityNonNegativeAndLocalSupport) {
    std::mt19937 rng(3);
    for (int p = 1; p <= 6; ++p) {
        const size_t m = static_cast<size_t>(p) + 7;
        const std::vector<double> u = randomKnots(rng, m, p);
        for (int k = 0; k <= 400; ++k) {
            const double t = u[static_cast<size_t>(p)] + (u[m] - u[static_cast<size_t>(p)]) * k / 401.0;
            double sum = 0;
            for (size_t i = 0; i < m; ++i) {
                const double n = coxDeBoor(u, i, p, t);
                EXPECT_GE(n, 0.0);
                if (t < u[i] || t >= u[i + static_cast<size_t>(p) + 1]) {
                    EXPECT_EQ(n, 0.0) << "N_" << i << "," << p << " at " << t;
                }
                EXPECT_NEAR(n, static_cast<double>(basisLD(u, i, p, t)), 1e-13);
                sum += n;
            }
            EXPECT_NEAR(sum, 1.0, 1e-14) << "p=" << p << " t=" << t;
        }
    }
}

TEST(BSplineBasis, UniformCubicIsTheClosedForm) {
    const std::vector<double> u{0, 1, 2, 3, 4, 5, 6, 7};
    for (int k = 0; k < 400; ++k) {
        const double t = 4.0 * k / 400.0, s = t - std::floor(t);
        const double want[4] = {s * s * s / 6, (-3 * s * s * s + 3 * s * s + 3 * s + 1) / 6, (3 * s * s * s - 6 * s * s + 4) / 6,
                                (1 - s) * (1 - s) * (1 - s) / 6};
        EXPECT_NEAR(coxDeBoor(u, 0, 3, t), want[static_cast<int>(std::floor(t))], 1e-15) << t;
    }
}

TEST(BSpline, DeBoorEqualsCoxDeBoorSumEqualsBezierPieces) {
    std::mt19937 rng(11);
    for (int p : {1, 2, 3, 4, 5, 7, 20})
        for (int rational = 0; rational < 2; ++rational)
            for (int dim : {2, 3}) {
                const size_t m = static_cast<size_t>(p) + 6;
                std::vector<double> w;
                std::uniform_real_distribution<double> W(0.2, 3.0);
                if (rational)
                    for (size_t i = 0; i < m; ++i) w.push_back(W(rng));
                const Curve c = bspline(randomPoints(rng, m, dim), p, randomKnots(rng, m, p), w, dim);
                ASSERT_FALSE(curveProblem(c).has_value()) << *curveProblem(c);
                const std::vector<BezierPiece> pieces = curveBezierPieces(c);
                const Domain d = curveDomain(c);
                EXPECT_EQ(d.t0, c.knots[static_cast<size_t>(p)]);
                EXPECT_EQ(d.t1, c.knots[m]);
                for (const BezierPiece& b : pieces) {
                    EXPECT_EQ(b.ctrl.size(), static_cast<size_t>(p) + 1);
                    EXPECT_EQ(b.weights.size(), rational ? static_cast<size_t>(p) + 1 : 0u);
                }
                for (int k = 0; k < 300; ++k) {
                    const double t = d.t0 + (d.t1 - d.t0) * k / 300.0;
                    const Point a = curveEval(c, t), b = sumLD(c.knots, p, c.points, w, t), e = pieceEval(pieceAt(pieces, t), t);
                    EXPECT_LT(dist(a, b), 1e-11) << "p=" << p << " t=" << t;
                    EXPECT_LT(dist(a, e), 1e-11) << "p=" << p << " t=" << t;
                    const DeBoorLevels L = deBoorLevels(c, t);
                    ASSERT_EQ(L.levels.size(), static_cast<size_t>(p) + 1);
                    for (size_t r = 0; r <= static_cast<size_t>(p); ++r) EXPECT_EQ(L.levels[r].size(), static_cast<size_t>(p) + 1 - r);
                    for (size_t j = 0; j <= static_cast<size_t>(p); ++j) EXPECT_LT(dist(L.levels[0][j], c.points[L.firstPoint + j]), 1e-12);
                    EXPECT_LT(dist(L.levels[static_cast<size_t>(p)][0], a), 1e-12);
                }
                // Clamped ends: the curve starts at P_0 and ends at P_(m-1) (the limit from inside).
                EXPECT_LT(dist(curveEval(c, d.t0), c.points.front()), 1e-12);
                EXPECT_LT(dist(curveEval(c, d.t1), c.points.back()), 1e-12);
                // Pieces chain exactly, joint for joint.
                const std::vector<double> joints = curveJoints(c);
                ASSERT_EQ(joints.size(), pieces.size() + 1);
                for (size_t i = 0; i < pieces.size(); ++i) {
                    EXPECT_EQ(pieces[i].t0, joints[i]);
                    if (i + 1 < pieces.size()) {
                        EXPECT_EQ(pieces[i].ctrl.back(), pieces[i + 1].ctrl.front());
                    }
                }
                // The derivative against central differences of the Cox-de Boor sum.
                for (int k = 1; k < 20; ++k) {
                    const double t = d.t0 + (d.t1 - d.t0) * (k + 0.37) / 20.5, h = 1e-5;
                    const Point fd = (sumLD(c.knots, p, c.points, w, t + h) - sumLD(c.knots, p, c.points, w, t - h)) / (2 * h);
                    EXPECT_LT(dist(curveDeriv(c, t), fd), 1e-3 * (1 + dist(fd, Point(0.0)))) << "p=" << p << " t=" << t;
                }
            }
}

TEST(BSpline, DefaultKnotsAreClampedUniformAndTheCubicIsTangentToThePolygon) {
    EXPECT_EQ(clampedUniformKnots(6, 3), (std::vector<double>{0, 0, 0, 0, 1, 2, 3, 3, 3, 3}));
    const Curve c = bspline({Point(0, 0, 0), Point(10, 40, 0), Point(50, 45, 0), Point(70, 0, 0), Point(90, -20, 0), Point(120, 10, 0)}, 3);
    ASSERT_FALSE(curveProblem(c));
    EXPECT_EQ(curveDomain(c).t1, 3.0);
    EXPECT_EQ(curveEval(c, 0.0), c.points[0]);
    EXPECT_LT(dist(curveEval(c, 3.0), c.points[5]), 1e-12);
    // C'(0) = p / (u_(p+1) - u_1) (P_1 - P_0) = 3 (P_1 - P_0).
    EXPECT_LT(dist(curveDeriv(c, 0.0), 3.0 * (c.points[1] - c.points[0])), 1e-12);
    EXPECT_LT(dist(curveDeriv(c, 3.0), 3.0 * (c.points[5] - c.points[4])), 1e-12);
}

TEST(BSpline, DegreeOneIsTheControlPolygon) {
    const std::vector<Point> P{Point(0, 0, 0), Point(10, 40, 0), Point(50, 45, 0), Point(70, 0, 0)};
    const Curve c = bspline(P, 1);
    const std::vector<BezierPiece> pieces = curveBezierPieces(c);
    ASSERT_EQ(pieces.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(pieces[i].ctrl, (std::vector<Point>{P[i], P[i + 1]}));
        for (int k = 0; k <= 10; ++k) EXPECT_LT(dist(curveEval(c, i + k / 10.0), P[i] + (P[i + 1] - P[i]) * (k / 10.0)), 1e-12);
    }
}

TEST(BSpline, ClosedIsThePeriodicUniformSpline) {
    const std::vector<Point> P{Point(0, 0, 0), Point(100, 0, 0), Point(120, 80, 0), Point(40, 120, 0), Point(-30, 60, 0)};
    Curve c = bspline(P, 3);
    c.closed = true;
    ASSERT_FALSE(curveProblem(c));
    EXPECT_EQ(curveDomain(c).t1, 5.0);
    EXPECT_EQ(curveBezierPieces(c).size(), 5u);
    for (int k = 0; k <= 500; ++k) {
        const double t = 5.0 * k / 500.0;
        const int j = std::min(4, static_cast<int>(std::floor(t)));
        const double s = t - j;
        const double b[4] = {(1 - s) * (1 - s) * (1 - s) / 6, (3 * s * s * s - 6 * s * s + 4) / 6,
                             (-3 * s * s * s + 3 * s * s + 3 * s + 1) / 6, s * s * s / 6};
        Point want(0.0);
        for (int i = 0; i < 4; ++i) want += b[i] * P[static_cast<size_t>((j + i) % 5)];
        EXPECT_LT(dist(curveEval(c, t), want), 1e-12) << t;
    }
    const auto pieces = curveBezierPieces(c);
    EXPECT_EQ(pieces.back().ctrl.back(), pieces.front().ctrl.front());  // closes exactly
    EXPECT_LT(dist(curveDeriv(c, 0.0), curveDeriv(c, 5.0)), 1e-12);
}

TEST(BSpline, TheNurbsCircleIsACircle) {
    const double r = 7.5, s = std::sqrt(2.0) / 2;
    const Curve c = bspline({Point(r, 0, 0), Point(r, r, 0), Point(0, r, 0), Point(-r, r, 0), Point(-r, 0, 0), Point(-r, -r, 0),
                             Point(0, -r, 0), Point(r, -r, 0), Point(r, 0, 0)},
                            2, {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4}, {1, s, 1, s, 1, s, 1, s, 1});
    ASSERT_FALSE(curveProblem(c));
    EXPECT_EQ(curveBezierPieces(c).size(), 4u);
    for (int k = 0; k <= 4000; ++k) {
        const double t = 4.0 * k / 4000.0;
        const Point p = curveEval(c, t);
        EXPECT_NEAR(std::hypot(p.x, p.y), r, 1e-12 * r) << t;
        EXPECT_NEAR(glm::dot(p, curveDeriv(c, t)), 0.0, 1e-12 * r * r) << t;  // the tangent is perpendicular to the radius
        for (const BezierPiece& b : curveBezierPieces(c))
            if (t >= b.t0 && t <= b.t1) {
                EXPECT_NEAR(glm::length(pieceEval(b, t)), r, 1e-12 * r);
            }
    }
    // Flattened within the tolerance: the arc between two vertices deviates from its chord by r - |midpoint|.
    for (double tol : {0.1, 1e-3, 1e-6}) {
        const std::vector<FlatVertex> v = flattenCurve(c, tol);
        ASSERT_GE(v.size(), 5u);
        for (size_t i = 0; i + 1 < v.size(); ++i) {
            EXPECT_NEAR(glm::length(v[i].p), r, 1e-12 * r);
            EXPECT_LT(v[i].t, v[i + 1].t);
            EXPECT_LE(r - glm::length(0.5 * (v[i].p + v[i + 1].p)), tol);
        }
        // Every joint is a vertex.
        for (double j : {0.0, 1.0, 2.0, 3.0, 4.0})
            EXPECT_TRUE(std::any_of(v.begin(), v.end(), [&](const FlatVertex& f) { return f.t == j; })) << j;
        // Not absurdly many: the optimum for a circle is pi / acos(1 - tol / r) / 2 segments per half turn.
        const double optimum = M_PI / std::acos(1 - tol / r);
        EXPECT_LT(static_cast<double>(v.size()), 3 * optimum + 8) << tol;
    }
}

TEST(BSpline, FlatteningKeepsTheToleranceForRationalAndHighDegreeCurves) {
    std::mt19937 rng(5);
    for (int p : {2, 3, 6, 20}) {
        const size_t m = static_cast<size_t>(p) + 5;
        std::vector<double> w;
        std::uniform_real_distribution<double> W(0.1, 5.0);
        for (size_t i = 0; i < m; ++i) w.push_back(W(rng));
        for (int rational = 0; rational < 2; ++rational) {
            const Curve c = bspline(randomPoints(rng, m, 2), p, randomKnots(rng, m, p), rational ? w : std::vector<double>{});
            const double tol = 0.05;
            const std::vector<FlatVertex> v = flattenCurve(c, tol);
            double worst = 0;
            for (size_t i = 0; i + 1 < v.size(); ++i) {
                EXPECT_LT(dist(v[i].p, curveEval(c, v[i].t)), 1e-9);
                for (int s = 1; s < 40; ++s) {
                    const double t = v[i].t + (v[i + 1].t - v[i].t) * s / 40.0;
                    worst = std::max(worst, splinelab::test::segmentDistance(curveEval(c, t), v[i].p, v[i + 1].p));
                }
            }
            EXPECT_LE(worst, tol) << "p=" << p << " rational=" << rational;
        }
    }
}

TEST(BSpline, BoehmInsertionKeepsTheCurveAndFullMultiplicityGivesTheBezierPoints) {
    std::mt19937 rng(8);
    for (int rational = 0; rational < 2; ++rational) {
        const int p = 3;
        const size_t m = 8;
        std::vector<double> w;
        if (rational) w = {1, 2, 0.5, 1, 3, 1, 0.7, 1};
        const Curve c = bspline(randomPoints(rng, m, 3), p, {0, 0, 0, 0, 1, 2, 2.5, 4, 5, 5, 5, 5}, w, 3);
        Curve r = c;
        for (double u : {1.0, 2.0, 2.5, 4.0})
            for (int k = 1; k < p; ++k) {
                const auto next = bsplineInsertKnot(r, u);
                ASSERT_TRUE(next);
                r = *next;
                for (int s = 0; s <= 50; ++s) EXPECT_LT(dist(curveEval(r, 5.0 * s / 50), curveEval(c, 5.0 * s / 50)), 1e-11);
            }
        EXPECT_FALSE(bsplineInsertKnot(r, 1.0));  // multiplicity p already
        EXPECT_FALSE(bsplineInsertKnot(r, 6.0));  // outside the domain
        // Now every interior knot has multiplicity p: the control points are the Bezier pieces, end to end.
        const std::vector<BezierPiece> pieces = curveBezierPieces(c);
        ASSERT_EQ(r.points.size(), 3 * pieces.size() + 1);
        for (size_t j = 0; j < pieces.size(); ++j)
            for (size_t k = 0; k < 4; ++k) {
                EXPECT_LT(dist(r.points[3 * j + k], pieces[j].ctrl[k]), 1e-11);
                if (rational) {
                    EXPECT_NEAR(r.weights[3 * j + k], pieces[j].weights[k], 1e-12);
                }
            }
    }
}

TEST(BSpline, EveryRefusalHasItsMessage) {
    const std::vector<Point> P{Point(0.0), Point(1, 0, 0), Point(2, 1, 0), Point(3, 0, 0), Point(4, 2, 0)};
    auto issue = [](const Curve& c) {
        const auto i = curveIssue(c);
        return i ? i->place + " | " + i->message : std::string("none");
    };
    Curve c = bspline(P, 0);
    EXPECT_EQ(issue(c), "degree | expected an integer from 1 to 20, got 0");
    c.degree = 21;
    EXPECT_EQ(issue(c), "degree | expected an integer from 1 to 20, got 21");
    EXPECT_EQ(curveProblem(c), "degree: expected an integer from 1 to 20, got 21");
    c.degree = 5;
    EXPECT_EQ(issue(c), "points | a bspline of degree 5 needs at least 6 control points (degree + 1), got 5");
    c.degree = 2;
    c.knots = {0, 0, 0, 1, 2, 3, 3};
    EXPECT_EQ(issue(c), "knots | expected 8 values (points + degree + 1), got 7");
    c.knots = {0, 0, 0, 1, NAN, 3, 3, 3};
    EXPECT_EQ(issue(c), "knots[4] | not a finite number");
    c.knots = {0, 0, 0, 2, 1, 3, 3, 3};
    EXPECT_EQ(issue(c), "knots[4] | decreases: 1 after 2 (knots are non-decreasing)");
    c.knots = {0, 0, 0, 1, 1, 1, 3, 3};
    EXPECT_EQ(issue(c), "knots[3] | the interior knot 1 is repeated 3 times; at most the degree (2)");
    c.knots = {0, 0, 0, 0, 1, 3, 3, 3};
    EXPECT_EQ(issue(c), "knots[0] | the end value 0 is repeated 4 times; at most degree + 1 (3)");
    c.knots = {0, 1, 2, 2, 2, 2, 5, 6};
    EXPECT_EQ(issue(c), "knots | the domain [knots[2], knots[5]] is empty: both are 2");
    c.knots = {0, 0, 0, 1, 2, 3, 3, 3};
    EXPECT_EQ(issue(c), "none");
    c.weights = {1, 1, 1};
    EXPECT_EQ(issue(c), "weights | expected one per control point (5), got 3");
    c.weights = {1, 1, 0, 1, 1};
    EXPECT_EQ(issue(c), "weights[2] | expected a positive weight, got 0");
    c.weights = {1, 1, 1, -2, 1};
    EXPECT_EQ(issue(c), "weights[3] | expected a positive weight, got -2");
    c.weights = {1, INFINITY, 1, 1, 1};
    EXPECT_EQ(issue(c), "weights[1] | not a finite number");
    c.weights.clear();
    c.closed = true;
    EXPECT_EQ(issue(c), "knots | a closed bspline is periodic uniform: knots are not allowed");
    c.knots.clear();
    EXPECT_EQ(issue(c), "none");
    // The fields of other kinds.
    Curve b = splinelab::test::makeCurve(CurveKind::Bezier, P);
    b.degree = 4;
    EXPECT_EQ(issue(b), "degree | only bspline curves have a degree");
    b.degree = 3;
    b.knots = {0, 1};
    EXPECT_EQ(issue(b), "knots | only bspline curves have knots");
    b.knots.clear();
    b.weights = {1, 1, 1, 1, 1};
    EXPECT_EQ(issue(b), "weights | only bspline curves have weights");
    b.weights.clear();
    b.closed = true;
    EXPECT_EQ(issue(b), " | closed applies to hermite, bspline, natural-cubic and catmull-rom curves only");
}
