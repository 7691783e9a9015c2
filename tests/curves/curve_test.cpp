// Every kind: validation messages, domains, interpolation of knots, sampling, and exact conversions.
#include <gtest/gtest.h>

#include "curves/bezier.hpp"
#include "curves/curve.hpp"
#include "curves/hermite.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;
using splinelab::test::makeCurve;

namespace {

Curve bsplineOf(std::vector<Point> P, std::vector<double> knots, bool closed) {
    Curve c = makeCurve(CurveKind::BSpline, std::move(P), closed ? 3 : 2);
    c.knots = std::move(knots);
    c.closed = closed;
    c.degree = closed ? 2 : 3;
    return c;
}

std::vector<Curve> oneOfEachKind() {
    return {
        makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(100, 200, 0), Point(300, 250, 0), Point(400, 0, 0), Point(500, 90, 0)}),
        makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(100, 200, 0), Point(300, 250, 0), Point(400, 0, 0)}),
        makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(100, 200, 0), Point(300, 250, 0)}),
        makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(50, 100, 0), Point(100, 100, 0), Point(150, 0, 0),
                                       Point(200, -100, 0), Point(250, -100, 0), Point(300, 0, 0)}),
        makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(100, 150, 0), Point(250, 100, 0), Point(300, 0, 0)}),
        makeCurve(CurveKind::Quadratic, {Point(0, 0, 0), Point(150, 200, 0), Point(300, 50, 0)}),
        makeCurve(CurveKind::Parabola, {Point(40, 10, 0), Point(-20, 80, 0), Point(100, -30, 0)}),
        makeCurve(CurveKind::Polynomial, {Point(0, 0, 0), Point(80, 120, 0), Point(160, -40, 0), Point(240, 90, 0),
                                     Point(320, 0, 0)}),
        makeCurve(CurveKind::Quadratic, {Point(0, 0, 5), Point(150, 200, -20), Point(300, 50, 30)}, 3),
        makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(10, 15, 5), Point(25, 10, -5)}, 3),
        bsplineOf({Point(0, 0, 0), Point(50, 120, 0), Point(150, 130, 0), Point(200, 0, 0), Point(260, -60, 0), Point(320, 40, 0)},
                  {0, 0, 0, 0, 1, 1.5, 3, 3, 3, 3}, false),
        bsplineOf({Point(0, 0, 10), Point(80, 10, 0), Point(90, 90, -10), Point(10, 80, 0)}, {}, true),
        makeCurve(CurveKind::NaturalCubic, {Point(0, 0, 0), Point(100, 150, 0), Point(250, 100, 0), Point(300, 0, 0)}),
        makeCurve(CurveKind::CatmullRom, {Point(0, 0, 0), Point(10, 15, 5), Point(11, 15, 5), Point(25, 10, -5)}, 3),
    };
}

double scaleOf(const Curve& c) {
    double s = 1;
    for (const Point& p : c.points) s = std::max(s, dist(p, Point(0.0)));
    return s;
}

}  // namespace

TEST(CurveKinds, NamesRoundTrip) {
    for (CurveKind k : kAllKinds) EXPECT_EQ(kindFromName(kindName(k)), k);
    EXPECT_FALSE(kindFromName("nurbs").has_value());
    EXPECT_EQ(kindName(CurveKind::BezierSpline), "bezier-spline");
    EXPECT_TRUE(isInterpolating(CurveKind::Hermite));
    EXPECT_FALSE(isInterpolating(CurveKind::Bezier));
}

TEST(CurveProblem, CountsAndValues) {
    EXPECT_EQ(curveProblem(makeCurve(CurveKind::BezierSpline, {Point(0.0), Point(1.0), Point(2.0), Point(3.0), Point(4.0)}, 3)),
              "bezier-spline needs 3k+1 points (k >= 1), got 5");
    EXPECT_EQ(curveProblem(makeCurve(CurveKind::Bezier, {Point(0.0)}, 3)), "bezier needs at least 2 points, got 1");
    EXPECT_EQ(curveProblem(makeCurve(CurveKind::Quadratic, {Point(0.0), Point(1.0)}, 3)), "quadratic needs exactly 3 points, got 2");
    EXPECT_EQ(curveProblem(makeCurve(CurveKind::Parabola, {Point(1, 0, 0), Point(2, 1, 0), Point(1, 5, 0)})),
              "parabola needs 3 points of distinct x; points 0 and 2 share x = 1");
    EXPECT_EQ(curveProblem(makeCurve(CurveKind::Parabola, {Point(1, 0, 1), Point(2, 1, 0), Point(3, 5, 0)}, 3)),
              "parabola is y = a2 x^2 + a1 x + a0: its points must be 2D");
    EXPECT_EQ(curveProblem(makeCurve(CurveKind::Bezier, {Point(0.0), Point(NAN, 0, 0)}, 3)), "points[1]: not a finite number");
    Curve h = makeCurve(CurveKind::Hermite, {Point(0.0), Point(1, 0, 0)});
    h.tangents = {Point(1, 0, 0)};
    EXPECT_EQ(curveProblem(h), "tangents: expected one per knot (2), got 1");
    for (const Curve& c : oneOfEachKind()) EXPECT_FALSE(curveProblem(c).has_value()) << kindName(c.kind);
}

TEST(CurveDomain, AsTheDocumentFormatSays) {
    const auto all = oneOfEachKind();
    EXPECT_EQ(curveDomain(all[0]).t1, 1.0);
    EXPECT_EQ(curveDomain(all[3]).t1, 2.0);  // two patches
    EXPECT_EQ(curveDomain(all[4]).t1, 3.0);  // four knots, open
    Curve closed = all[4];
    closed.closed = true;
    EXPECT_EQ(curveDomain(closed).t1, 4.0);
    EXPECT_EQ(curveDomain(all[6]).t0, -20.0);  // parabola: smallest to largest knot x
    EXPECT_EQ(curveDomain(all[6]).t1, 100.0);
}

TEST(CurveEval, InterpolatingKindsPassThroughTheirKnots) {
    for (const Curve& c : oneOfEachKind()) {
        if (!isInterpolating(c.kind)) continue;
        const int n = static_cast<int>(c.points.size());
        for (int i = 0; i < n; ++i) {
            double t = 0;
            switch (c.kind) {
                case CurveKind::Hermite:
                case CurveKind::NaturalCubic:
                case CurveKind::CatmullRom: t = i; break;
                case CurveKind::Quadratic: t = i / 2.0; break;
                case CurveKind::Polynomial: t = double(i) / (n - 1); break;
                case CurveKind::Parabola: t = c.points[static_cast<size_t>(i)].x; break;
                case CurveKind::Bezier:
                case CurveKind::BezierSpline:
                case CurveKind::BSpline: break;  // approximating: skipped above
            }
            EXPECT_LT(dist(curveEval(c, t), c.points[static_cast<size_t>(i)]), 1e-12 * scaleOf(c)) << kindName(c.kind) << i;
        }
    }
}

TEST(CurveEval, ApproximatingKindsInterpolateOnlyTheEnds) {
    const Curve s = oneOfEachKind()[3];
    EXPECT_EQ(curveEval(s, 0), s.points[0]);
    EXPECT_EQ(curveEval(s, 1), s.points[3]);
    EXPECT_EQ(curveEval(s, 2), s.points[6]);
    EXPECT_GT(dist(curveEval(s, 1.0 / 3.0), s.points[1]), 1.0);
}

TEST(CurveEval, ClosedHermiteWrapsAround) {
    Curve c = makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(100, 0, 0), Point(100, 100, 0), Point(0, 100, 0)});
    c.closed = true;
    EXPECT_LT(dist(curveEval(c, 4.0), c.points[0]), 1e-12);
    EXPECT_LT(dist(curveEval(c, 3.0), c.points[3]), 1e-12);
    // The gradient at the first knot is the wrapped central difference.
    EXPECT_LT(dist(curveDeriv(c, 0.0), (c.points[1] - c.points[3]) / 2.0), 1e-12);
}

TEST(CurveDeriv, AgreesWithFiniteDifferencesForEveryKind) {
    for (const Curve& c : oneOfEachKind()) {
        const Domain d = curveDomain(c);
        const double h = 1e-6 * (d.t1 - d.t0);
        for (double f : {0.13, 0.41, 0.77}) {
            const double t = d.t0 + f * (d.t1 - d.t0);
            const Point fd = (curveEval(c, t + h) - curveEval(c, t - h)) / (2 * h);
            EXPECT_LT(dist(curveDeriv(c, t), fd), 1e-5 * (1 + dist(fd, Point(0.0)))) << kindName(c.kind);
        }
    }
}

TEST(CurveSample, EvenlySpacedOverTheDomainBothEndsIncluded) {
    for (const Curve& c : oneOfEachKind()) {
        const auto s = sampleCurve(c, 11);
        ASSERT_EQ(s.size(), 11u);
        const Domain d = curveDomain(c);
        EXPECT_EQ(s.front().t, d.t0);
        EXPECT_EQ(s.back().t, d.t1);
        for (size_t i = 0; i < s.size(); ++i) {
            EXPECT_NEAR(s[i].t, d.t0 + (d.t1 - d.t0) * double(i) / 10.0, 1e-12 * (1 + std::abs(d.t1)));
            EXPECT_EQ(s[i].p, curveEval(c, s[i].t));
        }
    }
}

TEST(CurveBezierPieces, ReproduceTheCurve) {
    for (const Curve& c : oneOfEachKind()) {
        const auto pieces = curveBezierPieces(c);
        ASSERT_FALSE(pieces.empty()) << kindName(c.kind);
        for (const BezierPiece& p : pieces)
            for (int k = 0; k <= 10; ++k) {
                const double mu = k / 10.0;
                const double t = p.t0 + mu * (p.t1 - p.t0);
                EXPECT_LT(dist(splinelab::test::bernsteinSumLD(p.ctrl, mu), curveEval(c, t)), 1e-9 * scaleOf(c))
                    << kindName(c.kind) << " t=" << t;
            }
    }
}

TEST(CurveFlatten, KeepsToleranceAndHasEveryJointAsAVertex) {
    for (const Curve& c : oneOfEachKind())
        for (double tol : {1.0, 0.25, 0.01}) {
            const auto poly = flattenCurve(c, tol);
            ASSERT_GE(poly.size(), 2u);
            for (const FlatVertex& v : poly) EXPECT_LT(dist(v.p, curveEval(c, v.t)), 1e-9 * scaleOf(c));
            for (double j : curveJoints(c)) {
                bool found = false;
                for (const FlatVertex& v : poly) found = found || v.t == j;
                EXPECT_TRUE(found) << kindName(c.kind) << " joint " << j;
            }
            double worst = 0;
            for (size_t i = 0; i + 1 < poly.size(); ++i)
                for (int s = 1; s < 50; ++s) {
                    const double t = poly[i].t + (poly[i + 1].t - poly[i].t) * s / 50.0;
                    worst = std::max(worst, splinelab::test::segmentDistance(curveEval(c, t), poly[i].p, poly[i + 1].p));
                }
            EXPECT_LE(worst, tol * (1 + 1e-9)) << kindName(c.kind);
        }
}

TEST(Conversions, KeepTheShapeToOneInATrillion) {
    int converted = 0;
    for (const Curve& c : oneOfEachKind())
        for (CurveKind target : kAllKinds) {
            const auto r = convertKeepShape(c, target);
            if (!r) continue;
            ++converted;
            ASSERT_FALSE(curveProblem(*r).has_value()) << kindName(c.kind) << "->" << kindName(target);
            EXPECT_EQ(r->kind, target);
            // The same fraction of the domain, or of the same piece where both have as many joints (the pieces are
            // kept, their lengths in t may not be: a bspline's knot spans become unit patches).
            const Domain a = curveDomain(c), b = curveDomain(*r);
            const std::vector<double> ja = curveJoints(c), jb = curveJoints(*r);
            const bool byPiece = ja.size() == jb.size();
            for (int k = 0; k <= 40; ++k) {
                const double f = k / 40.0;
                double ta = a.t0 + f * (a.t1 - a.t0), tb = b.t0 + f * (b.t1 - b.t0);
                if (byPiece) {
                    size_t j = 0;
                    while (j + 2 < ja.size() && ta > ja[j + 1]) ++j;
                    tb = jb[j] + (ta - ja[j]) / (ja[j + 1] - ja[j]) * (jb[j + 1] - jb[j]);
                }
                const Point pa = curveEval(c, ta);
                const Point pb = curveEval(*r, tb);
                EXPECT_LT(dist(pa, pb), 1e-12 * scaleOf(c) * (target == CurveKind::Polynomial || c.kind == CurveKind::Polynomial ? 1e3 : 1))
                    << kindName(c.kind) << " -> " << kindName(target) << " f=" << f;
            }
        }
    EXPECT_GE(converted, 30);
}

TEST(Conversions, TheOnesTheEditorNeedsExist) {
    const auto all = oneOfEachKind();
    // Interpolating <-> approximating without changing the shape:
    EXPECT_TRUE(convertKeepShape(all[5], CurveKind::Bezier));        // quadratic -> Bezier of degree 2
    EXPECT_TRUE(convertKeepShape(all[2], CurveKind::Quadratic));     // and back
    EXPECT_TRUE(convertKeepShape(all[7], CurveKind::Bezier));        // polynomial -> Bezier of the same degree
    EXPECT_TRUE(convertKeepShape(all[0], CurveKind::Polynomial));
    EXPECT_TRUE(convertKeepShape(all[4], CurveKind::BezierSpline));  // Hermite -> chain
    EXPECT_TRUE(convertKeepShape(all[6], CurveKind::Bezier));        // parabola -> quadratic Bezier
    EXPECT_TRUE(convertKeepShape(all[5], CurveKind::Hermite));       // quadratic -> Hermite keeps all three knots
    EXPECT_EQ(convertKeepShape(all[5], CurveKind::Hermite)->points.size(), 3u);
    EXPECT_EQ(convertKeepShape(all[7], CurveKind::Bezier)->points.size(), all[7].points.size());
    // No exact form: a quintic is no chain of cubics, a kinked chain has no one-gradient-per-knot Hermite form.
    EXPECT_FALSE(convertKeepShape(all[0], CurveKind::BezierSpline));
    Curve kinked = all[3];
    kinked.points[4] += Point(0, 30, 0);
    EXPECT_FALSE(convertKeepShape(kinked, CurveKind::Hermite));
    EXPECT_FALSE(convertKeepShape(all[8], CurveKind::Parabola));     // 3D
}

TEST(Conversions, HermiteToChainAndBackIsExactAndKeepsImplicitTangentsImplicit) {
    const Curve h = oneOfEachKind()[4];
    const auto chain = convertKeepShape(h, CurveKind::BezierSpline);
    ASSERT_TRUE(chain);
    EXPECT_EQ(chain->points.size(), 10u);
    const auto back = convertKeepShape(*chain, CurveKind::Hermite);
    ASSERT_TRUE(back);
    ASSERT_EQ(back->points.size(), 4u);
    for (size_t i = 0; i < 4; ++i) EXPECT_LT(dist(back->points[i], h.points[i]), 1e-12);
    EXPECT_TRUE(back->tangents.empty());
}

TEST(Reinterpret, KeepsThePointsAndMakesAValidCurve) {
    for (const Curve& c : oneOfEachKind())
        for (CurveKind target : kAllKinds) {
            const Curve r = reinterpretKeepPoints(c, target);
            if (target == CurveKind::Parabola && (c.dim == 3)) continue;
            const auto problem = curveProblem(r);
            if (target == CurveKind::Parabola && problem) continue;  // equal x cannot be made distinct honestly
            EXPECT_FALSE(problem.has_value()) << kindName(c.kind) << "->" << kindName(target) << ": " << *problem;
            EXPECT_EQ(r.points.front(), c.points.front());
        }
    const Curve q = oneOfEachKind()[5];
    const Curve b = reinterpretKeepPoints(q, CurveKind::Bezier);
    EXPECT_EQ(b.points, q.points);
    EXPECT_GT(dist(curveEval(b, 0.5), q.points[1]), 1.0);  // approximating: no longer through the middle point
}

TEST(Reinterpret, ToAThreePointKindKeepsTheEndsAndTheMiddlePoint) {
    for (size_t n = 4; n <= 10; ++n) {
        std::vector<Point> pts;
        for (size_t i = 0; i < n; ++i) pts.push_back(Point(double(i), double(i * i), 0));
        for (CurveKind target : {CurveKind::Quadratic, CurveKind::Parabola}) {
            const Curve r = reinterpretKeepPoints(makeCurve(CurveKind::Polynomial, pts, 2), target);
            ASSERT_EQ(r.points.size(), 3u) << n;
            EXPECT_EQ(r.points[0], pts[0]);
            EXPECT_EQ(r.points[1], pts[n / 2]) << n;  // of an even count, the later of the two middle points
            EXPECT_EQ(r.points[2], pts[n - 1]);
        }
    }
    // Too few points grow by halving the last segment until the count rule allows them: 2 -> 4 for a bezier-spline.
    const Curve s = reinterpretKeepPoints(makeCurve(CurveKind::Bezier, {Point(0.0), Point(4, 0, 0)}, 2), CurveKind::BezierSpline);
    ASSERT_EQ(s.points.size(), 4u);
    EXPECT_EQ(s.points[1], Point(2, 0, 0));
    EXPECT_EQ(s.points[2], Point(3, 0, 0));
    EXPECT_EQ(s.points[3], Point(4, 0, 0));
}
