// The editor's shaping tools on its state, as the window drives them: bezier-spline joints that carry their handles,
// handle modes (set by the table, the right-click menu and the keys; kept by drags), and dragging the curve itself.
// Expected positions are computed here from the geometry (cross products, mirrors, the Bernstein closed form).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "curves/joint_modes.hpp"
#include "editor/edits/edits.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/tools/gestures.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::px;
using test::stateWith;

// Joints at points 0, 3, 6, 9 (joint 1 at (300, 300), its handles (250, 450) in and (350, 150) out).
Curve chain10() {
    return makeCurve(CurveKind::BezierSpline, {Point(100, 300, 0), Point(150, 450, 0), Point(250, 450, 0), Point(300, 300, 0),
                                               Point(380, 180, 0), Point(450, 150, 0), Point(500, 300, 0), Point(550, 400, 0),
                                               Point(650, 420, 0), Point(700, 300, 0)},
                     "s");
}

glm::dvec2 pixelOf(const Point& p) { return px(p.x, p.y); }

void drag(EditorState& s, glm::dvec2 from, glm::dvec2 to, Modifiers mods = {}, int steps = 5) {
    pointerDown(s, from, mods);
    for (int i = 1; i <= steps; ++i) pointerMove(s, from + (to - from) * (double(i) / steps), mods);
    pointerUp(s);
}

double sineBetween(const Point& j, const Point& a, const Point& b) {
    const Point u = a - j, v = b - j;
    return std::abs(u.x * v.y - u.y * v.x) / (std::hypot(u.x, u.y) * std::hypot(v.x, v.y));
}
double dist(const Point& a, const Point& b) { return glm::length(a - b); }

TEST(EditorJoints, DraggingAJointCarriesItsHandlesInOneUndoStep) {
    EditorState s = stateWith({chain10()});
    const Curve before = s.doc.curves[0];
    drag(s, pixelOf(before.points[3]), pixelOf(before.points[3]) + glm::dvec2(20, -10));
    const Point d(20, 10, 0);
    const Curve& c = s.doc.curves[0];
    for (size_t i : {2, 3, 4}) EXPECT_EQ(c.points[i], before.points[i] + d) << i;
    for (size_t i : {0, 1, 5, 6}) EXPECT_EQ(c.points[i], before.points[i]) << i;
    EXPECT_EQ(s.history.undoCount(), 1u);
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0], before);
    ASSERT_TRUE(redo(s));
    EXPECT_EQ(s.doc.curves[0].points[4], before.points[4] + d);
}

TEST(EditorJoints, SmoothKeepsTheOppositeHandleCollinearWithItsLength) {
    EditorState s = stateWith({chain10()});
    ASSERT_TRUE(setJointModes(s, 0, {1}, JointMode::Smooth));
    EXPECT_EQ(s.history.undoCount(), 1u) << "setting the mode is one step";
    const Curve set = s.doc.curves[0];
    EXPECT_LT(sineBetween(set.points[3], set.points[2], set.points[4]), 1e-12);
    const double inLen = dist(set.points[2], set.points[3]);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-60, 60);
    for (int k = 0; k < 20; ++k) {  // random drags of the outgoing handle
        const Point h = s.doc.curves[0].points[4];
        drag(s, pixelOf(h), pixelOf(h) + glm::dvec2(u(rng), u(rng)));
        const Curve& c = s.doc.curves[0];
        EXPECT_LT(sineBetween(c.points[3], c.points[2], c.points[4]), 1e-12);
        EXPECT_LT(glm::dot(c.points[2] - c.points[3], c.points[4] - c.points[3]), 0) << "on opposite sides";
        EXPECT_NEAR(dist(c.points[2], c.points[3]), inLen, 1e-9);
        EXPECT_EQ(c.points[3], set.points[3]);
    }
    EXPECT_EQ(s.history.undoCount(), 21u);
    for (int k = 0; k < 20; ++k) undo(s);
    EXPECT_EQ(s.doc.curves[0], set);
    undo(s);
    EXPECT_EQ(s.doc.curves[0], chain10());
}

TEST(EditorJoints, SymmetricMirrorsAndEscapePutsBothBack) {
    EditorState s = stateWith({chain10()});
    ASSERT_TRUE(setJointModes(s, 0, {1}, JointMode::Symmetric));
    const Curve set = s.doc.curves[0];
    const Point h = set.points[2];
    pointerDown(s, pixelOf(h), {});
    pointerMove(s, pixelOf(h) + glm::dvec2(-30, 12), {});
    const Curve& c = s.doc.curves[0];
    EXPECT_EQ(c.points[2], h + Point(-30, -12, 0));
    EXPECT_LT(dist(c.points[4], 2.0 * c.points[3] - c.points[2]), 1e-12);
    cancelDrag(s);
    EXPECT_EQ(s.doc.curves[0], set);
    EXPECT_EQ(s.history.undoCount(), 1u);
    // The arrow keys move a handle by the same rules.
    s.focus.selection.points = {PointRef{0, 4, false}};
    ASSERT_TRUE(nudgeSelection(s, {5, 0}));
    EXPECT_LT(dist(s.doc.curves[0].points[2], 2.0 * set.points[3] - s.doc.curves[0].points[4]), 1e-12);
}

TEST(EditorJoints, AutoFollowsItsNeighboursUntilAHandleIsDragged) {
    EditorState s = stateWith({chain10()});
    ASSERT_TRUE(setJointModes(s, 0, {1}, JointMode::Auto));
    auto expectCatmullRom = [&] {
        const Curve& c = s.doc.curves[0];
        const Point g = (c.points[6] - c.points[0]) / 2.0;
        EXPECT_LT(dist(c.points[2], c.points[3] - g / 3.0), 1e-9);
        EXPECT_LT(dist(c.points[4], c.points[3] + g / 3.0), 1e-9);
    };
    expectCatmullRom();
    const Point j2 = s.doc.curves[0].points[6];
    drag(s, pixelOf(j2), pixelOf(j2) + glm::dvec2(40, -30));  // a neighbouring joint moves
    expectCatmullRom();
    const Curve beforeHandleDrag = s.doc.curves[0];
    const Point h = s.doc.curves[0].points[4];
    drag(s, pixelOf(h), pixelOf(h) + glm::dvec2(15, 25));
    EXPECT_EQ(jointModeAt(s.doc.curves[0], 1), JointMode::Smooth) << "the user took the handles over";
    EXPECT_LT(sineBetween(s.doc.curves[0].points[3], s.doc.curves[0].points[2], s.doc.curves[0].points[4]), 1e-12);
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0], beforeHandleDrag) << "one step gives auto back";
}

// The right-click menu's joint (jointUnder) and the keys' edit (setSelectedJointModes); canvas_input maps the right
// button and Shift+C / S / Y / A onto these two.
TEST(EditorJoints, TheRightClickJointAndTheKeysEditSetTheMode) {
    EditorState s = stateWith({chain10()});
    // Under joint 2's outgoing handle: joint 2, which becomes the selection.
    const auto joint = jointUnder(s, pixelOf(s.doc.curves[0].points[7]));
    ASSERT_TRUE(joint);
    EXPECT_EQ(joint->curve, 0);
    EXPECT_EQ(joint->joint, 2u);
    ASSERT_EQ(s.focus.selection.points.size(), 1u);
    EXPECT_EQ(s.focus.selection.points[0].index, 6);
    EXPECT_FALSE(jointUnder(s, px(20, 20))) << "empty canvas";
    ASSERT_TRUE(setSelectedJointModes(s, JointMode::Symmetric));
    EXPECT_EQ(jointModeAt(s.doc.curves[0], 2), JointMode::Symmetric);
    const Curve& c = s.doc.curves[0];
    EXPECT_LT(dist(c.points[5] + c.points[7], 2.0 * c.points[6]), 1e-12);
    EXPECT_FALSE(setSelectedJointModes(s, JointMode::Symmetric)) << "nothing to change";
    ASSERT_TRUE(setSelectedJointModes(s, JointMode::Corner));
    EXPECT_TRUE(s.doc.curves[0].jointModes.empty());
    EXPECT_EQ(s.history.undoCount(), 2u);
    // A selected handle stands for its joint.
    s.focus.selection.points = {PointRef{0, 2, false}};
    ASSERT_TRUE(setSelectedJointModes(s, JointMode::Smooth));
    EXPECT_EQ(jointModeAt(s.doc.curves[0], 1), JointMode::Smooth);
    // Not a bezier-spline: refused, and the status says why.
    EditorState h = stateWith({makeCurve(CurveKind::Hermite, {Point(100, 100, 0), Point(400, 400, 0)})});
    h.focus.selection.points = {PointRef{0, 0, false}};
    EXPECT_FALSE(setSelectedJointModes(h, JointMode::Smooth));
    EXPECT_TRUE(h.status.error);
}

// The point of the curve under the press stays under the cursor for the whole drag (to 1e-9 px), the change of the
// control points is the closed form d B_i / sum B_j^2, and the whole drag is one undo step.
TEST(EditorCurveDrag, ABezierFollowsTheCursorByTheLeastChange) {
    const Curve b = makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(250, 500, 0), Point(550, 500, 0), Point(700, 100, 0)});
    EditorState s = stateWith({b});
    const double t = 0.3;
    const Point at = curveEval(b, t);
    const glm::dvec2 from = pixelOf(at);
    pointerDown(s, from, {});
    ASSERT_TRUE(std::get_if<CurveDrag>(&s.gesture));
    EXPECT_NEAR(std::get_if<CurveDrag>(&s.gesture)->t, t, 1e-9);
    const glm::dvec2 to = from + glm::dvec2(30, -40);
    for (int i = 1; i <= 4; ++i) {
        pointerMove(s, from + (to - from) * (i / 4.0), {});
        const glm::dvec2 cursor = s.view.pixelToWorld(from + (to - from) * (i / 4.0));
        const Point p = curveEval(s.doc.curves[0], std::get_if<CurveDrag>(&s.gesture)->t);
        EXPECT_LT(glm::length(glm::dvec2(p.x, p.y) - cursor), 1e-6);
    }
    pointerUp(s);
    const double tt = t;  // the closed form at the picked t (to the picking's 1e-9)
    const double B[4] = {std::pow(1 - tt, 3), 3 * tt * std::pow(1 - tt, 2), 3 * tt * tt * (1 - tt), std::pow(tt, 3)};
    const double sum2 = B[0] * B[0] + B[1] * B[1] + B[2] * B[2] + B[3] * B[3];
    const Point d(30, 40, 0);
    for (size_t i = 0; i < 4; ++i) EXPECT_LT(dist(s.doc.curves[0].points[i], b.points[i] + d * (B[i] / sum2)), 1e-5) << i;
    EXPECT_EQ(s.history.undoCount(), 1u);
    EXPECT_EQ(s.history.undoLabel(), "drag the curve");
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0], b);
}

TEST(EditorCurveDrag, EscapeCancelsAndAClickRecordsNothing) {
    const Curve b = makeCurve(CurveKind::Bezier, {Point(100, 100, 0), Point(250, 500, 0), Point(550, 500, 0), Point(700, 100, 0)});
    EditorState s = stateWith({b});
    const glm::dvec2 from = pixelOf(curveEval(b, 0.6));
    pointerDown(s, from, {});
    pointerMove(s, from + glm::dvec2(50, 50), {});
    EXPECT_NE(s.doc.curves[0], b);
    EXPECT_TRUE(gestureInProgress(s));
    cancelDrag(s);
    EXPECT_EQ(s.doc.curves[0], b);
    EXPECT_EQ(s.history.undoCount(), 0u);
    pointerDown(s, from, {});
    pointerUp(s);
    EXPECT_EQ(s.history.undoCount(), 0u);
    EXPECT_EQ(s.focus.selection.curve, 0) << "a click on the curve still selects it";
}

TEST(EditorCurveDrag, ABezierSplineMovesThePatchsHandlesAndKeepsItsJointsModes) {
    EditorState s = stateWith({chain10()});
    ASSERT_TRUE(setJointModes(s, 0, {1}, JointMode::Symmetric));
    const Curve before = s.doc.curves[0];
    const double t = 1.5;
    const glm::dvec2 from = pixelOf(curveEval(before, t));
    drag(s, from, from + glm::dvec2(10, 30));
    const Curve& c = s.doc.curves[0];
    for (size_t i : {0, 1, 3, 6, 8, 9}) EXPECT_EQ(c.points[i], before.points[i]) << i;
    EXPECT_NE(c.points[4], before.points[4]);
    EXPECT_LT(dist(c.points[2] + c.points[4], 2.0 * c.points[3]), 1e-9) << "joint 1 stays symmetric";
    EXPECT_EQ(s.history.undoCount(), 2u);
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc.curves[0], before);
}

TEST(EditorCurveDrag, AnInterpolatingCurveMovesItsNearestKnot) {
    const Curve h = makeCurve(CurveKind::Hermite, {Point(100, 100, 0), Point(400, 400, 0), Point(700, 150, 0)});
    EditorState s = stateWith({h});
    const glm::dvec2 from = pixelOf(curveEval(h, 1.3));  // nearest knot: 1 (400, 400)
    drag(s, from, from + glm::dvec2(20, 20));
    EXPECT_EQ(s.doc.curves[0].points[1], h.points[1] + Point(20, -20, 0));
    EXPECT_EQ(s.doc.curves[0].points[0], h.points[0]);
    EXPECT_EQ(s.doc.curves[0].points[2], h.points[2]);
    EXPECT_EQ(s.history.undoCount(), 1u);
}

}  // namespace
}  // namespace splinelab
