// The mu panel's numbers per kind (mu_readout.hpp) against the mathematics: each basis shown weighs the points it
// lists into the curve's own point at mu, the partitions of unity sum to 1, the Lagrange basis is the unit vector at
// the nodes, the Hermite basis is its closed form, the rounding for reading never shows noise, and the knot ruler's
// edits keep the document's rules, each drag one undo step.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "curves/bspline.hpp"
#include "curves/hermite.hpp"
#include "curves/interpolate.hpp"
#include "editor/edits/edits.hpp"
#include "editor/readouts/mu_readout.hpp"
#include "editor_test_support.hpp"
#include "io/number_format.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::stateWith;

double dist(const Point& a, const Point& b) {
    const Point d = a - b;
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

double sum(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s;
}

Point weighed(const MuReadout& r) {
    Point p(0.0);
    for (size_t i = 0; i < r.values.size(); ++i) p += r.values[i] * r.geometry[i];
    return p;
}

const double kMus[] = {0.0, 0.13, 0.37, 0.5, 0.71, 0.999, 1.0};

// ---------------------------------------------------------------------------------------------------------
// The bases in src/curves
// ---------------------------------------------------------------------------------------------------------

TEST(HermiteBasis, IsTheClosedFormAndWeighsThePatch) {
    for (double mu : kMus) {
        const std::array<double, 4> h = hermiteBasis(mu);
        const double m2 = mu * mu, m3 = m2 * mu;
        EXPECT_NEAR(h[0], 2 * m3 - 3 * m2 + 1, 1e-15);
        EXPECT_NEAR(h[1], m3 - 2 * m2 + mu, 1e-15);
        EXPECT_NEAR(h[2], -2 * m3 + 3 * m2, 1e-15);
        EXPECT_NEAR(h[3], m3 - m2, 1e-15);
        EXPECT_NEAR(h[0] + h[2], 1.0, 1e-15);
        // The same patch in the matrix form: sum h_k G_k = a3 mu^3 + a2 mu^2 + a1 mu + a0.
        const Point G[4] = {Point(1, 2, 0), Point(3, -1, 0), Point(4, 0, 0), Point(-2, 5, 0)};
        const Point byBasis = h[0] * G[0] + h[1] * G[1] + h[2] * G[2] + h[3] * G[3];
        EXPECT_LT(dist(byBasis, hermitePatchCoeffs(G[0], G[1], G[2], G[3]).eval(mu)), 1e-13);
    }
    EXPECT_EQ(hermiteBasis(0)[1], 0.0);  // the gradients' functions vanish at both ends
    EXPECT_EQ(hermiteBasis(1)[3], 0.0);
}

TEST(LagrangeBasis, IsTheUnitVectorAtTheNodesAndSumsToOne) {
    for (int n = 1; n <= 12; ++n) {
        for (int j = 0; j <= n; ++j) {
            const std::vector<double> L = lagrangeBasis(n, static_cast<double>(j) / n);
            ASSERT_EQ(L.size(), static_cast<size_t>(n) + 1);
            for (int i = 0; i <= n; ++i) EXPECT_EQ(L[static_cast<size_t>(i)], i == j ? 1.0 : 0.0) << n << " " << i << " " << j;
        }
        for (double mu : {0.05, 0.33, 0.61, 0.97}) EXPECT_NEAR(sum(lagrangeBasis(n, mu)), 1.0, 1e-12) << n;
    }
    // Degree 3 at 0.3 by the product formula prod (mu - x_j) / (x_i - x_j).
    const double x[4] = {0, 1.0 / 3, 2.0 / 3, 1}, mu = 0.3;
    const std::vector<double> L = lagrangeBasis(3, mu);
    for (int i = 0; i < 4; ++i) {
        double l = 1;
        for (int j = 0; j < 4; ++j)
            if (j != i) l *= (mu - x[j]) / (x[i] - x[j]);
        EXPECT_NEAR(L[static_cast<size_t>(i)], l, 1e-15);
    }
    EXPECT_EQ(lagrangeBasis(0, 0.4), std::vector<double>{1.0});
}

// ---------------------------------------------------------------------------------------------------------
// Rounding for reading
// ---------------------------------------------------------------------------------------------------------

TEST(FormatForReading, NeverShowsRoundingNoise) {
    EXPECT_EQ(formatForReading(-2.132e-14, 1.0), "0");
    EXPECT_EQ(formatForReading(-2.132e-14, 250.0), "0");
    EXPECT_EQ(formatForReading(-0.00004, 1.0), "0");  // no "-0"
    EXPECT_EQ(formatForReading(0.1 + 0.2, 1.0), "0.3");
    EXPECT_EQ(formatForReading(0.140625, 1.0, 5), "0.1406");
    EXPECT_EQ(formatForReading(1.0, 1.0, 5), "1");
    EXPECT_EQ(formatForReading(1234.5678, 1000.0), "1235");
    EXPECT_EQ(formatForReading(-3.25, 400.0, 5), "-3.25");
    EXPECT_EQ(formatForReading(12.5, 0.0), "12.5");  // no scale: the value's own
    EXPECT_EQ(formatForReading(0.0, 0.0), "0");
    EXPECT_EQ(formatForReading(3e9, 3e9), "3e+09");
    EXPECT_EQ(formatForReading(1e-20, 3e9), "0");
    EXPECT_EQ(formatForReading(std::nan(""), 1.0), "nan");
    // No text ever carries an exponent for numbers of the usual sizes, nor more than the digits asked.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1000, 1000);
    for (int k = 0; k < 1000; ++k) {
        const std::string s = formatForReading(u(rng), 1000.0, 5);
        EXPECT_EQ(s.find('e'), std::string::npos) << s;
        EXPECT_LE(s.size(), 9u) << s;  // -999.99
    }
}

// ---------------------------------------------------------------------------------------------------------
// The panel's readout per kind
// ---------------------------------------------------------------------------------------------------------

TEST(MuReadout, BezierShowsTheBernsteinWeightsOfItsDegree) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 3, 0), Point(3, 3, 0), Point(5, 1, 0), Point(6, 0, 0)});
    for (double mu : kMus) {
        const auto r = muReadout(c, mu);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->basis, MuBasis::Bernstein);
        EXPECT_EQ(r->degree, 4);  // the curve's degree, not a cubic
        ASSERT_EQ(r->values.size(), 5u);
        EXPECT_NEAR(sum(r->values), 1.0, 1e-14);
        EXPECT_NEAR(r->values[0], std::pow(1 - mu, 4), 1e-14);
        EXPECT_NEAR(r->values[2], 6 * mu * mu * (1 - mu) * (1 - mu), 1e-14);
        EXPECT_LT(dist(weighed(*r), curveEval(c, r->t)), 1e-12);
        EXPECT_LT(dist(r->point, curveEval(c, mu)), 1e-12);
    }
}

TEST(MuReadout, BezierSplineShowsThePatchAtMu) {
    const Curve c = makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 2, 0), Point(2, 2, 0), Point(3, 0, 0),
                                                        Point(4, -2, 0), Point(5, -2, 0), Point(6, 0, 0)});
    const auto r = muReadout(c, 0.75);  // of 2 patches: patch 1 at local mu 0.5
    ASSERT_TRUE(r);
    EXPECT_EQ(r->degree, 3);
    EXPECT_EQ(r->patch, 1u);
    EXPECT_EQ(r->patchCount, 2u);
    EXPECT_DOUBLE_EQ(r->localMu, 0.5);
    EXPECT_DOUBLE_EQ(r->t, 1.5);
    EXPECT_EQ(r->indices, (std::vector<size_t>{3, 4, 5, 6}));
    for (double v : r->values) EXPECT_TRUE(v == 0.125 || v == 0.375) << v;
    EXPECT_LT(dist(weighed(*r), curveEval(c, 1.5)), 1e-12);
}

TEST(MuReadout, HermiteShowsItsBasisAndTheMatrixForm) {
    Curve c = makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(2, 3, 0), Point(5, 1, 0), Point(7, 4, 0)});
    c.tangents = {std::nullopt, Point(1, -1, 0), std::nullopt, std::nullopt};
    for (double mu : kMus) {
        const auto r = muReadout(c, mu);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->basis, MuBasis::Hermite);
        EXPECT_EQ(r->patchCount, 3u);
        const size_t j = r->patch;
        EXPECT_EQ(r->geometry[0], c.points[j]);
        EXPECT_EQ(r->geometry[2], c.points[j + 1]);
        EXPECT_LT(dist(r->geometry[1], curveTangents(c)[j]), 1e-12);
        EXPECT_NEAR(r->values[0] + r->values[2], 1.0, 1e-15);
        EXPECT_LT(dist(weighed(*r), r->point), 1e-12);
        const double m = r->localMu;
        EXPECT_LT(dist(((r->coeffs[3] * m + r->coeffs[2]) * m + r->coeffs[1]) * m + r->coeffs[0], r->point), 1e-12);
    }
    EXPECT_EQ(muReadout(c, 0.5)->patch, 1u);  // t = 1.5: the middle patch, as the old panel's "patch 2 of 3"
}

TEST(MuReadout, NaturalCubicAndCatmullRomShowTheirSegmentInHermiteForm) {
    const std::vector<Point> knots = {Point(0, 0, 0), Point(1, 2, 0), Point(3, 2.5, 0), Point(4, 0, 0), Point(6, 1, 0)};
    for (CurveKind k : {CurveKind::NaturalCubic, CurveKind::CatmullRom}) {
        const Curve c = makeCurve(k, knots);
        for (double mu : kMus) {
            const auto r = muReadout(c, mu);
            ASSERT_TRUE(r);
            EXPECT_EQ(r->basis, MuBasis::Hermite);
            EXPECT_LT(dist(weighed(*r), curveEval(c, r->t)), 1e-12) << kindName(k) << " " << mu;
            // The derivatives shown are the curve's: dC/dt at the segment's ends.
            EXPECT_LT(dist(r->geometry[1], curveDeriv(c, static_cast<double>(r->patch))), 1e-9) << kindName(k);
        }
    }
}

TEST(MuReadout, PolynomialShowsItsLagrangeBasis) {
    const Curve c = makeCurve(CurveKind::Polynomial, {Point(0, 0, 0), Point(1, 2, 0), Point(2, -1, 0), Point(3, 1, 0), Point(4, 0, 0)});
    for (double mu : kMus) {
        const auto r = muReadout(c, mu);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->basis, MuBasis::Lagrange);
        EXPECT_EQ(r->degree, 4);  // not a cubic, not a patch of a hermite
        ASSERT_EQ(r->values.size(), 5u);
        EXPECT_NEAR(sum(r->values), 1.0, 1e-13);
        EXPECT_LT(dist(weighed(*r), curveEval(c, mu)), 1e-12);
    }
    const auto atNode = muReadout(c, 0.25);  // node 1 of 4
    EXPECT_EQ(atNode->values, (std::vector<double>{0, 1, 0, 0, 0}));
}

TEST(MuReadout, QuadraticAndParabolaShowTheirCoefficients) {
    const Curve q = makeCurve(CurveKind::Quadratic, {Point(0, 0, 0), Point(2, 3, 0), Point(5, 1, 0)});
    const auto rq = muReadout(q, 0.3);
    ASSERT_TRUE(rq);
    EXPECT_EQ(rq->basis, MuBasis::Quadratic);
    // Through P0 at 0, P1 at 1/2, P2 at 1: a0 = P0, a1 = 4 P1 - 3 P0 - P2, a2 = 2 P0 - 4 P1 + 2 P2.
    EXPECT_LT(dist(rq->coeffs[0], Point(0, 0, 0)), 1e-12);
    EXPECT_LT(dist(rq->coeffs[1], Point(3, 11, 0)), 1e-12);
    EXPECT_LT(dist(rq->coeffs[2], Point(2, -10, 0)), 1e-12);
    EXPECT_LT(dist((rq->coeffs[2] * 0.3 + rq->coeffs[1]) * 0.3 + rq->coeffs[0], rq->point), 1e-12);

    const Curve p = makeCurve(CurveKind::Parabola, {Point(-1, 4, 0), Point(1, 0, 0), Point(2, 1, 0)});
    const auto rp = muReadout(p, 0.5);  // x = 0.5 on [-1, 2]
    ASSERT_TRUE(rp);
    EXPECT_EQ(rp->basis, MuBasis::Parabola);
    EXPECT_DOUBLE_EQ(rp->t, 0.5);
    // y = x^2 - 2x + 1 through (-1, 4), (1, 0), (2, 1).
    EXPECT_NEAR(rp->parabola.a2, 1, 1e-12);
    EXPECT_NEAR(rp->parabola.a1, -2, 1e-12);
    EXPECT_NEAR(rp->parabola.a0, 1, 1e-12);
    EXPECT_NEAR(rp->point.y, 0.25, 1e-12);
}

TEST(MuReadout, ACollinearQuadraticReadsItsZeroCoefficientAsZero) {
    // Equally spaced on a line: a2 is zero in exact arithmetic; whatever rounding leaves must read "0".
    const Curve q = makeCurve(CurveKind::Quadratic, {Point(0.1, 0.7, 0), Point(0.4, 1.3, 0), Point(0.7, 1.9, 0)});
    const auto r = muReadout(q, 0.5);
    ASSERT_TRUE(r);
    const double scale = readingScale(q.points);
    EXPECT_EQ(formatForReading(r->coeffs[2].x, scale, 5), "0");
    EXPECT_EQ(formatForReading(r->coeffs[2].y, scale, 5), "0");
    EXPECT_EQ(formatForReading(r->coeffs[1].x, scale, 5), "0.6");
}

TEST(MuReadout, BSplineShowsThePPlusOneActiveBasisFunctions) {
    Curve c = makeCurve(CurveKind::BSpline, {Point(0, 0, 0), Point(1, 2, 0), Point(2, -1, 0), Point(3, 2, 0), Point(4, 0, 0),
                                             Point(5, 1, 0)});
    c.degree = 3;
    for (double mu : kMus) {
        const auto r = muReadout(c, mu);
        ASSERT_TRUE(r);
        EXPECT_EQ(r->basis, MuBasis::BSpline);
        ASSERT_EQ(r->values.size(), 4u);
        EXPECT_NEAR(sum(r->values), 1.0, 1e-14);
        EXPECT_LT(dist(weighed(*r), curveEval(c, r->t)), 1e-12);
        // Each value is the Cox-de Boor N_i,p(t) (inside the domain, where right-continuity does not matter).
        if (mu > 0 && mu < 1) {
            for (size_t k = 0; k < 4; ++k) EXPECT_NEAR(r->values[k], coxDeBoor(r->knots, r->firstBasis + k, 3, r->t), 1e-14);
        }
        EXPECT_LE(r->knots[r->span], r->t);
    }
    // NURBS: sum N_i w_i P_i / sum N_i w_i.
    c.weights = {1, 2, 0.5, 1, 3, 1};
    const auto r = muReadout(c, 0.4);
    Point num(0.0);
    double den = 0;
    for (size_t k = 0; k < 4; ++k) {
        num += r->values[k] * r->weights[k] * r->geometry[k];
        den += r->values[k] * r->weights[k];
    }
    EXPECT_LT(dist(num / den, r->point), 1e-12);
}

TEST(MuReadout, AClosedBSplineWrapsItsPoints) {
    Curve c = makeCurve(CurveKind::BSpline, {Point(0, 0, 0), Point(2, 0, 0), Point(2, 2, 0), Point(0, 2, 0)});
    c.closed = true;
    const auto r = muReadout(c, 0.9);  // t = 3.6: the last segment, P3 P0 P1 P2
    ASSERT_TRUE(r);
    EXPECT_EQ(r->indices, (std::vector<size_t>{3, 0, 1, 2}));
    EXPECT_NEAR(sum(r->values), 1.0, 1e-14);
    EXPECT_LT(dist(weighed(*r), r->point), 1e-12);
}

TEST(MuReadout, AnInvalidCurveShowsNothing) {
    EXPECT_FALSE(muReadout(makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 0, 0)}), 0.5));
}

// ---------------------------------------------------------------------------------------------------------
// The knot vector, edited
// ---------------------------------------------------------------------------------------------------------

Curve cubicBSpline() {  // seven points: knots 0 0 0 0 1 2 3 4 4 4 4
    Curve c = makeCurve(CurveKind::BSpline, {Point(100, 100, 0), Point(200, 300, 0), Point(300, 100, 0), Point(400, 300, 0),
                                             Point(500, 100, 0), Point(600, 300, 0), Point(700, 100, 0)},
                        "b");
    c.degree = 3;
    return c;
}

TEST(MoveKnot, StaysBetweenItsNeighbours) {
    const Curve c = cubicBSpline();
    ASSERT_EQ(bsplineKnots(c), (std::vector<double>{0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}));
    KnotMove m = moveKnot(c, 5, 2.5);
    ASSERT_TRUE(m.knots);
    EXPECT_EQ((*m.knots)[5], 2.5);
    m = moveKnot(c, 5, 9);  // past knot 6 (= 3): stops there
    ASSERT_TRUE(m.knots);
    EXPECT_EQ((*m.knots)[5], 3.0);
    EXPECT_EQ(m.value, 3.0);
    m = moveKnot(c, 5, -9);
    ASSERT_TRUE(m.knots);
    EXPECT_EQ((*m.knots)[5], 1.0);
    for (size_t i = 1; i < m.knots->size(); ++i) EXPECT_LE((*m.knots)[i - 1], (*m.knots)[i]);
}

TEST(MoveKnot, RespectsTheMultiplicityRules) {
    Curve c = cubicBSpline();
    c.knots = {0, 0, 0, 0, 2, 2, 3, 4, 4, 4, 4};  // 2 twice
    ASSERT_FALSE(curveProblem(c));
    KnotMove m = moveKnot(c, 6, 2);  // a third time: p = 3 allows it
    ASSERT_TRUE(m.knots) << m.reason;
    c.knots = *m.knots;
    m = moveKnot(c, 7, 1);  // kept at u_6 = 2, where the interior value 2 would appear four times: refused
    EXPECT_FALSE(m.knots);
    EXPECT_NE(m.reason.find("knot 7"), std::string::npos) << m.reason;
    // An end value may appear p + 1 times, not more: knot 4 down onto the start would make 0 five times.
    m = moveKnot(cubicBSpline(), 4, 0);
    EXPECT_FALSE(m.knots);
    EXPECT_FALSE(m.reason.empty());
}

TEST(MoveKnot, RefusesAClosedBSpline) {
    Curve c = makeCurve(CurveKind::BSpline, {Point(0, 0, 0), Point(2, 0, 0), Point(2, 2, 0), Point(0, 2, 0)});
    c.closed = true;
    const KnotMove m = moveKnot(c, 3, 0.5);
    EXPECT_FALSE(m.knots);
    EXPECT_NE(m.reason.find("periodic"), std::string::npos);
}

TEST(KnotEdits, ATypedKnotIsOneUndoStep) {
    EditorState s = stateWith({cubicBSpline()});
    ASSERT_TRUE(setKnot(s, 0, 5, 2.5));
    EXPECT_EQ(s.doc.curves[0].knots[5], 2.5);
    EXPECT_EQ(s.history.undoCount(), 1u);
    EXPECT_FALSE(setKnot(s, 0, 4, 0));  // refused: the status says why, nothing recorded
    EXPECT_TRUE(s.status.error);
    EXPECT_EQ(s.history.undoCount(), 1u);
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0], cubicBSpline());
}

TEST(KnotEdits, ADragIsOneUndoStep) {
    EditorState s = stateWith({cubicBSpline()});
    const std::optional<KnotDrag> d = beginKnotDrag(s, 0, 5);
    ASSERT_TRUE(d);
    const Point before = curveEval(s.doc.curves[0], 2.2);
    for (double u : {2.1, 2.3, 2.6, 9.0, 2.8}) dragKnotTo(s, *d, u);
    EXPECT_EQ(s.doc.curves[0].knots[5], 2.8);
    EXPECT_NE(curveEval(s.doc.curves[0], 2.2), before);  // the curve follows the drag live
    EXPECT_EQ(s.history.undoCount(), 0u);
    ASSERT_TRUE(endKnotDrag(s, *d));
    EXPECT_EQ(s.history.undoCount(), 1u);
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0], cubicBSpline());
    ASSERT_TRUE(redo(s));
    EXPECT_EQ(s.doc.curves[0].knots[5], 2.8);
}

TEST(KnotEdits, ADragThatComesBackRecordsNothing) {
    EditorState s = stateWith({cubicBSpline()});
    const std::optional<KnotDrag> d = beginKnotDrag(s, 0, 5);
    ASSERT_TRUE(d);
    dragKnotTo(s, *d, 2.4);
    dragKnotTo(s, *d, 2.0);
    EXPECT_FALSE(endKnotDrag(s, *d));
    EXPECT_EQ(s.history.undoCount(), 0u);
    EXPECT_EQ(s.doc.curves[0], cubicBSpline());  // the default knots stay implicit
}

TEST(KnotEdits, ARefusedDragStepLeavesTheKnotWhereItWas) {
    Curve c = cubicBSpline();
    c.knots = {0, 0, 0, 0, 2, 2, 2, 4, 4, 4, 4};
    EditorState s = stateWith({c});
    const std::optional<KnotDrag> d = beginKnotDrag(s, 0, 7);
    ASSERT_TRUE(d);
    EXPECT_TRUE(dragKnotTo(s, *d, 3));
    EXPECT_FALSE(dragKnotTo(s, *d, 1));  // onto the triple 2: refused
    EXPECT_EQ(s.doc.curves[0].knots[7], 3.0);
    EXPECT_TRUE(s.status.error);
    EXPECT_TRUE(endKnotDrag(s, *d));
    EXPECT_EQ(s.history.undoCount(), 1u);
}

}  // namespace
}  // namespace splinelab
