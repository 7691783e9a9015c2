// The spline families in the editor: a NURBS weight typed or Alt-dragged, the per-kind parameters (catmull-rom's
// alpha, a bspline's degree, a natural cubic's ends, closing), each one undo step, against what the mathematics fixes.
#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <limits>

#include <glm/geometric.hpp>

#include "curves/bspline.hpp"
#include "editor/edits/curve_params.hpp"
#include "editor/edits/edits.hpp"
#include "editor/tools/gestures.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::px;
using test::stateWith;

Curve cubicBSpline() {
    Curve c = makeCurve(CurveKind::BSpline, {{100, 100, 0}, {200, 400, 0}, {300, 450, 0}, {400, 150, 0},
                                             {500, 100, 0}, {600, 400, 0}, {700, 300, 0}});
    c.degree = 3;
    return c;
}

// C(t) = sum N_i,p(t) w_i P_i / sum N_i,p(t) w_i over the clamped uniform knots, summed here term by term.
Point rationalSum(const Curve& c, double t) {
    const std::vector<double> u = clampedUniformKnots(c.points.size(), c.degree);
    Point num(0.0);
    double den = 0;
    for (size_t i = 0; i < c.points.size(); ++i) {
        const double w = c.weights.empty() ? 1.0 : c.weights[i];
        const double n = coxDeBoor(u, i, c.degree, t);
        num += n * w * c.points[i];
        den += n * w;
    }
    return num / den;
}

double dist(const Point& a, const Point& b) { return glm::length(a - b); }

// ---------------------------------------------------------------------------------------------------------
// Weights

TEST(EditorWeights, ATypedWeightPullsTheCurveTowardItsPoint) {
    EditorState s = stateWith({cubicBSpline()});
    const double t = 1.5;  // inside P3's support [u3, u7] = [0, 4]: N_3,3(1.5) > 0
    const Point before = curveEval(s.doc.curves[0], t);
    ASSERT_TRUE(setWeight(s, 0, 3, 4.0));
    const Curve& c = s.doc.curves[0];
    ASSERT_EQ(c.weights.size(), 7u);  // the curve gained weights, the others 1
    for (size_t i = 0; i < 7; ++i) EXPECT_EQ(c.weights[i], i == 3 ? 4.0 : 1.0);
    const Point after = curveEval(c, t);
    EXPECT_LT(dist(after, c.points[3]), dist(before, c.points[3]));
    for (double tt : {0.25, 1.5, 2.0, 3.75}) EXPECT_LT(dist(curveEval(c, tt), rationalSum(c, tt)), 1e-9) << tt;
    EXPECT_EQ(s.history.undoLabel(), "set a weight");
    ASSERT_TRUE(undo(s));
    EXPECT_TRUE(s.doc.curves[0].weights.empty());
    EXPECT_FALSE(s.history.canUndo());
}

TEST(EditorWeights, WeightsThatAreNotFinitePositiveNumbersAreRefused) {
    EditorState s = stateWith({cubicBSpline(), makeCurve(CurveKind::Bezier, {{0, 0, 0}, {100, 100, 0}})});
    const Document before = s.doc;
    for (double w : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        EXPECT_FALSE(setWeight(s, 0, 2, w)) << w;
        EXPECT_TRUE(s.status.error);
        EXPECT_NE(s.status.text.find("finite number > 0"), std::string::npos) << s.status.text;
    }
    EXPECT_FALSE(setWeight(s, 1, 0, 2.0));  // a bezier has no weights
    EXPECT_NE(s.status.text.find("only bspline"), std::string::npos);
    EXPECT_EQ(s.doc.curves, before.curves);
    EXPECT_FALSE(s.history.canUndo());
    EXPECT_FALSE(setWeight(s, 0, 2, 1.0));  // 1 on a curve without weights: nothing to do
}

TEST(EditorWeights, EveryWeightBackToOneIsTheNonRationalCurveAgain) {
    EditorState s = stateWith({cubicBSpline()});
    ASSERT_TRUE(setWeight(s, 0, 1, 0.5));
    ASSERT_TRUE(setWeight(s, 0, 1, 1.0));
    EXPECT_TRUE(s.doc.curves[0].weights.empty());
    EXPECT_EQ(s.doc.curves[0], cubicBSpline());
}

TEST(EditorWeights, AltDragScalesTheWeightByEPerStepAndIsOneUndoStep) {
    EditorState s = stateWith({cubicBSpline()});
    const glm::dvec2 p3 = px(400, 150);
    pointerDown(s, p3, Modifiers{false, false, true});
    ASSERT_TRUE(std::get_if<WeightDrag>(&s.gesture));
    pointerMove(s, p3 + glm::dvec2(7, -kWeightDragPixelsPerE), {});  // up one step (sideways ignored)
    EXPECT_NEAR(s.doc.curves[0].weights[3], std::exp(1.0), 1e-12);
    pointerMove(s, p3 + glm::dvec2(0, 2 * kWeightDragPixelsPerE), {});  // down two steps from the press
    EXPECT_NEAR(s.doc.curves[0].weights[3], std::exp(-2.0), 1e-12);
    pointerMove(s, p3 + glm::dvec2(0, -0.5 * kWeightDragPixelsPerE), {});
    pointerUp(s);
    const Curve& c = s.doc.curves[0];
    EXPECT_NEAR(c.weights[3], std::exp(0.5), 1e-12);
    EXPECT_EQ(c.points, cubicBSpline().points);  // the point itself did not move
    for (size_t i = 0; i < 7; ++i) EXPECT_EQ(c.weights[i], i == 3 ? c.weights[3] : 1.0) << i;
    EXPECT_EQ(s.history.undoLabel(), "drag a weight");
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0], cubicBSpline());
    EXPECT_FALSE(s.history.canUndo());  // the whole drag was one step
}

TEST(EditorWeights, EscapePutsTheWeightBackAndAClickRecordsNothing) {
    EditorState s = stateWith({cubicBSpline()});
    ASSERT_TRUE(setWeight(s, 0, 3, 2.0));
    const Curve weighted = s.doc.curves[0];
    pointerDown(s, px(400, 150), Modifiers{false, false, true});
    pointerMove(s, px(400, 150) + glm::dvec2(0, -50), {});
    EXPECT_GT(s.doc.curves[0].weights[3], 2.0);
    cancelDrag(s);
    EXPECT_EQ(s.doc.curves[0], weighted);
    pointerDown(s, px(400, 150), Modifiers{false, false, true});
    pointerUp(s);
    EXPECT_EQ(s.doc.curves[0], weighted);
    EXPECT_EQ(s.history.undoLabel(), "set a weight");
}

// ---------------------------------------------------------------------------------------------------------
// Catmull-rom's alpha

Curve catmullRom() { return makeCurve(CurveKind::CatmullRom, {{100, 100, 0}, {300, 400, 0}, {320, 400, 0}, {600, 100, 0}}); }

TEST(EditorCurveParams, TheAlphaButtonsSetExactlyZeroHalfAndOne) {
    ASSERT_EQ(std::size(kNamedAlphas), 3u);
    EXPECT_EQ(kNamedAlphas[0].name, "uniform");
    EXPECT_EQ(kNamedAlphas[1].name, "centripetal");
    EXPECT_EQ(kNamedAlphas[2].name, "chordal");
    EditorState s = stateWith({catmullRom()});
    int steps = 0;
    for (int k : {0, 2, 1}) {  // from the default 0.5: uniform, chordal, back to centripetal
        ASSERT_TRUE(setCurveAlpha(s, 0, kNamedAlphas[k].alpha));
        ++steps;
        EXPECT_EQ(s.doc.curves[0].alpha, k == 0 ? 0.0 : k == 1 ? 0.5 : 1.0);
        EXPECT_EQ(alphaName(s.doc.curves[0].alpha), kNamedAlphas[k].name);
    }
    for (int i = 0; i < steps; ++i) ASSERT_TRUE(undo(s));
    EXPECT_FALSE(s.history.canUndo());
    EXPECT_EQ(s.doc.curves[0].alpha, 0.5);
    // Uniform is the hermite curve with central differences through the same knots (the identity).
    ASSERT_TRUE(setCurveAlpha(s, 0, 0.0));
    const Curve hermite = makeCurve(CurveKind::Hermite, catmullRom().points);
    for (double t = 0; t <= 3; t += 0.125) EXPECT_LT(dist(curveEval(s.doc.curves[0], t), curveEval(hermite, t)), 1e-9) << t;
}

TEST(EditorCurveParams, AlphaOutsideZeroToOneIsRefused) {
    EditorState s = stateWith({catmullRom()});
    for (double a : {-0.1, 1.5, std::nan("")}) {
        EXPECT_FALSE(setCurveAlpha(s, 0, a));
        EXPECT_TRUE(s.status.error);
        EXPECT_NE(s.status.text.find("[0, 1]"), std::string::npos);
    }
    EXPECT_EQ(s.doc.curves[0].alpha, 0.5);
    EXPECT_FALSE(s.history.canUndo());
}

TEST(EditorCurveParams, TheSliderPreviewsLiveAndItsReleaseIsOneStep) {
    EditorState s = stateWith({catmullRom()});
    ASSERT_TRUE(previewCurveAlpha(s, 0, 0.2));
    ASSERT_TRUE(previewCurveAlpha(s, 0, 0.3));
    EXPECT_EQ(s.doc.curves[0].alpha, 0.3);
    EXPECT_FALSE(s.history.canUndo());
    // The release, as the panel does it: the old value back, then one edit to the new one.
    ASSERT_TRUE(previewCurveAlpha(s, 0, 0.5));
    ASSERT_TRUE(setCurveAlpha(s, 0, 0.3));
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0].alpha, 0.5);
    EXPECT_FALSE(s.history.canUndo());
}

// ---------------------------------------------------------------------------------------------------------
// A bspline's degree, closing

TEST(EditorCurveParams, TheDegreeStaysValidAgainstThePointCount) {
    Curve five = cubicBSpline();
    five.points.resize(5);
    five.knots = {0, 0, 0, 0, 0.25, 1, 1, 1, 1};  // explicit: m + p + 1 = 9
    EditorState s = stateWith({five});
    EXPECT_EQ(maxDegreeFor(five), 4);
    ASSERT_TRUE(setCurveDegree(s, 0, 4));  // a single Bezier piece
    EXPECT_EQ(s.doc.curves[0].degree, 4);
    EXPECT_TRUE(s.doc.curves[0].knots.empty());  // 10 knots would be needed: the clamped default
    EXPECT_NE(s.status.text.find("clamped uniform"), std::string::npos);
    EXPECT_FALSE(curveProblem(s.doc.curves[0]));
    for (int p : {5, 0, -1}) {
        EXPECT_FALSE(setCurveDegree(s, 0, p)) << p;
        EXPECT_TRUE(s.status.error);
        EXPECT_NE(s.status.text.find("1 to 4"), std::string::npos) << s.status.text;
    }
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0], five);
    Curve many = cubicBSpline();
    many.points.assign(30, Point(1.0, 2.0, 0.0));
    EXPECT_EQ(maxDegreeFor(many), kMaxBSplineDegree);
    Curve two = cubicBSpline();
    two.points.resize(2);
    EXPECT_EQ(maxDegreeFor(two), 1);
}

TEST(EditorCurveParams, ClosingAFamilyCurveIsOneStepAndDropsWhatAClosedOneCannotHave) {
    Curve b = cubicBSpline();
    b.knots = clampedUniformKnots(7, 3);
    Curve n = makeCurve(CurveKind::NaturalCubic, {{100, 100, 0}, {300, 400, 0}, {500, 100, 0}});
    n.endTangents[0] = Point(10.0, 0.0, 0.0);
    Curve short2 = makeCurve(CurveKind::CatmullRom, {{100, 100, 0}, {300, 400, 0}});
    EditorState s = stateWith({b, n, short2});
    ASSERT_TRUE(setCurveClosed(s, 0, true));
    EXPECT_TRUE(s.doc.curves[0].closed);
    EXPECT_TRUE(s.doc.curves[0].knots.empty());  // the periodic uniform knots
    // The periodic curve: C(0) = C(m), and P(i mod m) is used (the closing span's Bezier piece starts at C(m - 1)).
    EXPECT_EQ(curveDomain(s.doc.curves[0]).t1, 7.0);
    EXPECT_LT(dist(curveEval(s.doc.curves[0], 0), curveEval(s.doc.curves[0], 7)), 1e-9);
    ASSERT_TRUE(setCurveClosed(s, 1, true));
    EXPECT_FALSE(s.doc.curves[1].endTangents[0]);
    EXPECT_FALSE(setCurveClosed(s, 2, true));
    EXPECT_TRUE(s.status.error);
    EXPECT_NE(s.status.text.find("at least 3"), std::string::npos) << s.status.text;
    ASSERT_TRUE(undo(s));
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0], b);
    EXPECT_EQ(s.doc.curves[1], n);
    EXPECT_FALSE(s.history.canUndo());
}

// ---------------------------------------------------------------------------------------------------------
// A natural cubic's ends

Curve naturalCubic() {
    return makeCurve(CurveKind::NaturalCubic, {{100, 100, 0}, {250, 400, 0}, {450, 300, 0}, {700, 500, 0}});
}

Point secondDerivative(const Curve& c, double t, double h = 1e-4) {  // one-sided, into the domain
    const Domain d = curveDomain(c);
    const double s = t + h <= d.t1 ? h : -h;
    return (curveDeriv(c, t + s) - curveDeriv(c, t)) / s;
}

TEST(EditorCurveParams, AClampedEndHasTheTypedDerivativeAndANaturalOneNoCurvature) {
    EditorState s = stateWith({naturalCubic()});
    ASSERT_TRUE(setEndTangent(s, 0, 0, Point(0.0, 600.0, 0.0)));
    EXPECT_LT(dist(curveDeriv(s.doc.curves[0], 0), Point(0.0, 600.0, 0.0)), 1e-9);
    EXPECT_GT(glm::length(secondDerivative(s.doc.curves[0], 0)), 1.0);  // no longer natural there
    EXPECT_LT(glm::length(secondDerivative(s.doc.curves[0], 3)), 0.1);  // the other end still is
    ASSERT_TRUE(setEndTangent(s, 0, 0, std::nullopt));
    EXPECT_LT(glm::length(secondDerivative(s.doc.curves[0], 0)), 0.1);
    EXPECT_EQ(s.doc.curves[0], naturalCubic());
    EXPECT_FALSE(setEndTangent(s, 0, 1, Point(std::nan(""), 0.0, 0.0)));
    EXPECT_TRUE(s.status.error);
    ASSERT_TRUE(undo(s));
    ASSERT_TRUE(undo(s));
    EXPECT_FALSE(s.history.canUndo());
}

TEST(EditorCurveParams, ClampingAtThePresentSlopeKeepsTheShape) {
    // The natural spline's own end derivative, imposed as a clamped end, gives the same spline (the system's
    // solution is unique), so the switch does not make the curve jump.
    EditorState s = stateWith({naturalCubic()});
    const Curve natural = s.doc.curves[0];
    ASSERT_TRUE(setEndTangent(s, 0, 1, presentEndDerivative(natural, 1)));
    for (double t = 0; t <= 3; t += 0.1) EXPECT_LT(dist(curveEval(s.doc.curves[0], t), curveEval(natural, t)), 1e-9) << t;
    Curve closed = naturalCubic();
    closed.closed = true;
    EditorState c = stateWith({closed});
    EXPECT_FALSE(setEndTangent(c, 0, 0, Point(1.0, 0.0, 0.0)));
    EXPECT_NE(c.status.text.find("no ends"), std::string::npos);
}

}  // namespace
}  // namespace splinelab
