// convertKeepingShape against the mathematics: every conversion that answers is the same curve to 1e-12 of its
// size, by dense evaluation of both curves (curveEval, not the conversion code) and, for the knot vectors it
// writes, by an independent Cox-de Boor sum; every refusal says why.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/common.hpp>

#include "curves/curve.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::basisLD;
using splinelab::test::dist;
using splinelab::test::makeCurve;

namespace {

// The diagonal of the control points' box: the curve's size.
double sizeOf(const Curve& c) {
    Point lo(1e300), hi(-1e300);
    for (const Point& p : c.points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return std::max(dist(lo, hi), 1e-300);
}

// The parameter of `to` that corresponds to t of `from`: joint to joint linearly where both have as many joints
// (a conversion keeps the pieces, maybe not their lengths in t), the whole domain linearly otherwise (a single
// polynomial cut at its knots, such as a quadratic, against its one-piece form).
double mapParameter(const Curve& from, const Curve& to, double t) {
    const std::vector<double> a = curveJoints(from), b = curveJoints(to);
    if (a.size() == b.size() && a.size() >= 2) {
        size_t j = 0;
        while (j + 2 < a.size() && t > a[j + 1]) ++j;
        const double f = (t - a[j]) / (a[j + 1] - a[j]);
        return b[j] + f * (b[j + 1] - b[j]);
    }
    const Domain da = curveDomain(from), db = curveDomain(to);
    return db.t0 + (t - da.t0) / (da.t1 - da.t0) * (db.t1 - db.t0);
}

// The largest distance between the two curves at 64 parameters per piece of `from`, in units of its size.
double shapeError(const Curve& from, const Curve& to) {
    const std::vector<double> joints = curveJoints(from);
    double worst = 0;
    for (size_t j = 0; j + 1 < joints.size(); ++j)
        for (int k = 0; k <= 64; ++k) {
            const double t = joints[j] + (joints[j + 1] - joints[j]) * k / 64.0;
            worst = std::max(worst, dist(curveEval(from, t), curveEval(to, mapParameter(from, to, t))));
        }
    return worst / sizeOf(from);
}

Point coxDeBoorSum(const std::vector<double>& u, int p, const std::vector<Point>& P, double t) {
    t = std::min(t, std::nextafter(u[P.size()], -1e300));  // the end of the domain: the limit from inside
    long double x = 0, y = 0, z = 0;
    for (size_t i = 0; i < P.size(); ++i) {
        const long double n = basisLD(u, i, p, t);
        x += n * P[i].x;
        y += n * P[i].y;
        z += n * P[i].z;
    }
    return Point(double(x), double(y), double(z));
}

Curve bspline(std::vector<Point> P, int degree, std::vector<double> knots = {}, int dim = 2) {
    Curve c = makeCurve(CurveKind::BSpline, std::move(P), dim);
    c.degree = degree;
    c.knots = std::move(knots);
    return c;
}

const std::vector<Point> kChain = {Point(0, 0, 0),     Point(50, 100, 0),  Point(100, 100, 0), Point(150, 0, 0),
                                   Point(200, -100, 0), Point(250, -120, 0), Point(300, 0, 0),  Point(320, 40, 0),
                                   Point(380, 90, 0),  Point(400, 10, 0)};
const std::vector<Point> kKnots = {Point(0, 0, 0), Point(100, 150, 0), Point(250, 100, 0), Point(300, 0, 0), Point(380, 60, 0)};
const std::vector<Point> kKnots3D = {Point(0, 0, 0), Point(10, 15, 5), Point(11, 15, 5), Point(25, 10, -5), Point(30, 0, 0)};

ShapeConversion expectExact(const Curve& c, CurveKind target, const char* what) {
    ShapeConversion r = convertKeepingShape(c, target);
    EXPECT_TRUE(r.curve) << what << ": " << r.reason;
    if (!r.curve) return r;
    EXPECT_EQ(r.curve->kind, target) << what;
    EXPECT_FALSE(curveProblem(*r.curve)) << what << ": " << *curveProblem(*r.curve);
    EXPECT_EQ(r.curve->name, c.name) << what;
    EXPECT_LT(shapeError(c, *r.curve), 1e-12) << what;
    EXPECT_LT(shapeError(*r.curve, c), 1e-12) << what << " (and the other way)";
    return r;
}

TEST(ConvertKeepShape, BezierSplineToBSplineHasKnotsOfMultiplicityThree) {
    Curve chain = makeCurve(CurveKind::BezierSpline, kChain);
    chain.name = "s";
    const ShapeConversion r = expectExact(chain, CurveKind::BSpline, "bezier-spline -> bspline");
    ASSERT_TRUE(r.curve);
    EXPECT_EQ(r.curve->degree, 3);
    EXPECT_EQ(r.curve->points, chain.points) << "each span's Bezier points are the chain's own";
    EXPECT_EQ(r.curve->knots, (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 3}));
    // The knot vector means what the issue says: the Cox-de Boor sum over it is the chain, patch j on [j, j+1].
    for (int k = 0; k <= 300; ++k) {
        const double t = 3.0 * k / 300;
        const size_t j = std::min<size_t>(2, size_t(t));
        const Point bezier = splinelab::test::bernsteinSumLD(std::span<const Point>(kChain).subspan(3 * j, 4), t - j);
        EXPECT_LT(dist(coxDeBoorSum(r.curve->knots, 3, r.curve->points, t), bezier), 1e-12 * sizeOf(chain)) << t;
    }
    // And back: the same points.
    const ShapeConversion back = expectExact(*r.curve, CurveKind::BezierSpline, "bspline -> bezier-spline");
    ASSERT_TRUE(back.curve);
    for (size_t i = 0; i < kChain.size(); ++i) EXPECT_LT(dist(back.curve->points[i], kChain[i]), 1e-12 * sizeOf(chain));
}

TEST(ConvertKeepShape, BSplinesOfDegreeUpToThreeBecomeBezierSplines) {
    const std::vector<Point> P = {Point(0, 0, 0), Point(50, 120, 0), Point(150, 130, 0), Point(200, 0, 0), Point(260, -60, 0),
                                  Point(320, 40, 0)};
    expectExact(bspline(P, 3), CurveKind::BezierSpline, "clamped uniform cubic");
    expectExact(bspline(P, 3, {0, 0, 0, 0, 1, 1.5, 3, 3, 3, 3}), CurveKind::BezierSpline, "non-uniform cubic");
    expectExact(bspline(P, 3, {-2, -1, 0, 0.5, 1, 1.5, 3, 4, 5, 6}), CurveKind::BezierSpline, "unclamped cubic");
    expectExact(bspline(P, 2), CurveKind::BezierSpline, "quadratic pieces, elevated");
    expectExact(bspline(P, 1), CurveKind::BezierSpline, "the control polygon");
    const std::vector<Point> P7(kChain.begin(), kChain.begin() + 7);
    const ShapeConversion r = expectExact(bspline(P7, 3, {0, 0, 0, 0, 1, 1, 1, 2.5, 2.5, 2.5, 2.5}), CurveKind::BezierSpline,
                                          "with a triple knot");
    ASSERT_TRUE(r.curve);
    EXPECT_EQ(r.curve->points.size(), 2u * 3 + 1) << "one patch per non-empty knot span";
    for (size_t i = 0; i < P7.size(); ++i) EXPECT_LT(dist(r.curve->points[i], P7[i]), 1e-12 * 400) << "Bezier knots: the points";
    Curve sameWeights = bspline(P, 3);
    sameWeights.weights.assign(P.size(), 2.5);
    expectExact(sameWeights, CurveKind::BezierSpline, "equal weights cancel: not rational");
    Curve highButCubic = bspline({Point(0, 0, 0), Point(1, 1, 0), Point(2, 2, 0), Point(3, 3, 0), Point(4, 4, 0), Point(5, 5, 0)}, 5);
    expectExact(highButCubic, CurveKind::BezierSpline, "degree 5 that is exactly a line");
}

TEST(ConvertKeepShape, AClosedBSplineBecomesAChainThatEndsWhereItStarts) {
    Curve c = bspline({Point(0, 0, 10), Point(80, 10, 0), Point(90, 90, -10), Point(10, 80, 0), Point(-20, 40, 5)}, 3, {}, 3);
    c.closed = true;
    const ShapeConversion r = expectExact(c, CurveKind::BezierSpline, "closed cubic bspline");
    ASSERT_TRUE(r.curve);
    EXPECT_EQ(r.curve->points.size(), 3u * 5 + 1);
    EXPECT_EQ(r.curve->points.front(), r.curve->points.back()) << "the last joint is the first";
    c.degree = 2;
    expectExact(c, CurveKind::BezierSpline, "closed quadratic bspline");
}

TEST(ConvertKeepShape, NaturalCubicToHermiteAndBezierSpline) {
    Curve open = makeCurve(CurveKind::NaturalCubic, kKnots);
    expectExact(open, CurveKind::BezierSpline, "natural-cubic -> bezier-spline");
    const ShapeConversion h = expectExact(open, CurveKind::Hermite, "natural-cubic -> hermite");
    ASSERT_TRUE(h.curve);
    EXPECT_EQ(h.curve->points, open.points) << "the same knots";
    EXPECT_EQ(h.curve->tangents.size(), open.points.size()) << "the spline's derivatives are explicit gradients";
    Curve clamped = open;
    clamped.endTangents = {Point(0, 300, 0), std::nullopt};
    expectExact(clamped, CurveKind::Hermite, "clamped start -> hermite");
    Curve closed = makeCurve(CurveKind::NaturalCubic, kKnots3D, 3);
    closed.closed = true;
    const ShapeConversion hc = expectExact(closed, CurveKind::Hermite, "closed natural-cubic -> hermite");
    ASSERT_TRUE(hc.curve);
    EXPECT_TRUE(hc.curve->closed) << "a closed curve becomes a closed hermite";
    const ShapeConversion bc = expectExact(closed, CurveKind::BezierSpline, "closed natural-cubic -> bezier-spline");
    ASSERT_TRUE(bc.curve);
    EXPECT_EQ(bc.curve->points.front(), bc.curve->points.back());
}

TEST(ConvertKeepShape, CatmullRomToBezierSplineForEveryAlphaAndToHermiteForAlphaZero) {
    for (const double alpha : {0.0, 0.5, 1.0, 0.25})
        for (const bool closed : {false, true}) {
            Curve c = makeCurve(CurveKind::CatmullRom, kKnots3D, 3);
            c.alpha = alpha;
            c.closed = closed;
            const std::string what = "catmull-rom alpha " + std::to_string(alpha) + (closed ? " closed" : " open");
            const ShapeConversion b = expectExact(c, CurveKind::BezierSpline, (what + " -> bezier-spline").c_str());
            if (closed && b.curve) {
                EXPECT_EQ(b.curve->points.front(), b.curve->points.back());
            }
        }
    Curve uniform = makeCurve(CurveKind::CatmullRom, kKnots);
    uniform.alpha = 0;
    const ShapeConversion h = expectExact(uniform, CurveKind::Hermite, "uniform catmull-rom -> hermite");
    ASSERT_TRUE(h.curve);
    EXPECT_EQ(h.curve->points, uniform.points);
    EXPECT_TRUE(h.curve->tangents.empty()) << "uniform Catmull-Rom is hermite's default central differences";
    uniform.closed = true;
    const ShapeConversion hc = expectExact(uniform, CurveKind::Hermite, "closed uniform catmull-rom -> hermite");
    ASSERT_TRUE(hc.curve);
    EXPECT_TRUE(hc.curve->closed);
}

TEST(ConvertKeepShape, HermiteAndBezierToTheFamilies) {
    Curve h = makeCurve(CurveKind::Hermite, kKnots);
    h.tangents = {std::nullopt, Point(40, -20, 0), std::nullopt, std::nullopt, Point(0, 90, 0)};
    expectExact(h, CurveKind::BezierSpline, "hermite -> bezier-spline");
    expectExact(h, CurveKind::BSpline, "hermite -> bspline");
    Curve b = makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(100, 200, 0), Point(300, 250, 0), Point(400, 0, 0), Point(500, 90, 0)});
    const ShapeConversion r = expectExact(b, CurveKind::BSpline, "bezier -> bspline");
    ASSERT_TRUE(r.curve);
    EXPECT_EQ(r.curve->degree, 4) << "one segment of the Bezier's degree";
    EXPECT_EQ(r.curve->points, b.points);
    EXPECT_TRUE(r.curve->knots.empty()) << "the default knots of 5 points of degree 4 are the Bezier knots";
    for (int k = 0; k <= 100; ++k)
        EXPECT_LT(dist(coxDeBoorSum({0, 0, 0, 0, 0, 1, 1, 1, 1, 1}, 4, b.points, k / 100.0),
                       splinelab::test::bernsteinSumLD(b.points, k / 100.0)),
                  1e-12 * sizeOf(b));
    const Curve parabola = makeCurve(CurveKind::Parabola, {Point(40, 10, 0), Point(-20, 80, 0), Point(100, -30, 0)});
    const ShapeConversion p = expectExact(parabola, CurveKind::BSpline, "parabola -> bspline");
    ASSERT_TRUE(p.curve);
    EXPECT_EQ(p.curve->knots, (std::vector<double>{-20, -20, -20, 100, 100, 100})) << "t = x is kept";
    EXPECT_LT(dist(curveEval(*p.curve, 40), Point(40, 10, 0)), 1e-12 * sizeOf(parabola));
}

TEST(ConvertKeepShape, ChainsThatAreNaturalOrCatmullRomBecomeThem) {
    for (const bool closed : {false, true}) {
        Curve n = makeCurve(CurveKind::NaturalCubic, kKnots);
        n.closed = closed;
        const ShapeConversion chain = expectExact(n, CurveKind::BezierSpline, "natural-cubic -> bezier-spline");
        ASSERT_TRUE(chain.curve);
        const ShapeConversion back = expectExact(*chain.curve, CurveKind::NaturalCubic, "its chain -> natural-cubic");
        ASSERT_TRUE(back.curve);
        EXPECT_EQ(back.curve->closed, closed);
        EXPECT_EQ(back.curve->points.size(), kKnots.size());
        EXPECT_FALSE(back.curve->endTangents[0] || back.curve->endTangents[1]) << "natural ends are found natural";
    }
    Curve cr = makeCurve(CurveKind::CatmullRom, kKnots3D, 3);
    const ShapeConversion chain = expectExact(cr, CurveKind::BezierSpline, "centripetal -> bezier-spline");
    ASSERT_TRUE(chain.curve);
    const ShapeConversion back = expectExact(*chain.curve, CurveKind::CatmullRom, "its chain -> catmull-rom");
    ASSERT_TRUE(back.curve);
    EXPECT_EQ(back.curve->alpha, 0.5);
    // A clamped cubic spline: a bspline with single interior knots is C2, so it is a natural-cubic with end tangents.
    const ShapeConversion c2 = expectExact(bspline(kChain, 3, {0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7}), CurveKind::NaturalCubic,
                                           "uniform C2 bspline -> natural-cubic");
    ASSERT_TRUE(c2.curve);
    EXPECT_TRUE(c2.curve->endTangents[0] && c2.curve->endTangents[1]);
}

TEST(ConvertKeepShape, ClosedC2CurvesBecomeThePeriodicBSpline) {
    Curve natural = makeCurve(CurveKind::NaturalCubic, kKnots3D, 3);
    natural.closed = true;
    const ShapeConversion b = expectExact(natural, CurveKind::BSpline, "closed natural-cubic -> bspline");
    ASSERT_TRUE(b.curve);
    EXPECT_TRUE(b.curve->closed) << "the closed form of the target holds it";
    EXPECT_EQ(b.curve->degree, 3);
    EXPECT_EQ(b.curve->points.size(), kKnots3D.size());
    // The periodic uniform B-spline through the knots: C(j) = (P_j + 4 P_(j+1) + P_(j+2)) / 6 = knot j, by its
    // definition (the uniform cubic basis at a knot is 1/6, 4/6, 1/6).
    const size_t m = kKnots3D.size();
    for (size_t j = 0; j < m; ++j) {
        const std::vector<Point>& P = b.curve->points;
        const Point atKnot = (P[(j + m - 1) % m] + 4.0 * P[j] + P[(j + 1) % m]) / 6.0;
        EXPECT_LT(dist(atKnot, kKnots3D[(j + m - 1) % m]), 1e-12 * sizeOf(natural)) << j;
    }
    // And back: the same knots, closed.
    const ShapeConversion back = expectExact(*b.curve, CurveKind::NaturalCubic, "periodic bspline -> natural-cubic");
    ASSERT_TRUE(back.curve);
    EXPECT_TRUE(back.curve->closed);
    // A closed chain that is not C2 stays an open bspline whose last point is its first.
    Curve hermite = makeCurve(CurveKind::Hermite, kKnots);
    hermite.closed = true;
    const ShapeConversion open = expectExact(hermite, CurveKind::BSpline, "closed hermite -> bspline");
    ASSERT_TRUE(open.curve);
    EXPECT_FALSE(open.curve->closed);
    EXPECT_EQ(open.curve->points.front(), open.curve->points.back());
}

// The refusals the issue names, and that nothing was approximated: each says why, in one line.
TEST(ConvertKeepShape, RefusesWhereTheTargetCannotHoldTheShapeAndSaysWhy) {
    struct Case {
        Curve curve;
        CurveKind target;
        std::string reason;
    };
    Curve nurbs = bspline({Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0)}, 2);
    nurbs.weights = {1, std::sqrt(0.5), 1};
    Curve centripetal = makeCurve(CurveKind::CatmullRom, kKnots);
    Curve kinked = makeCurve(CurveKind::BezierSpline, kChain);
    kinked.points[4] += Point(0, 30, 0);
    Curve closedKinked = makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(10, 0, 0), Point(10, 10, 0), Point(0, 10, 0),
                                                             Point(-5, 5, 0), Point(-5, 0, 0), Point(0, 0, 0)});
    std::vector<Point> zigzag;
    for (int i = 0; i < 30; ++i) zigzag.push_back(Point(i, (i * i) % 7, 0));
    const Curve degree29 = makeCurve(CurveKind::Bezier, zigzag);
    const Case cases[] = {
        {nurbs, CurveKind::BezierSpline,
         "cannot keep the shape as a bezier-spline: a rational bspline (NURBS: weights that differ) is not a polynomial curve, "
         "and the target's pieces are polynomials"},
        {nurbs, CurveKind::Hermite, "cannot keep the shape as a hermite curve: a rational bspline (NURBS"},
        {nurbs, CurveKind::Bezier, "cannot keep the shape as a bezier: a rational bspline (NURBS"},
        {centripetal, CurveKind::Hermite,
         "cannot keep the shape as a hermite curve: a catmull-rom with alpha > 0 has a derivative in t that jumps at its knots, "
         "which one gradient per knot cannot hold (alpha 0 converts exactly)"},
        {makeCurve(CurveKind::BezierSpline, kChain), CurveKind::Bezier,
         "cannot keep the shape as a bezier: a bezier is one polynomial piece, and this bezier-spline has 3 pieces"},
        {makeCurve(CurveKind::NaturalCubic, kKnots), CurveKind::Polynomial,
         "cannot keep the shape as a polynomial: a polynomial is one polynomial piece, and this natural-cubic has 4 pieces"},
        {bspline(kChain, 5), CurveKind::BezierSpline,
         "cannot keep the shape as a bezier-spline: this bspline has a piece of degree 5, which cubic patches cannot hold"},
        {kinked, CurveKind::Hermite,
         "cannot keep the shape as a hermite curve: this bezier-spline's derivative jumps at a joint, which one gradient per knot "
         "cannot hold"},
        {kinked, CurveKind::NaturalCubic,
         "cannot keep the shape as a natural-cubic: this bezier-spline is not C2 at every joint with unit steps in t, as a "
         "natural-cubic is"},
        {closedKinked, CurveKind::CatmullRom,
         "cannot keep the shape as a catmull-rom: this bezier-spline's handles are not a uniform, centripetal or chordal "
         "Catmull-Rom's through its joints"},
        {makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 2, 0), Point(3, 2, 0), Point(4, 0, 0)}), CurveKind::Quadratic,
         "cannot keep the shape as a quadratic: a quadratic is of degree 2, and this bezier is of degree 3"},
        {makeCurve(CurveKind::Hermite, kKnots3D, 3), CurveKind::Parabola, "cannot keep the shape as a parabola: "},
        {degree29, CurveKind::BSpline, "cannot keep the shape as a bspline: this bezier is of degree 29, above a bspline's highest (20)"},
        {makeCurve(CurveKind::Bezier, {Point(0, 0, 0)}), CurveKind::Hermite, "the curve is not valid: "},
    };
    for (const Case& k : cases) {
        const ShapeConversion r = convertKeepingShape(k.curve, k.target);
        EXPECT_FALSE(r.curve) << kindName(k.curve.kind) << " -> " << kindName(k.target);
        EXPECT_EQ(r.reason.substr(0, k.reason.size()), k.reason) << r.reason;
        EXPECT_EQ(r.reason.find('\n'), std::string::npos);
        EXPECT_FALSE(convertKeepShape(k.curve, k.target)) << "the same answer without the reason";
    }
}

// Every pair of kinds on a set of curves: what converts is exact, what does not says why; and the pairs the issue
// lists are among those that convert.
TEST(ConvertKeepShape, EveryPairThatAnswersIsExact) {
    Curve nc = makeCurve(CurveKind::NaturalCubic, kKnots);
    nc.endTangents = {std::nullopt, Point(10, 10, 0)};
    Curve crClosed = makeCurve(CurveKind::CatmullRom, kKnots3D, 3);
    crClosed.closed = true;
    Curve hClosed = makeCurve(CurveKind::Hermite, kKnots);
    hClosed.closed = true;
    Curve nurbs = bspline({Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0)}, 2);
    nurbs.weights = {1, std::sqrt(0.5), 1};
    const std::vector<Curve> curves = {
        makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(100, 200, 0), Point(300, 250, 0), Point(400, 0, 0), Point(500, 90, 0)}),
        makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(100, 200, 0), Point(300, 250, 0)}),
        makeCurve(CurveKind::BezierSpline, kChain),
        makeCurve(CurveKind::Hermite, kKnots),
        hClosed,
        makeCurve(CurveKind::Quadratic, {Point(0, 0, 5), Point(150, 200, -20), Point(300, 50, 30)}, 3),
        makeCurve(CurveKind::Parabola, {Point(40, 10, 0), Point(-20, 80, 0), Point(100, -30, 0)}),
        makeCurve(CurveKind::Polynomial, {Point(0, 0, 0), Point(80, 120, 0), Point(160, -40, 0), Point(240, 90, 0)}),
        bspline(kChain, 3, {0, 0, 0, 0, 1, 1.5, 3, 3.5, 3.5, 4, 5, 5, 5, 5}),
        bspline(kChain, 2),
        nurbs,
        nc,
        crClosed,
        makeCurve(CurveKind::CatmullRom, kKnots),
    };
    int converted = 0, refused = 0;
    for (const Curve& c : curves)
        for (const CurveKind target : kAllKinds) {
            const ShapeConversion r = convertKeepingShape(c, target);
            const std::string what = std::string(kindName(c.kind)) + " -> " + std::string(kindName(target));
            if (!r.curve) {
                ++refused;
                EXPECT_EQ(r.reason.rfind("cannot keep the shape as ", 0), 0u) << what << ": " << r.reason;
                continue;
            }
            ++converted;
            EXPECT_TRUE(r.reason.empty());
            EXPECT_EQ(r.curve->kind, target);
            EXPECT_FALSE(curveProblem(*r.curve)) << what;
            EXPECT_EQ(r.curve->dim, c.dim) << what;
            EXPECT_LT(shapeError(c, *r.curve), 1e-12) << what;
        }
    EXPECT_GE(converted, 50);
    EXPECT_GE(refused, 20);
}

}  // namespace
