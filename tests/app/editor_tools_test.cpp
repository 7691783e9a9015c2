// The editor's tools on its state, as the window drives them: drags, selection, snapping, insertion by
// double-click, deletion, kinds, curves, undo and redo, view and tour.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <utility>

#include <glm/geometric.hpp>

#include "editor/edits/edits.hpp"
#include "editor/files/document_files.hpp"
#include "editor/model/curve_edits.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/model/view.hpp"
#include "editor/tools/gestures.hpp"
#include "editor/tour/tour.hpp"
#include "editor_test_support.hpp"
#include "render/scene_geometry.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::px;
using test::stateWith;

Curve hermite3() { return makeCurve(CurveKind::Hermite, {Point(100, 100, 0), Point(400, 400, 0), Point(700, 150, 0)}, "h"); }
Curve spline7() {
    return makeCurve(CurveKind::BezierSpline, {Point(100, 300, 0), Point(150, 450, 0), Point(250, 450, 0), Point(300, 300, 0),
                                               Point(350, 150, 0), Point(450, 150, 0), Point(500, 300, 0)},
                     "s");
}

void drag(EditorState& s, glm::dvec2 from, glm::dvec2 to, Modifiers mods = {}, int steps = 5) {
    pointerDown(s, from, mods);
    for (int i = 1; i <= steps; ++i) pointerMove(s, from + (to - from) * (double(i) / steps), mods);
    pointerUp(s);
}

TEST(EditorDrag, MovesTheKnotByThePixelDeltaThroughTheView) {
    // The view [0, 10] x [0, 5] in an 800 x 600 window: 80 px per unit; a drag by (dx, dy) pixels moves a
    // point by (dx / 80, -dy / 80) world units (pixel rows grow downwards, y grows upwards).
    Document doc;
    doc.view = Box2{{0, 0}, {10, 5}};
    doc.curves = {makeCurve(CurveKind::Hermite, {Point(2, 1, 0), Point(5, 4, 0), Point(8, 1, 0)})};
    EditorState s = makeEditorState(doc, "", {800, 600});
    const glm::dvec2 knot = s.view.worldToPixel(glm::dvec2(5, 4));
    EXPECT_NEAR(knot.x, 400, 1e-12);
    EXPECT_NEAR(knot.y, 300 - 80 * (4 - 2.5), 1e-12);
    drag(s, knot, knot + glm::dvec2(40, 24));
    const Point moved = s.doc.curves[0].points[1];
    EXPECT_NEAR(moved.x, 5 + 40 / 80.0, 1e-12);
    EXPECT_NEAR(moved.y, 4 - 24 / 80.0, 1e-12);
    EXPECT_EQ(s.history.undoCount(), 1u);  // the whole drag is one step
    EXPECT_TRUE(s.dirty());
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc, doc);
    EXPECT_FALSE(s.dirty());
}

TEST(EditorDrag, AClickWithoutMovingRecordsNothing) {
    EditorState s = stateWith({hermite3()});
    pointerDown(s, px(400, 400), {});
    pointerUp(s);
    EXPECT_EQ(s.history.undoCount(), 0u);
    ASSERT_EQ(s.focus.selection.points.size(), 1u);
    EXPECT_EQ(s.focus.selection.points[0], (PointRef{0, 1, false}));
    EXPECT_EQ(s.focus.selection.curve, 0);
}

TEST(EditorDrag, ShiftClickAddsAndTheDragMovesAllSelected) {
    EditorState s = stateWith({hermite3(), spline7()});
    pointerDown(s, px(100, 100), {});
    pointerUp(s);
    pointerDown(s, px(300, 300), {true, false});  // the spline's middle joint
    pointerUp(s);
    ASSERT_EQ(s.focus.selection.points.size(), 2u);
    drag(s, px(300, 300), px(330, 280));
    EXPECT_EQ(s.doc.curves[0].points[0], Point(130, 80, 0));
    EXPECT_EQ(s.doc.curves[1].points[3], Point(330, 280, 0));
    EXPECT_EQ(s.history.undoCount(), 1u);
    undo(s);
    EXPECT_EQ(s.doc.curves[0], hermite3());
    EXPECT_EQ(s.doc.curves[1], spline7());
    pointerDown(s, px(300, 300), {true, false});  // shift-click on a selected point takes it out
    pointerUp(s);
    EXPECT_EQ(s.focus.selection.points.size(), 1u);
}

TEST(EditorDrag, CtrlSnapsTheDraggedPointToTheGrid) {
    EditorState s = stateWith({hermite3()});
    const double step = gridSnapStep(s.view);
    ASSERT_GT(step, 0);
    drag(s, px(400, 400), px(433, 377), {false, true});
    const Point p = s.doc.curves[0].points[1];
    EXPECT_NEAR(std::remainder(p.x, step), 0.0, 1e-9);
    EXPECT_NEAR(std::remainder(p.y, step), 0.0, 1e-9);
    EXPECT_LE(std::abs(p.x - 433), step / 2 + 1e-9);
    EXPECT_LE(std::abs(p.y - 377), step / 2 + 1e-9);
}

TEST(EditorDrag, GridStepFollowsTheRenderersRule) {
    // 70 px / scale on a 1-2-5 sequence, minor lines a fifth (a quarter of a 2) when at least 8 px apart.
    EXPECT_DOUBLE_EQ(gridSnapStep(ViewTransform::fit(Box2{{0, 0}, {800, 600}}, {800, 600})), 20);  // 100 / 5
    EXPECT_DOUBLE_EQ(gridSnapStep(ViewTransform::fit(Box2{{0, 0}, {10, 5}}, {800, 600})), 0.2);    // 1 / 5 at 80 px
}

TEST(EditorDrag, AParabolaKnotStopsBesideAnotherKnotsXAndSaysWhy) {
    const Curve p = makeCurve(CurveKind::Parabola, {Point(100, 100, 0), Point(400, 400, 0), Point(700, 100, 0)});
    EditorState s = stateWith({p});  // 1 px per unit
    pointerDown(s, px(400, 400), {});
    pointerMove(s, px(300, 400), {});
    EXPECT_EQ(s.doc.curves[0].points[1], Point(300, 400, 0));
    EXPECT_FALSE(s.status.error);
    pointerMove(s, px(100, 300), {});  // onto the x of knot 0: it stops 4 px short, and y still follows
    EXPECT_EQ(s.doc.curves[0].points[1], Point(104, 300, 0));
    EXPECT_NE(s.status.text.find("function"), std::string::npos) << s.status.text;
    EXPECT_NE(s.status.text.find("knot 0"), std::string::npos) << s.status.text;
    pointerMove(s, px(20, 250), {});  // past it: it does not cross
    EXPECT_EQ(s.doc.curves[0].points[1], Point(104, 250, 0));
    pointerMove(s, px(650, 250), {});  // towards knot 2, within the gap of its x = 700: free
    EXPECT_EQ(s.doc.curves[0].points[1], Point(650, 250, 0));
    pointerMove(s, px(699, 250), {});
    EXPECT_EQ(s.doc.curves[0].points[1], Point(696, 250, 0));
    pointerUp(s);
    EXPECT_FALSE(curveProblem(s.doc.curves[0]));
    // Two knots dragged together keep their distance; only the third knot's x limits them.
    s.focus.selection.points = {PointRef{0, 0, false}, PointRef{0, 1, false}};
    setStatus(s, "");
    EXPECT_FALSE(nudgeSelection(s, {500, 0}));  // knot 1 is at the limit already: nothing moves
    EXPECT_NE(s.status.text.find("function"), std::string::npos) << s.status.text;
    ASSERT_TRUE(nudgeSelection(s, {-50, 0}));
    EXPECT_EQ(s.doc.curves[0].points[0].x, 50.0);
    EXPECT_EQ(s.doc.curves[0].points[1].x, 646.0);
}

TEST(EditorDrag, AHandleDragMakesTheGradientExplicitAndUndoRestoresTheDefault) {
    const Curve h = hermite3();
    EditorState s = stateWith({h});
    const Point handle = pointPosition(h, PointRef{0, 1, true});
    drag(s, px(handle.x, handle.y), px(handle.x + 30, handle.y));
    ASSERT_EQ(s.doc.curves[0].tangents.size(), 3u);
    const Point expected = curveTangents(h)[1] + Point(90, 0, 0);  // 3 x the handle's move
    EXPECT_LT(glm::length(*s.doc.curves[0].tangents[1] - expected), 1e-9);
    EXPECT_FALSE(s.doc.curves[0].tangents[0]);
    undo(s);
    EXPECT_EQ(s.doc.curves[0], h);  // tangents empty again, not three defaults
}

TEST(EditorDrag, EscapeCancels) {
    EditorState s = stateWith({hermite3()});
    pointerDown(s, px(400, 400), {});
    pointerMove(s, px(450, 450), {});
    cancelDrag(s);
    EXPECT_EQ(s.doc.curves[0], hermite3());
    EXPECT_EQ(s.history.undoCount(), 0u);
}

std::vector<PointRef> refs(int curve, std::initializer_list<int> indices) {
    std::vector<PointRef> out;
    for (int i : indices) out.push_back(PointRef{curve, i, false});
    return out;
}

TEST(EditorSelection, ABoxOnEmptyCanvasSelectsThePointsInsideAndShiftAdds) {
    EditorState s = stateWith({hermite3(), spline7()});
    // World x in [90, 320], y in [280, 470]: spline points 0 (100, 300) .. 3 (300, 300), no Hermite knot.
    pointerDown(s, px(90, 470), {});
    EXPECT_FALSE(std::get_if<PointDrag>(&s.gesture));
    pointerMove(s, px(200, 400), {});
    ASSERT_TRUE(selectionBox(s));
    EXPECT_EQ(selectionBox(s)->first, px(90, 470));
    EXPECT_EQ(s.focus.selection.points, refs(1, {1}));  // live, as it moves: x in [90, 200], y in [400, 470]
    pointerMove(s, px(320, 280), {});
    pointerUp(s);
    EXPECT_FALSE(selectionBox(s));
    EXPECT_EQ(s.focus.selection.points, refs(1, {0, 1, 2, 3}));
    EXPECT_EQ(s.history.undoCount(), 0u);  // selecting is not an edit
    // Shift adds the Hermite end knot (700, 150) from a box around it.
    pointerDown(s, px(760, 60), Modifiers{true, false});
    pointerMove(s, px(680, 170), Modifiers{true, false});
    pointerUp(s);
    std::vector<PointRef> expected = refs(1, {0, 1, 2, 3});
    expected.push_back(PointRef{0, 2, false});
    EXPECT_EQ(s.focus.selection.points, expected);
    // Without Shift a new box replaces the selection; Escape during it gives the old selection back.
    pointerDown(s, px(760, 60), {});
    pointerMove(s, px(680, 170), {});
    EXPECT_EQ(s.focus.selection.points, refs(0, {2}));
    cancelDrag(s);
    EXPECT_FALSE(gestureInProgress(s));
    EXPECT_EQ(s.focus.selection.points, expected);
    // A hidden curve's points are not taken.
    setCurveHidden(s, 1, true);
    pointerDown(s, px(90, 470), {});
    pointerMove(s, px(320, 280), {});
    pointerUp(s);
    EXPECT_TRUE(s.focus.selection.points.empty());
}

TEST(EditorSelection, CtrlASelectsEveryVisiblePointAndTheArrowsNudgeThemAll) {
    const Curve h = hermite3(), sp = spline7();
    Curve hidden = makeCurve(CurveKind::Bezier, {Point(10, 10, 0), Point(20, 20, 0)});
    hidden.hidden = true;
    EditorState s = stateWith({h, sp, hidden});
    selectAll(s);
    EXPECT_EQ(s.focus.selection.points.size(), 10u);
    ASSERT_TRUE(nudgeSelection(s, {1, 0}));
    ASSERT_TRUE(nudgeSelection(s, {0, -10}));
    for (size_t i = 0; i < 3; ++i) EXPECT_EQ(s.doc.curves[0].points[i], h.points[i] + Point(1, 10, 0));
    for (size_t i = 0; i < 7; ++i) EXPECT_EQ(s.doc.curves[1].points[i], sp.points[i] + Point(1, 10, 0));
    EXPECT_EQ(s.doc.curves[2], hidden);
    EXPECT_EQ(s.history.undoCount(), 2u);  // one step per nudge
    undo(s);
    undo(s);
    EXPECT_EQ(s.doc.curves[0], h);
    EXPECT_EQ(s.doc.curves[1], sp);
}

TEST(EditorSelection, EscapeDuringADragOfEverythingPutsEveryPointBack) {
    const Curve h = hermite3(), sp = spline7();
    EditorState s = stateWith({h, sp});
    selectAll(s);
    pointerDown(s, px(400, 400), {});  // the Hermite knot, selected already: the whole selection drags
    ASSERT_TRUE(gestureInProgress(s));
    pointerMove(s, px(430, 380), {});
    pointerMove(s, px(470, 350), {});
    EXPECT_EQ(s.doc.curves[1].points[0], sp.points[0] + Point(70, -50, 0));
    cancelDrag(s);
    EXPECT_EQ(s.doc.curves[0], h);
    EXPECT_EQ(s.doc.curves[1], sp);
    EXPECT_EQ(s.history.undoCount(), 0u);
    EXPECT_FALSE(s.dirty());
    pointerUp(s);  // the release after Escape records nothing either
    EXPECT_EQ(s.history.undoCount(), 0u);
}

TEST(EditorHover, ShowsWhatAClickWouldPick) {
    EditorState s = stateWith({hermite3()});
    pointerMove(s, px(703, 152), {});
    ASSERT_TRUE(s.focus.selection.hovered);
    EXPECT_EQ(*s.focus.selection.hovered, (PointRef{0, 2, false}));
    pointerMove(s, px(600, 500), {});
    EXPECT_FALSE(s.focus.selection.hovered);
}

TEST(EditorNudge, ArrowKeysMoveByPixels) {
    EditorState s = stateWith({hermite3()});
    pointerDown(s, px(700, 150), {});
    pointerUp(s);
    ASSERT_TRUE(nudgeSelection(s, {1, 0}));
    ASSERT_TRUE(nudgeSelection(s, {0, -10}));  // up by 10 px
    EXPECT_EQ(s.doc.curves[0].points[2], Point(701, 160, 0));
    EXPECT_EQ(s.history.undoCount(), 2u);
}

TEST(EditorDoubleClick, OnABezierSplineSplitsAtTheClickKeepingTheShape) {
    const Curve c = spline7();
    for (const double t : {0.5, 0.23, 1.71}) {
        EditorState s = stateWith({c});
        const Point on = curveEval(c, t);
        const glm::dvec2 click = px(on.x, on.y);
        doubleClick(s, click);
        const Curve& r = s.doc.curves[0];
        ASSERT_EQ(r.points.size(), 10u) << s.status.text;
        const int joint = t < 1 ? 3 : 6;
        const Point& j = r.points[static_cast<size_t>(joint)];
        EXPECT_LE(glm::length(s.view.worldToPixel(glm::dvec2(j.x, j.y)) - click), 1.0) << t;  // the new joint at the click
        // The same shape: every point of the new curve on the old one to 1e-9 of its size, and the other way round.
        const double size = 400 * std::sqrt(2.0);  // the control polygon's box is 400 x 300: its diagonal is 500
        EXPECT_LT(test::curveDeviation(r, curveDomain(r), c, curveDomain(c)), 1e-9 * size) << t;
        EXPECT_EQ(s.focus.selection.points, (std::vector<PointRef>{PointRef{0, joint, false}}));
        EXPECT_EQ(s.status.text.find("the same curve") != std::string::npos, true) << s.status.text;
        undo(s);
        EXPECT_EQ(s.doc.curves[0], c);
    }
}

TEST(EditorDoubleClick, OnAHermiteCurveReportsThePixelsTheShapeMoved) {
    // The report is the world deviation times the view's pixels per unit (about 2 here: the view [0, 400] x [0, 300]
    // in 800 x 600, grown a little to hold the end knots' handle diamonds).
    Document doc;
    doc.view = Box2{{0, 0}, {400, 300}};
    doc.curves = {makeCurve(CurveKind::Hermite, {Point(20, 20, 0), Point(200, 250, 0), Point(380, 40, 0)})};
    EditorState s = makeEditorState(doc, "", {800, 600});
    const Curve c = doc.curves[0];
    const Point on = curveEval(c, 0.4);
    doubleClick(s, s.view.worldToPixel(glm::dvec2(on.x, on.y)));
    ASSERT_EQ(s.doc.curves[0].points.size(), 4u) << s.status.text;
    const double truth = s.view.scale * test::curveDeviation(c, Domain{0, 1}, s.doc.curves[0], Domain{0, 2});
    const size_t at = s.status.text.find("moved by up to ");
    ASSERT_NE(at, std::string::npos) << s.status.text;
    const double reported = std::stod(s.status.text.substr(at + 15));
    EXPECT_GT(truth, 0.1);
    EXPECT_NEAR(reported, truth, 0.05 + 0.01 * truth) << s.status.text;  // printed to 0.01 px (0.1 px from 10 on)
    EXPECT_EQ(s.status.text.find("same"), std::string::npos) << s.status.text;  // no claim that it kept the shape
}

TEST(EditorCurves, RaiseDegreeIsItsOwnCommand) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(200, 400, 0), Point(600, 400, 0), Point(700, 100, 0)});
    EditorState s = stateWith({c});
    ASSERT_TRUE(raiseCurveDegree(s, 0));
    EXPECT_EQ(s.doc.curves[0].points.size(), 5u);
    EXPECT_EQ(s.doc.curves[0].kind, CurveKind::Bezier);
    EXPECT_LT(test::curveDeviation(s.doc.curves[0], Domain{0, 1}, c, Domain{0, 1}), 1e-9 * 600);
    EXPECT_NE(s.status.text.find("degree raised to 4"), std::string::npos);
}

TEST(EditorDoubleClick, OnEmptyCanvasAppendsToTheSelectedCurve) {
    EditorState s = stateWith({hermite3()});
    doubleClick(s, px(750, 550));
    EXPECT_TRUE(s.status.error);  // nothing selected yet
    EXPECT_EQ(s.doc.curves[0].points.size(), 3u);
    selectCurve(s, 0);
    pointerDown(s, px(750, 550), {});  // the first click of a double-click keeps the curve selected
    pointerUp(s);
    doubleClick(s, px(750, 550));
    ASSERT_EQ(s.doc.curves[0].points.size(), 4u);
    EXPECT_EQ(s.doc.curves[0].points[3], Point(750, 550, 0));
}

TEST(EditorDelete, RefusalLeavesEverythingAsItWas) {
    const Curve q = makeCurve(CurveKind::Quadratic, {Point(100, 100, 0), Point(400, 400, 0), Point(700, 100, 0)});
    EditorState s = stateWith({q, hermite3()});
    s.focus.selection.points = {PointRef{1, 0, false}, PointRef{0, 1, false}};
    EXPECT_FALSE(deleteSelection(s));
    EXPECT_TRUE(s.status.error);
    EXPECT_EQ(s.doc.curves[0], q);
    EXPECT_EQ(s.doc.curves[1], hermite3());  // not half done
    EXPECT_EQ(s.history.undoCount(), 0u);
    s.focus.selection.points = {PointRef{1, 0, false}};
    EXPECT_TRUE(deleteSelection(s));
    EXPECT_EQ(s.doc.curves[1].points.size(), 2u);
    EXPECT_TRUE(s.focus.selection.points.empty());
}

TEST(EditorKinds, KeepShapeAndKeepPoints) {
    const Curve h = hermite3();
    EditorState s = stateWith({h});
    ASSERT_TRUE(changeKind(s, 0, CurveKind::BezierSpline, true)) << s.status.text;
    const Curve& b = s.doc.curves[0];
    EXPECT_EQ(b.kind, CurveKind::BezierSpline);
    for (int i = 0; i <= 100; ++i) EXPECT_LT(glm::length(curveEval(b, 0.02 * i) - curveEval(h, 0.02 * i)), 1e-9);
    undo(s);
    ASSERT_TRUE(changeKind(s, 0, CurveKind::Bezier, false));
    EXPECT_EQ(s.doc.curves[0].points, h.points);  // the same points, now approximated
    EXPECT_EQ(s.doc.curves[0].kind, CurveKind::Bezier);
    undo(s);
    EXPECT_EQ(s.doc.curves[0], h);
}

TEST(EditorKinds, KeepPointsSaysWhichPointsItAddedAndWhere) {
    // Issue 24, item 8. A two-point bezier as a bspline (4 control points) and an 8-point bspline as a
    // bezier-spline (3k + 1: 10): the points added lie on the last leg at 1/2 and 3/4 of the way, the last stays last.
    const Point a(1, 2, 0), b(9, 6, 0);
    EditorState s = stateWith({makeCurve(CurveKind::Bezier, {a, b})});
    ASSERT_TRUE(changeKind(s, 0, CurveKind::BSpline, false)) << s.status.text;
    EXPECT_EQ(s.doc.curves[0].points, (std::vector<Point>{a, a + 0.5 * (b - a), a + 0.75 * (b - a), b}));
    EXPECT_EQ(s.status.text, "the points read as bspline, added 2 points on the last leg, P0 to P1, at 1/2 and 3/4 of "
                             "the way (P1 is now P3): see how the curve changes");
    std::vector<Point> eight;
    for (int i = 0; i < 8; ++i) eight.push_back(Point(i, (i * 5) % 3, 0));
    s = stateWith({makeCurve(CurveKind::BSpline, eight)});
    ASSERT_TRUE(changeKind(s, 0, CurveKind::BezierSpline, false)) << s.status.text;
    std::vector<Point> want(eight.begin(), eight.end() - 1);
    want.push_back(eight[6] + 0.5 * (eight[7] - eight[6]));
    want.push_back(eight[6] + 0.75 * (eight[7] - eight[6]));
    want.push_back(eight[7]);
    EXPECT_EQ(s.doc.curves[0].points, want);
    EXPECT_EQ(s.status.text, "the points read as bezier-spline, added 2 points on the last leg, P6 to P7, at 1/2 and "
                             "3/4 of the way (P7 is now P9): see how the curve changes");
    // Nothing added: the status says nothing of points.
    s = stateWith({makeCurve(CurveKind::Bezier, {a, b, Point(4, 0, 0), Point(0, 5, 0)})});
    ASSERT_TRUE(changeKind(s, 0, CurveKind::Hermite, false));
    EXPECT_EQ(s.status.text, "the same points read as hermite: see how the curve changes");
    // A quadratic from five: P0, P2 and P4 kept.
    s = stateWith({makeCurve(CurveKind::Bezier, {a, b, Point(4, 0, 0), Point(0, 5, 0), Point(3, 3, 0)})});
    ASSERT_TRUE(changeKind(s, 0, CurveKind::Quadratic, false));
    EXPECT_EQ(s.doc.curves[0].points, (std::vector<Point>{a, Point(4, 0, 0), Point(3, 3, 0)}));
    EXPECT_EQ(s.status.text, "the points read as quadratic, kept P0, P2 and P4 of the 5 points (a quadratic has 3): "
                             "see how the curve changes");
}

TEST(EditorDelete, ABezierSplineJointsRefitIsToldInTheStatus) {
    // Issue 24, item 6: the merged patches' refit and how far it moved the curve (curve_edits_test checks the fit).
    EditorState s = stateWith({makeCurve(CurveKind::BezierSpline, {Point(100, 100, 0), Point(150, 300, 0), Point(250, 300, 0),
                                                                   Point(300, 100, 0), Point(350, -100, 0), Point(450, 0, 0),
                                                                   Point(500, 100, 0)})});
    s.focus.selection.points = {PointRef{0, 3, false}};
    ASSERT_TRUE(deleteSelection(s)) << s.status.text;
    EXPECT_EQ(s.doc.curves[0].points.size(), 4u);
    EXPECT_EQ(s.status.text.rfind("3 points deleted; the merged patches refitted as one cubic, within ", 0), 0u) << s.status.text;
    EXPECT_NE(s.status.text.find(" of the old curve"), std::string::npos) << s.status.text;
}

// Issue 24 (found by the edit property test): a coordinate typed as 1e300, or a weight of 1e-200, was taken, and the
// saved document then could not be opened again (the loader limits numbers to 1e100, weights to 1e-100 at least).
// Such values are refused with the loader's own message, and the document stays as it was.
TEST(EditorTyped, NumbersTheSavedDocumentCouldNotHoldAreRefused) {
    Curve nurbs = makeCurve(CurveKind::BSpline, {Point(100, 100, 0), Point(300, 500, 0), Point(500, 100, 0), Point(700, 500, 0)});
    EditorState s = stateWith({makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(400, 500, 0), Point(700, 100, 0)}), nurbs});
    const Document before = s.doc;
    EXPECT_FALSE(setPoint(s, {0, 1, false}, Point(1e300, 5, 0)));
    EXPECT_NE(s.status.text.find("1e+300 is out of range"), std::string::npos) << s.status.text;
    EXPECT_FALSE(setPoint(s, {0, 1, false}, Point(5, -1e101, 0)));
    EXPECT_FALSE(setWeight(s, 1, 2, 1e-200));
    EXPECT_NE(s.status.text.find("weights are limited to 1e-100 .. 1e100"), std::string::npos) << s.status.text;
    EXPECT_FALSE(setWeight(s, 1, 2, 1e200));
    EXPECT_TRUE(s.doc == before);
    EXPECT_FALSE(s.history.canUndo());
    // The limits themselves are taken, and load back.
    ASSERT_TRUE(setPoint(s, {0, 1, false}, Point(1e100, -1e100, 0))) << s.status.text;
    ASSERT_TRUE(setWeight(s, 1, 2, 1e-100)) << s.status.text;
    const LoadResult back = parseDocument(serializeDocument(s.doc), "saved.json");
    ASSERT_TRUE(back.document) << back.error;
    EXPECT_TRUE(*back.document == s.doc);
}

// Issue 24 (found by the edit property test): undoing the removal of a curve told the caches that a curve was removed
// (and undoing an addition that one was added), so the ones that follow edits shifted their curves the wrong way: the
// cursor readout's arc-length table of one curve was then taken for another's (a wrong length in the status bar).
TEST(EditorHistory, UndoingARemovalOrAnAdditionTellsTheCachesWhatHappened) {
    const Curve a = makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(200, 100, 0)}, "a");
    const Curve b = makeCurve(CurveKind::Bezier, {Point(100, 200, 0), Point(400, 200, 0)}, "b");
    const Curve c = makeCurve(CurveKind::Bezier, {Point(100, 300, 0), Point(700, 300, 0)}, "c");
    EditorState s = stateWith({a, b, c});
    ASSERT_TRUE(removeCurve(s, 0));  // b, c
    EXPECT_TRUE(s.readoutLengths.of(s.doc.curves, 1).curve.points == c.points);
    ASSERT_TRUE(undo(s));            // a, b, c: the kept table is c's, now curve 2
    EXPECT_TRUE(s.readoutLengths.of(s.doc.curves, 0).curve.points == a.points);
    EXPECT_DOUBLE_EQ(s.readoutLengths.of(s.doc.curves, 2).length.total(), 600);
    ASSERT_TRUE(addCurve(s, CurveKind::Bezier));  // a, b, c, new
    EXPECT_DOUBLE_EQ(s.readoutLengths.of(s.doc.curves, 2).length.total(), 600);
    ASSERT_TRUE(undo(s));  // the new curve goes: c stays curve 2
    EXPECT_DOUBLE_EQ(s.readoutLengths.of(s.doc.curves, 2).length.total(), 600);
    ASSERT_TRUE(redo(s));
    ASSERT_TRUE(undo(s));
    EXPECT_TRUE(s.readoutLengths.of(s.doc.curves, 1).curve.points == b.points);
}

TEST(EditorKinds, NoExactConversionIsRefused) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(200, 500, 0), Point(300, 100, 0), Point(400, 500, 0),
                                                  Point(500, 100, 0)});
    EditorState s = stateWith({c});
    EXPECT_FALSE(changeKind(s, 0, CurveKind::Quadratic, true));  // a quartic is not a quadratic
    EXPECT_TRUE(s.status.error);
    EXPECT_EQ(s.doc.curves[0], c);
}

// The nearest distance in pixels between two curves' dense samples.
double pixelGap(const EditorState& s, const Curve& a, const Curve& b) {
    const std::vector<FlatVertex> pa = sampleCurve(a, 400), pb = sampleCurve(b, 400);
    double best = 1e300;
    for (const FlatVertex& u : pa)
        for (const FlatVertex& v : pb) best = std::min(best, glm::length(s.view.worldToPixel(u.p) - s.view.worldToPixel(v.p)));
    return best;
}

TEST(EditorCurves, ANewCurveGoesIntoEmptySpaceInTheView) {
    // An empty view: the new curve is centred, as it always was.
    EditorState empty = stateWith({});
    ASSERT_TRUE(addCurve(empty, CurveKind::Hermite));
    EXPECT_EQ(empty.doc.curves[0].points[1].x, 400);  // at(0, 0.6): the middle knot above the view's centre
    // A curve across the middle of the view: every kind lands clear of it and of each other, inside the view.
    EditorState s = stateWith({spline7(), makeCurve(CurveKind::Bezier, {Point(380, 20, 0), Point(420, 580, 0)})});
    for (CurveKind k : kAllKinds) {
        ASSERT_TRUE(addCurve(s, k)) << kindName(k);
        EXPECT_EQ(s.status.text.find("no empty place"), std::string::npos) << s.status.text;
        const Curve& added = s.doc.curves.back();
        for (size_t i = 0; i + 1 < s.doc.curves.size(); ++i)
            EXPECT_GT(pixelGap(s, added, s.doc.curves[i]), 8.0) << kindName(k) << " against curve " << i;
        for (const FlatVertex& v : sampleCurve(added, 200)) {
            const glm::dvec2 p = s.view.worldToPixel(v.p);
            EXPECT_TRUE(p.x >= 0 && p.x <= test::kW && p.y >= 0 && p.y <= test::kH) << kindName(k);
        }
    }
    // A view with no room left: the centre, and the status says so.
    // Horizontal lines 10 px apart fill it.
    EditorState full = stateWith({});
    for (int i = 0; i <= 60; ++i)
        full.doc.curves.push_back(makeCurve(CurveKind::Bezier, {Point(0, i * 10.0, 0), Point(800, i * 10.0 + 5, 0)}));
    noteEdit(full, {});
    ASSERT_TRUE(addCurve(full, CurveKind::Bezier));
    EXPECT_NE(full.status.text.find("no empty place"), std::string::npos) << full.status.text;
}

TEST(EditorCurves, AddRenameHideRemoveAndUndoThemAll) {
    EditorState s = stateWith({hermite3()});
    const Document original = s.doc;
    for (CurveKind k : kAllKinds) {
        ASSERT_TRUE(addCurve(s, k)) << kindName(k) << ": " << s.status.text;
        EXPECT_FALSE(curveProblem(s.doc.curves.back()));
        EXPECT_EQ(s.focus.selection.curve, static_cast<int>(s.doc.curves.size()) - 1);
    }
    EXPECT_TRUE(renameCurve(s, 0, "renamed"));
    EXPECT_TRUE(setCurveHidden(s, 1, true));
    EXPECT_TRUE(removeCurve(s, 2));
    EXPECT_EQ(s.doc.curves.size(), std::size(kAllKinds));  // one at first, one added per kind, one removed
    EXPECT_EQ(s.doc.curves[0].name, "renamed");
    EXPECT_TRUE(s.doc.curves[1].hidden);
    while (undo(s)) {
    }
    EXPECT_EQ(s.doc, original);
    EXPECT_FALSE(s.dirty());
}

TEST(EditorHistory, DirtyFollowsTheSavedState) {
    EditorState s = stateWith({hermite3()});
    EXPECT_FALSE(s.dirty());
    nudgeSelection(s, {1, 0});  // nothing selected: no change
    EXPECT_FALSE(s.dirty());
    s.focus.selection.points = {PointRef{0, 0, false}};
    nudgeSelection(s, {1, 0});
    EXPECT_TRUE(s.dirty());
    s.savedId = s.history.currentId();  // as saving does
    EXPECT_FALSE(s.dirty());
    undo(s);
    EXPECT_TRUE(s.dirty());
    redo(s);
    EXPECT_FALSE(s.dirty());
    EXPECT_NE(windowTitle(s).find("untitled -"), std::string::npos);
    undo(s);
    EXPECT_NE(windowTitle(s).find("untitled* -"), std::string::npos);
}

TEST(EditorHistory, BoundedAt256Steps) {
    EditorState s = stateWith({hermite3()});
    s.focus.selection.points = {PointRef{0, 0, false}};
    for (int i = 0; i < 300; ++i) ASSERT_TRUE(nudgeSelection(s, {1, 0}));
    EXPECT_EQ(s.history.undoCount(), 256u);
    EXPECT_LE(s.history.bytes(), s.history.limits().maxBytes);
    while (undo(s)) {
    }
    EXPECT_EQ(s.doc.curves[0].points[0], Point(100 + 300 - 256, 100, 0));
}

// Random edit sequences of every tool: undoing all gives back the original document exactly, redoing all
// the final one (issue 6's property, in a small seeded form).
TEST(EditorHistory, RandomEditsUndoAndRedoExactly) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::mt19937 rng(seed);
        auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
        auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
        EditorState s = stateWith({hermite3(), spline7(),
                                   makeCurve(CurveKind::Polynomial, {Point(100, 500, 0), Point(300, 550, 0), Point(500, 520, 0)}),
                                   makeCurve(CurveKind::Parabola, {Point(100, 50, 0), Point(400, 250, 0), Point(700, 60, 0)})});
        const Document original = s.doc;
        for (int step = 0; step < 60; ++step) {
            const int ci = pick(static_cast<int>(s.doc.curves.size()));
            const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
            const Domain d = curveDomain(c);
            switch (pick(7)) {
                case 0: {
                    const PointRef r{ci, pick(static_cast<int>(c.points.size())), c.kind == CurveKind::Hermite && pick(2) == 1};
                    const Point p = pointPosition(c, r);
                    selectCurve(s, ci);
                    drag(s, s.view.worldToPixel(p), s.view.worldToPixel(p) + glm::dvec2(uni(-40, 40), uni(-40, 40)));
                    break;
                }
                case 1: insertAt(s, ci, uni(d.t0, d.t1)); break;
                case 2:
                    s.focus.selection.points = {PointRef{ci, pick(static_cast<int>(c.points.size())), false}};
                    deleteSelection(s);
                    break;
                case 3: changeKind(s, ci, kAllKinds[pick(6)], pick(2) == 0); break;
                case 4: appendTo(s, ci, Point(uni(0, 800), uni(0, 600), 0)); break;
                case 5: addCurve(s, kAllKinds[pick(6)]); break;
                case 6:
                    if (s.doc.curves.size() > 1) removeCurve(s, ci);
                    break;
            }
            for (const Curve& k : s.doc.curves) ASSERT_FALSE(curveProblem(k)) << "seed " << seed << " step " << step;
        }
        const Document final = s.doc;
        while (undo(s)) {
        }
        EXPECT_EQ(s.doc, original) << "seed " << seed;
        while (redo(s)) {
        }
        EXPECT_EQ(s.doc, final) << "seed " << seed;
    }
}

TEST(EditorView, ResizeToNothingAndZoomAboutTheCursor) {
    EditorState s = stateWith({hermite3()});
    setCanvas(s, PixelRect{{0, 0}, {0, 0}});
    EXPECT_EQ(s.view.size, glm::ivec2(1, 1));
    setCanvas(s, PixelRect{{0, 0}, {800, 600}});
    EXPECT_EQ(s.view, ViewTransform::fit(Box2{{0, 0}, {800, 600}}, {800, 600}));  // still as render maps it
    const glm::dvec2 cursor{123, 456};
    const glm::dvec2 before = s.view.pixelToWorld(cursor);
    zoomAt(s, cursor, 1.25);
    const glm::dvec2 after = s.view.pixelToWorld(cursor);
    EXPECT_NEAR(before.x, after.x, 1e-9);
    EXPECT_NEAR(before.y, after.y, 1e-9);
    EXPECT_DOUBLE_EQ(s.view.scale, 1.25);
    panBy(s, {10, 0});
    fitView(s);
    EXPECT_EQ(s.view, ViewTransform::fit(Box2{{0, 0}, {800, 600}}, {800, 600}));
}

TEST(EditorTour, EveryStopKeepsItsEdits) {
    EditorState s = stateWith({});
    std::vector<TourStop> stops(2);
    stops[0].title = "first";
    stops[0].document.view = Box2{{0, 0}, {800, 600}};
    stops[0].document.curves = {hermite3()};
    stops[1].title = "second";
    stops[1].document.curves = {spline7()};
    startTour(s, stops);
    EXPECT_EQ(s.tourIndex, 0);
    s.focus.selection.points = {PointRef{0, 0, false}};
    nudgeSelection(s, {5, 0});
    EXPECT_TRUE(s.dirty());
    goToTourStop(s, 1);
    EXPECT_EQ(s.doc.curves[0], spline7());
    EXPECT_FALSE(s.dirty());
    EXPECT_TRUE(anyTourStopDirty(s));
    goToTourStop(s, 0);
    EXPECT_EQ(s.doc.curves[0].points[0], Point(105, 100, 0));
    ASSERT_TRUE(undo(s));  // and its history
    EXPECT_EQ(s.doc.curves[0], hermite3());
}

TEST(EditorTour, ClosingNamesEveryEditedStopAndEachChoiceDoesWhatItSays) {
    EditorState s = stateWith({});
    std::vector<TourStop> stops(8);
    for (size_t i = 0; i < stops.size(); ++i) {
        stops[i].title = "stop " + std::to_string(i + 1);
        stops[i].sourceName = "lecture/0" + std::to_string(i + 1) + "-figure.json";
        stops[i].document.view = Box2{{0, 0}, {800, 600}};
        stops[i].document.curves = {hermite3()};
    }
    startTour(s, stops);
    for (int i : {0, 4, 6}) {  // stops 1, 5 and 7 edited, then stop 2 shown (clean)
        goToTourStop(s, i);
        s.focus.selection.points = {PointRef{0, 0, false}};
        ASSERT_TRUE(nudgeSelection(s, {double(i + 1), 0}));
    }
    goToTourStop(s, 1);
    EXPECT_EQ(editedTourStops(s), (std::vector<int>{0, 4, 6}));  // all three named, not only the first
    // Saving one keeps the other two edited.
    const auto dir = test::tempDir("tour-close");
    ASSERT_TRUE(saveTourStopAs(s, 4, (dir / "five.json").string()));
    EXPECT_EQ(editedTourStops(s), (std::vector<int>{0, 6}));
    LoadResult five = loadDocument((dir / "five.json").string());
    ASSERT_TRUE(five.document) << five.error;
    EXPECT_EQ(five.document->curves[0].points[0], Point(105, 100, 0));
    // Saving all into a folder writes exactly the edited ones, under their bundled names.
    goToTourStop(s, 6);  // the shown stop is saved as well as the stashed ones
    ASSERT_TRUE(saveEditedTourStopsInto(s, (dir / "all").string())) << s.status.text;
    EXPECT_TRUE(editedTourStops(s).empty());
    EXPECT_FALSE(anyTourStopDirty(s));
    EXPECT_FALSE(std::filesystem::exists(dir / "all" / "05-figure.json"));  // saved before: not edited any more
    EXPECT_FALSE(std::filesystem::exists(dir / "all" / "02-figure.json"));  // never edited
    for (const auto& [file, dx] : {std::pair{"01-figure.json", 1.0}, std::pair{"07-figure.json", 7.0}}) {
        LoadResult r = loadDocument((dir / "all" / file).string());
        ASSERT_TRUE(r.document) << file << ": " << r.error;
        EXPECT_EQ(r.document->curves[0].points[0], Point(100 + dx, 100, 0)) << file;
    }
    std::filesystem::remove_all(dir);
}

TEST(EditorLayers, LabelsAreOnForDocumentsOfUpToFiftyPoints) {
    auto points = [](size_t n) {
        std::vector<Point> p;
        for (size_t i = 0; i < n; ++i) p.push_back(Point(10.0 * static_cast<double>(i), 100, 0));
        return p;
    };
    Document doc;
    doc.curves = {makeCurve(CurveKind::Hermite, points(30)), makeCurve(CurveKind::Bezier, points(20))};
    EXPECT_TRUE(labelsShownByDefault(doc));
    doc.curves[1].hidden = true;  // hidden points count: showing the curve must not crowd the canvas
    doc.curves[1].points.push_back(Point(0, 0, 0));
    EXPECT_FALSE(labelsShownByDefault(doc));
    EXPECT_TRUE(labelsShownByDefault(Document{}));
    // Opening a document applies the rule; so does the tour, stop by stop.
    EditorState s = stateWith({makeCurve(CurveKind::Hermite, points(50))});
    EXPECT_TRUE(s.style.layers.labels);
    adoptDocument(s, doc, "");
    EXPECT_FALSE(s.style.layers.labels);
    TourStop small, big;
    small.document.curves = {makeCurve(CurveKind::Hermite, points(3))};
    big.document = doc;
    startTour(s, {small, big});
    EXPECT_TRUE(s.style.layers.labels);
    goToTourStop(s, 1);
    EXPECT_FALSE(s.style.layers.labels);
    goToTourStop(s, 0);
    EXPECT_TRUE(s.style.layers.labels);
}

TEST(EditorLayers, TheCombScaleFollowsTheDocument) {
    EditorState s = stateWith({hermite3()});  // view 0..kW x 0..kH
    EXPECT_DOUBLE_EQ(s.style.combScale, defaultCombScale(s.doc.curves, effectiveView(s.doc)));
    Document doc;
    doc.view = Box2{{0, 0}, {16, 8}};
    doc.curves = {makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(16, 0, 0)})};
    adoptDocument(s, doc, "");
    EXPECT_DOUBLE_EQ(s.style.combScale, 1.0);  // straight: (8 / 8)^2
}

}  // namespace
}  // namespace splinelab
