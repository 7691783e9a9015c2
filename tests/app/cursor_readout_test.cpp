// The readout of the curve under the cursor, against the closed forms of a scaled parabola (X = 400 + 200 x,
// Y = 100 + 200 x^2 for x in [-1, 1]): curvature scales by 1/200, arc length by 200.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "editor/edits/edits.hpp"
#include "editor/readouts/cursor_readout.hpp"
#include "editor/tools/gestures.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::px;
using test::stateWith;

double parabolaLength(double u) { return u / 2 * std::sqrt(1 + 4 * u * u) + std::asinh(2 * u) / 4; }

TEST(CursorReadout, TheCurveUnderTheCursorAndItsFacts) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(200, 300, 0), Point(400, -100, 0), Point(600, 300, 0)});
    EditorState s = stateWith({c});
    EXPECT_FALSE(cursorReadout(s)) << "no cursor yet";
    const double x = 0.3, t = (x + 1) / 2;
    s.cursorPixel = px(400 + 200 * x, 100 + 200 * x * x) + glm::dvec2(0, 0.5);  // half a pixel off the curve
    const auto r = cursorReadout(s);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->curve, 0);
    const double sx = std::sqrt(1 + 4 * x * x);
    // The pick lands within half a pixel: t within about 0.5 / 200 of the closed form's.
    EXPECT_NEAR(r->facts.t, t, 2e-3);
    const double xp = 2 * r->facts.t - 1, sp = std::sqrt(1 + 4 * xp * xp);  // the facts at the picked t exactly
    EXPECT_NEAR(r->facts.point.x, 400 + 200 * xp, 1e-9);
    EXPECT_NEAR(r->facts.point.y, 100 + 200 * xp * xp, 1e-9);
    EXPECT_NEAR(r->facts.tangent.x, 1 / sp, 1e-12);
    EXPECT_NEAR(r->facts.tangent.y, 2 * xp / sp, 1e-12);
    EXPECT_NEAR(r->facts.curvature, 2 / (sp * sp * sp) / 200, 1e-14);
    EXPECT_NEAR(r->facts.arcLength, 200 * (parabolaLength(xp) - parabolaLength(-1)), 1e-7);
    EXPECT_NEAR(r->facts.curvature, 2 / (sx * sx * sx) / 200, 1e-4);
    const std::string line = readoutText(*r, 2);
    EXPECT_EQ(line.rfind("curve 0  t 0.6", 0), 0u) << line;
    EXPECT_NE(line.find("  tangent ("), std::string::npos) << line;
    EXPECT_NE(line.find("  curvature 0.00"), std::string::npos) << line;
    // Far from every curve: nothing.
    s.cursorPixel = px(700, 550);
    EXPECT_FALSE(cursorReadout(s));
}

TEST(CursorReadout, DuringACurveDragItFollowsTheGrabbedPoint) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(200, 300, 0), Point(400, -100, 0), Point(600, 300, 0)});
    EditorState s = stateWith({c});
    const Point at = curveEval(c, 0.25);
    pointerDown(s, px(at.x, at.y), {});
    pointerMove(s, px(at.x + 30, at.y + 20), {});
    const auto r = cursorReadout(s);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->facts.point.x, at.x + 30, 1e-6);
    EXPECT_NEAR(r->facts.point.y, at.y + 20, 1e-6);
    pointerUp(s);
}

// On a long NURBS with its own knots the readout's pick (the editor's index, searching the chunks near the cursor)
// is the whole search's: the same curve and parameter.
TEST(CursorReadout, OnALongNurbsItPicksAsTheWholeSearchDoes) {
    std::vector<Point> P;
    for (int i = 0; i < 2000; ++i) P.push_back(Point(20 + i * 0.38, 300 + 150 * std::sin(i * 0.013), 0.0));
    Curve c = makeCurve(CurveKind::BSpline, P);
    c.degree = 3;
    for (int i = 0; i < 2000; ++i) c.weights.push_back(1.0 + 0.5 * std::sin(i * 0.7));
    c.knots.assign(4, 0.0);
    for (int v = 1; c.knots.size() < P.size(); ++v)
        for (int q = 0; q < (v % 4 == 0 ? 2 : 1) && c.knots.size() < P.size(); ++q) c.knots.push_back(v);
    c.knots.insert(c.knots.end(), 4, c.knots.back() + 1.0);
    ASSERT_FALSE(curveProblem(c).has_value()) << *curveProblem(c);
    EditorState s = stateWith({c});
    int hits = 0;
    for (int k = 0; k < 40; ++k) {
        const Domain d = curveDomain(c);
        const Point at = curveEval(c, d.t0 + (d.t1 - d.t0) * (k + 0.5) / 40.0);
        s.cursorPixel = s.view.worldToPixel(at) + glm::dvec2(0.5 * (k % 5), -0.75 * (k % 3));
        const auto r = cursorReadout(s);
        const auto want = pickCurve(s.doc.curves, s.view, *s.cursorPixel, s.pick.radiusPx, s.focus.selection.curve);
        ASSERT_EQ(r.has_value(), want.has_value()) << k;
        if (!r) continue;
        ++hits;
        EXPECT_EQ(r->curve, want->curve) << k;
        EXPECT_NEAR(r->facts.t, want->t, 1e-9 * d.t1) << k;
    }
    EXPECT_GT(hits, 30);
}

// A straight bezier-spline along the direction (0.6, 0.8) from A, its control points at uneven distances (the speed
// varies, the path does not turn back): the arc length from the start to any point of it is the distance from the
// curve's first point. Edits that move that first point or renumber the patches change the length at a t: a table
// kept from before would read the old curve's length there.
constexpr double kLineX = 250, kLineY = 60;
const Point kDir(0.6, 0.8, 0.0);
Point onLine(double s) { return Point(kLineX, kLineY, 0.0) + s * kDir; }
Curve straightSpline(int patches, double step = 1.5) {
    std::vector<Point> P;
    for (int k = 0; k <= 3 * patches; ++k) P.push_back(onLine(step * (k + 0.25 * std::sin(k))));
    return makeCurve(CurveKind::BezierSpline, P, "line");
}

// The readout with the cursor on the line at distance d from A: the facts, and the arc length it must show.
void expectLengthIsTheDistance(EditorState& s, double d, const std::string& when) {
    s.cursorPixel = s.view.worldToPixel(onLine(d));
    const auto r = cursorReadout(s);
    ASSERT_TRUE(r) << when;
    const Point first = s.doc.curves[static_cast<size_t>(r->curve)].points.front();
    EXPECT_LT(glm::length(glm::dvec2(r->facts.point - onLine(d))), 1.0) << when << ": the point under the cursor";
    const double want = glm::length(glm::dvec3(r->facts.point - first));
    EXPECT_NEAR(r->facts.arcLength, want, 1e-9 * want) << when;
}

TEST(CursorReadout, ArcLengthOfAStraightSplineIsTheDistanceBeforeAndAfterEdits) {
    EditorState s = stateWith({straightSpline(100)});
    const double total = 1.5 * (300 + 0.25 * std::sin(300.0));
    expectLengthIsTheDistance(s, 0.37 * total, "before");
    expectLengthIsTheDistance(s, 0.81 * total, "before, elsewhere");
    EXPECT_EQ(s.readoutLengths.builds(), 1) << "hover frames of one version share one table";

    // Drag the first joint 20 back along the line (it carries its handle): every length from the start grows by 20.
    const glm::dvec2 at = s.view.worldToPixel(s.doc.curves[0].points[0]);
    pointerDown(s, at, {});
    ASSERT_TRUE(std::get_if<PointDrag>(&s.gesture));
    pointerMove(s, at + glm::dvec2(s.view.worldToPixel(onLine(-20)) - s.view.worldToPixel(onLine(0))), {});
    pointerUp(s);
    ASSERT_NEAR(glm::length(glm::dvec3(s.doc.curves[0].points[0] - onLine(-20))), 0.0, 1e-9);
    expectLengthIsTheDistance(s, 0.37 * total, "after the drag");
    undo(s);
    expectLengthIsTheDistance(s, 0.37 * total, "after the drag's undo");

    // Insert a joint in the middle (the shape kept, the later patches renumbered), then delete one.
    ASSERT_TRUE(insertAt(s, 0, 40.5));
    expectLengthIsTheDistance(s, 0.81 * total, "after the insertion");
    s.focus.selection.points = {PointRef{0, 3 * 70, false}};
    ASSERT_TRUE(deleteSelection(s));
    expectLengthIsTheDistance(s, 0.81 * total, "after the deletion");
    expectLengthIsTheDistance(s, 0.2 * total, "after the deletion, before it");
    undo(s);
    expectLengthIsTheDistance(s, 0.81 * total, "after the deletion's undo");
    undo(s);
    expectLengthIsTheDistance(s, 0.81 * total, "after the insertion's undo");
    redo(s);
    expectLengthIsTheDistance(s, 0.81 * total, "after the insertion's redo");

    // A numeric edit of the first point, along the line: the length at the same place grows by 10.
    ASSERT_TRUE(setPoint(s, PointRef{0, 0, false}, onLine(-10)));
    expectLengthIsTheDistance(s, 0.5 * total, "after a typed point");
}

// An edit of another curve keeps the table; one that renumbers the curves keeps it for its curve's new index.
TEST(CursorReadout, TheTableIsKeptUntilAnEditReachesItsCurve) {
    const Curve other = makeCurve(CurveKind::Bezier, {Point(20, 580, 0), Point(60, 590, 0), Point(100, 580, 0)});
    EditorState s = stateWith({straightSpline(30), other});
    const double total = 1.5 * (90 + 0.25 * std::sin(90.0));
    expectLengthIsTheDistance(s, 0.5 * total, "first");
    ASSERT_EQ(s.readoutLengths.builds(), 1);
    ASSERT_TRUE(setPoint(s, PointRef{1, 1, false}, Point(60, 570, 0)));
    expectLengthIsTheDistance(s, 0.6 * total, "after an edit of the other curve");
    EXPECT_EQ(s.readoutLengths.builds(), 1);
    ASSERT_TRUE(removeCurve(s, 1));
    expectLengthIsTheDistance(s, 0.6 * total, "after the other curve was removed");
    EXPECT_EQ(s.readoutLengths.builds(), 1);
    undo(s);  // the other curve back at index 1
    expectLengthIsTheDistance(s, 0.6 * total, "after the removal's undo");
    ASSERT_TRUE(setPoint(s, PointRef{0, 0, false}, onLine(-5)));
    expectLengthIsTheDistance(s, 0.6 * total, "after an edit of this curve");
    EXPECT_GE(s.readoutLengths.builds(), 2);
}

// The NURBS circle of radius r about c (nine control points, weights 1 and sqrt(2)/2, double interior knots): the
// arc length from the start (c + (r, 0)) to the point at angle a is r a. Replacing the curve by a circle of another
// radius, and undoing it, must each show their own circle's length.
Curve nurbsCircle(Point c, double r) {
    const double w = std::sqrt(0.5);
    Curve k = makeCurve(CurveKind::BSpline, {c + Point(r, 0, 0), c + Point(r, r, 0), c + Point(0, r, 0), c + Point(-r, r, 0),
                                             c + Point(-r, 0, 0), c + Point(-r, -r, 0), c + Point(0, -r, 0),
                                             c + Point(r, -r, 0), c + Point(r, 0, 0)});
    k.degree = 2;
    k.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    k.weights = {1, w, 1, w, 1, w, 1, w, 1};
    return k;
}

void expectCircleArc(EditorState& s, Point c, double r, double angle, const std::string& when) {
    s.cursorPixel = s.view.worldToPixel(c + r * Point(std::cos(angle), std::sin(angle), 0));
    const auto r0 = cursorReadout(s);
    ASSERT_TRUE(r0) << when;
    const glm::dvec2 v(r0->facts.point - c);
    ASSERT_NEAR(glm::length(v), r, 1e-9 * r) << when << ": on the circle";
    double a = std::atan2(v.y, v.x);
    if (a < 0) a += 2 * M_PI;
    EXPECT_NEAR(r0->facts.arcLength, r * a, 1e-9 * r * a) << when << " at angle " << angle;
}

TEST(CursorReadout, ArcLengthOfANurbsCircleIsRadiusTimesAngle) {
    const Point c(400, 300, 0);
    EditorState s = stateWith({nurbsCircle(c, 150)});
    ASSERT_FALSE(curveProblem(s.doc.curves[0]).has_value()) << *curveProblem(s.doc.curves[0]);
    for (double a : {0.3, 2.0, 4.5}) expectCircleArc(s, c, 150, a, "r 150");
    ASSERT_TRUE(replaceCurve(s, 0, nurbsCircle(c, 100), "smaller"));
    for (double a : {0.3, 2.0, 4.5}) expectCircleArc(s, c, 100, a, "r 100");
    undo(s);
    for (double a : {0.3, 2.0, 4.5}) expectCircleArc(s, c, 150, a, "r 150 again");
}

// Dragging the curve itself moves its grabbed patch's handles, and the readout follows the grabbed t on every step:
// the table is refreshed in place (no new one per step), and its length is still the distance from the first point.
TEST(CursorReadout, ACurveDragRefreshesTheTableInPlace) {
    EditorState s = stateWith({straightSpline(6, 30)});
    const Curve& c = s.doc.curves[0];
    const Point grab = 0.5 * (c.points[7] + c.points[8]);  // between patch 2's handles: no point within the radius
    s.cursorPixel = s.view.worldToPixel(grab);
    ASSERT_TRUE(cursorReadout(s));
    ASSERT_EQ(s.readoutLengths.builds(), 1);
    pointerDown(s, s.view.worldToPixel(grab), {});
    ASSERT_TRUE(std::get_if<CurveDrag>(&s.gesture)) << "the curve itself grabbed";
    for (int step = 1; step <= 4; ++step) {  // along the line: the handles stay on it, in order
        const glm::dvec2 to = s.view.worldToPixel(grab + (1.5 * step) * kDir);
        pointerMove(s, to, {});
        const auto r = cursorReadout(s);
        ASSERT_TRUE(r);
        EXPECT_LT(glm::length(glm::dvec2(r->facts.point - (grab + (1.5 * step) * kDir))), 1e-6) << step;
        const double want = glm::length(glm::dvec3(r->facts.point - c.points[0]));
        EXPECT_NEAR(r->facts.arcLength, want, 1e-9 * want) << "step " << step;
    }
    EXPECT_EQ(s.readoutLengths.builds(), 1) << "each step refreshed the kept table";
    pointerUp(s);
    undo(s);
    expectLengthIsTheDistance(s, glm::length(glm::dvec3(grab - c.points[0])), "after the drag's undo");
    EXPECT_EQ(s.readoutLengths.builds(), 1);
}

// Moving every point (Ctrl+A, then an arrow key) is more than the table refreshes in place: it is made afresh, once.
TEST(CursorReadout, MovingEveryPointMakesTheTableAfresh) {
    EditorState s = stateWith({straightSpline(100)});
    const double total = 1.5 * (300 + 0.25 * std::sin(300.0));
    expectLengthIsTheDistance(s, 0.5 * total, "before");
    selectAll(s);
    ASSERT_TRUE(nudgeSelection(s, glm::dvec2(3, 0)));
    s.cursorPixel = s.view.worldToPixel(onLine(0.5 * total)) + glm::dvec2(3, 0);
    const auto r = cursorReadout(s);
    ASSERT_TRUE(r);
    const double want = glm::length(glm::dvec3(r->facts.point - s.doc.curves[0].points[0]));
    EXPECT_NEAR(r->facts.arcLength, want, 1e-9 * want);
    EXPECT_EQ(s.readoutLengths.builds(), 2);
}

}  // namespace
}  // namespace splinelab
