// The status bar's logic (issue 11): a message that goes stale, the cursor's world coordinates, and the name and
// coordinates of the point under the cursor or being dragged.
#include <gtest/gtest.h>

#include "editor/model/editor_state.hpp"
#include "editor/model/view.hpp"
#include "editor/readouts/status_text.hpp"
#include "editor/tools/gestures.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::px;

TEST(StatusBar, AMessageIsClearedWhenStale) {
    EditorState s = test::stateWith({});
    setStatus(s, "saved");
    ageStatus(s, kStatusStaleSeconds - 0.1);
    EXPECT_EQ(s.status.text, "saved");
    ageStatus(s, 0.2);
    EXPECT_EQ(s.status.text, "");
    setStatus(s, "cannot write", true);  // an error stays longer
    ageStatus(s, kStatusStaleSeconds + 1);
    EXPECT_EQ(s.status.text, "cannot write");
    setStatus(s, "opened x");  // a new message starts its own time
    ageStatus(s, kStatusStaleSeconds - 0.1);
    EXPECT_EQ(s.status.text, "opened x");
    setStatus(s, "failed", true);
    ageStatus(s, kStatusErrorStaleSeconds + 0.1);
    EXPECT_EQ(s.status.text, "");
}

TEST(StatusBar, PointsAreNamedAsTheUserReadsThem) {
    Document doc;
    doc.curves = {makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 0)}, "arch"),
                  makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 0)})};
    EXPECT_EQ(pointName(doc, PointRef{0, 2, false}), "P2 of curve \"arch\"");
    EXPECT_EQ(pointName(doc, PointRef{1, 1, false}), "knot 1 of curve 1");
    EXPECT_EQ(pointName(doc, PointRef{1, 0, true}), "gradient of knot 0 of curve 1");
    EXPECT_EQ(pointName(doc, PointRef{1, 3, false}), "");
    EXPECT_EQ(pointName(doc, PointRef{2, 0, false}), "");
}

TEST(StatusBar, CoordinatesHaveTheDigitsAPixelResolves) {
    EXPECT_EQ(formatCoordinate(3.14159, 50), "3.14");      // a pixel is 0.02
    EXPECT_EQ(formatCoordinate(2.5, 1000), "2.500");       // 0.001
    EXPECT_EQ(formatCoordinate(123.4, 0.5), "123");        // 2 units
    EXPECT_EQ(formatCoordinate(7, 1), "7");
    EXPECT_EQ(formatCoordinate(-0.001, 50), "0");          // no -0.00
    EXPECT_EQ(formatCoordinate(-2.132e-14, 1e3), "0");
    EXPECT_EQ(formatCoordinate(-1.26, 10), "-1.3");
}

TEST(StatusBar, TheCursorsWorldCoordinatesOnTheCanvasOnly) {
    // The view [0, 800] x [0, 600] in an 800 x 600 canvas: one pixel per unit, y up.
    EditorState s = test::stateWith({});
    EXPECT_EQ(cursorWorldText(s), "");  // no cursor yet
    pointerMove(s, px(100.4, 250.2), {});
    EXPECT_EQ(cursorWorldText(s), "x 100, y 250");
    setCanvas(s, PixelRect{{0, 19}, {400, 300}});  // a smaller canvas below a menu bar, fitted again: 0.5 px/unit
    pointerMove(s, {200, 19 + 150}, {});           // its centre
    EXPECT_EQ(cursorWorldText(s), "x 400, y 300");
    pointerMove(s, {500, 100}, {});                // right of the canvas: under the sidebar
    EXPECT_EQ(cursorWorldText(s), "");
}

TEST(StatusBar, TheHoveredOrDraggedPointWithItsCoordinates) {
    EditorState s = test::stateWith({makeCurve(CurveKind::Hermite, {Point(100, 100, 0), Point(400, 400, 0), Point(700, 150, 0)}, "h")});
    EXPECT_EQ(pointUnderCursorText(s), "");
    pointerMove(s, px(401, 399), {});  // within the pick radius of knot 1
    EXPECT_EQ(pointUnderCursorText(s), "knot 1 of curve \"h\": (400, 400)");
    pointerDown(s, px(401, 399), {});
    pointerMove(s, px(431, 389), {});  // dragged by (30, -10) pixels: 1 unit per pixel
    EXPECT_EQ(pointUnderCursorText(s), "knot 1 of curve \"h\": (430, 390)");
    pointerUp(s);
    pointerMove(s, px(10, 590), {});  // far from every point
    EXPECT_EQ(pointUnderCursorText(s), "");
}

}  // namespace
}  // namespace splinelab
