// Numerically hard curves get a defined, finite result or a clear refusal: never a NaN or an infinity.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/common.hpp>

#include "curves/bezier.hpp"
#include "curves/curve.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;
using splinelab::test::makeCurve;

namespace {

bool finite(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Everything a renderer or an exporter takes from a curve is finite. (Flattened as a screen does: clipped to the
// points' box, so a wildly oscillating reinterpretation costs what is visible, not what is mathematically there.)
void expectAllFinite(const Curve& c, double tol, const char* what) {
    ASSERT_FALSE(curveProblem(c).has_value()) << what << ": " << *curveProblem(c);
    Box2 box{{c.points[0].x, c.points[0].y}, {c.points[0].x, c.points[0].y}};
    for (const Point& p : c.points) {
        box.min = glm::min(box.min, glm::dvec2(p.x, p.y));
        box.max = glm::max(box.max, glm::dvec2(p.x, p.y));
    }
    auto flatten = [&](const Curve& k) { return flattenCurveMapped(k, tol, AxisMap{}, box); };
    for (const FlatVertex& v : flatten(c)) {
        ASSERT_TRUE(finite(v.p)) << what;
        ASSERT_TRUE(std::isfinite(v.t)) << what;
    }
    for (const FlatVertex& v : sampleCurve(c, 101)) ASSERT_TRUE(finite(v.p)) << what;
    for (const BezierPiece& p : curveBezierPieces(c))
        for (const Point& q : p.ctrl) ASSERT_TRUE(finite(q)) << what;
    for (CurveKind k : kAllKinds) {
        if (auto r = convertKeepShape(c, k)) {
            for (const Point& q : r->points) ASSERT_TRUE(finite(q)) << what << " -> " << kindName(k);
        }
        const Curve r = reinterpretKeepPoints(c, k);
        if (!curveProblem(r)) {
            for (const FlatVertex& v : flatten(r)) ASSERT_TRUE(finite(v.p)) << what << " as " << kindName(k);
        }
    }
}

}  // namespace

TEST(Robustness, CoincidentKnotsAndZeroGradients) {
    expectAllFinite(makeCurve(CurveKind::Hermite, {Point(5, 5, 0), Point(5, 5, 0), Point(5, 5, 0)}), 0.25, "coincident hermite");
    Curve h = makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(100, 0, 0), Point(100, 100, 0)});
    h.tangents = {Point(0.0), Point(0.0), Point(0.0)};
    expectAllFinite(h, 0.25, "zero gradients");
    // Zero gradients make straight patches between knots: the patch is the chord.
    EXPECT_LT(dist(curveEval(h, 0.5), Point(50, 0, 0)), 1e-12);
    expectAllFinite(makeCurve(CurveKind::Polynomial, {Point(1, 1, 0), Point(1, 1, 0)}), 0.25, "coincident polynomial");
    expectAllFinite(makeCurve(CurveKind::Quadratic, {Point(1, 1, 0), Point(1, 1, 0), Point(1, 1, 0)}), 0.25, "point quadratic");
}

TEST(Robustness, TheSplineFamiliesOnCoincidentPoints) {
    const std::vector<Point> same{Point(5, 5, 0), Point(5, 5, 0), Point(5, 5, 0), Point(5, 5, 0)};
    for (CurveKind k : {CurveKind::BSpline, CurveKind::NaturalCubic, CurveKind::CatmullRom})
        for (int closed = 0; closed < 2; ++closed) {
            Curve c = makeCurve(k, same);
            c.closed = closed;
            expectAllFinite(c, 0.25, "coincident family curve");
            c.alpha = 1.0;
            if (k == CurveKind::CatmullRom) expectAllFinite(c, 0.25, "coincident chordal");
        }
    Curve nurbs = makeCurve(CurveKind::BSpline, same);
    nurbs.weights = {1e-300, 1, 1e300, 1};
    expectAllFinite(nurbs, 0.25, "extreme weights");
}

TEST(Robustness, CollinearControlPoints) {
    expectAllFinite(makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(10, 10, 0), Point(-5, -5, 0), Point(20, 20, 0)}), 0.25,
                    "collinear");
}

TEST(Robustness, CoordinatesNearTenToTheSevenAndTenToTheMinusSeven) {
    expectAllFinite(makeCurve(CurveKind::Bezier, {Point(1e7, 1e7, 0), Point(1e7 + 3, 1e7 + 9, 0), Point(1e7 + 7, 1e7 - 4, 0),
                                             Point(1e7 + 10, 1e7, 0)}),
                    0.25, "near 1e7");
    expectAllFinite(makeCurve(CurveKind::Hermite, {Point(1e-7, 0, 0), Point(2e-7, 3e-7, 0), Point(4e-7, 1e-7, 0)}), 1e-9,
                    "near 1e-7");
    const Curve tiny = makeCurve(CurveKind::Parabola, {Point(1e-7, 1e-7, 0), Point(2e-7, 3e-7, 0), Point(4e-7, 1e-7, 0)});
    expectAllFinite(tiny, 1e-10, "tiny parabola");
    EXPECT_LT(std::abs(curveEval(tiny, 2e-7).y - 3e-7), 1e-20);
}

TEST(Robustness, BezierOfDegreeSixty) {
    std::vector<Point> P;
    for (int i = 0; i <= 60; ++i) P.push_back(Point(i * 10.0, std::sin(i) * 300, std::cos(i) * 100));
    const Curve c = makeCurve(CurveKind::Bezier, P, 3);
    expectAllFinite(c, 0.25, "degree 60");
    for (double mu : {0.1, 0.5, 0.9}) EXPECT_LT(dist(curveEval(c, mu), splinelab::test::bernsteinSumLD(P, mu)), 1e-9);
    double sum = 0;
    for (double w : bernsteinWeights(60, 0.37)) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-13);
    EXPECT_NEAR(bernsteinWeight(2000, 1000, 0.5), std::exp(std::lgamma(2001.0) - 2 * std::lgamma(1001.0) - 2000 * std::log(2.0)),
                1e-15);
}

TEST(Robustness, PolynomialThroughFortyKnotsOscillatesAndStaysOnTheCurve) {
    std::mt19937 rng(40);
    std::uniform_real_distribution<double> u(0, 500);
    std::vector<Point> K;
    for (int i = 0; i < 40; ++i) K.push_back(Point(i * 20.0, u(rng), 0));
    const Curve c = makeCurve(CurveKind::Polynomial, K);
    expectAllFinite(c, 0.25, "40 knots");
    for (int i = 0; i < 40; ++i) EXPECT_EQ(curveEval(c, i / 39.0), K[static_cast<size_t>(i)]);
    // The oscillation is the mathematics: between the first knots the interpolant leaves the knots' range by
    // orders of magnitude. Exported whole, at a tolerance of a millionth of its height:
    double height = 0;
    for (int k = 0; k <= 4000; ++k) height = std::max(height, std::abs(curveEval(c, k / 4000.0).y));
    EXPECT_GT(height, 1e5);
    auto deviation = [&](const std::vector<FlatVertex>& poly, const Box2* inside) {
        double dev = 0;
        for (size_t i = 0; i + 1 < poly.size(); ++i) {
            if (inside && !(poly[i].p.y >= inside->min.y && poly[i].p.y <= inside->max.y && poly[i + 1].p.y >= inside->min.y &&
                            poly[i + 1].p.y <= inside->max.y))
                continue;
            for (int s = 1; s < 8; ++s) {
                const double t = poly[i].t + (poly[i + 1].t - poly[i].t) * (s + 0.37) / 8.5;
                dev = std::max(dev, splinelab::test::segmentDistance(curveEval(c, t), poly[i].p, poly[i + 1].p));
            }
        }
        return dev;
    };
    const double tol = 1e-6 * height;
    const auto whole = flattenCurve(c, tol);
    for (const FlatVertex& v : whole) EXPECT_LT(dist(v.p, curveEval(c, v.t)), 1e-9 * height);
    EXPECT_LE(deviation(whole, nullptr), tol * 1.01);
    // On a screen showing the knots, the visible part within 0.25 (what leaves the screen is not refined).
    const Box2 screen{{0, 0}, {780, 500}};
    const auto visible = flattenCurveMapped(c, 0.25, AxisMap{}, screen);
    EXPECT_LE(deviation(visible, &screen), 0.25 * 1.01);
    EXPECT_LT(visible.size(), 200000u);
}

TEST(Robustness, PolynomialKnotLimitIsAClearRefusal) {
    std::vector<Point> K(kMaxPolynomialKnots + 1, Point(0.0));
    for (size_t i = 0; i < K.size(); ++i) K[i].x = static_cast<double>(i);
    const auto problem = curveProblem(makeCurve(CurveKind::Polynomial, K));
    ASSERT_TRUE(problem.has_value());
    EXPECT_NE(problem->find("more than 64 knots"), std::string::npos) << *problem;
}

TEST(Robustness, ParabolaWithNearlyEqualX) {
    const Curve c = makeCurve(CurveKind::Parabola, {Point(1, 0, 0), Point(1 + 1e-12, 1, 0), Point(2, 0, 0)});
    if (auto problem = curveProblem(c)) {
        SUCCEED() << *problem;
    } else {
        expectAllFinite(c, 0.25, "nearly equal x");
        EXPECT_NEAR(curveEval(c, 1 + 1e-12).y, 1.0, 1e-3);
    }
    const Curve worse = makeCurve(CurveKind::Parabola, {Point(1, 0, 0), Point(std::nextafter(1.0, 2.0), 1e300, 0), Point(2, 0, 0)});
    EXPECT_TRUE(curveProblem(worse).has_value());
}

TEST(Robustness, ThreeDimensionalCurveInAPlaneStaysInThePlane) {
    // The plane x + y + z = 10.
    auto onPlane = [](double a, double b) { return Point(a, b, 10 - a - b); };
    const Curve c = makeCurve(CurveKind::Hermite, {onPlane(0, 0), onPlane(3, 1), onPlane(5, 5), onPlane(1, 7)}, 3);
    expectAllFinite(c, 0.01, "plane");
    for (const FlatVertex& v : flattenCurve(c, 0.01)) EXPECT_NEAR(v.p.x + v.p.y + v.p.z, 10.0, 1e-12);
}
