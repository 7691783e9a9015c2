// Each gesture's begin, step, commit and cancel, in one place per gesture (point_drag.cpp, curve_drag_gesture.cpp,
// weight_drag.cpp, box_select.cpp); pointer.cpp chooses among them. A step moves from where the gesture started
// (no drift); commit records one undo step when something changed; cancel puts everything back.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "editor/model/editor_state.hpp"
#include "editor/tools/gestures.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Point drag (point_drag.cpp): the selection dragged, bezier-spline joints' rules applied
// ---------------------------------------------------------------------------------------------------------

// A drag of refs with primary under the pointer; the arrow keys' nudge uses it too (edits).
PointDrag beginPointDrag(const EditorState& s, glm::dvec2 pixel, const PointRef& primary, const std::vector<PointRef>& refs);
// Moves every point of the drag to start + requested (a parabola's knots limited in x). A step that would make a
// curve invalid is not taken: the points stay where the last good step put them (false).
bool applyDragDelta(EditorState& s, PointDrag& d, const Point& requested);
// The one undo step of a finished drag: point edits, or whole curves where a default gradient became explicit.
std::vector<DocumentChange> dragChanges(const EditorState& s, const PointDrag& d);
void stepPointDrag(EditorState& s, PointDrag& d, glm::dvec2 pixel, Modifiers mods);  // Ctrl snaps the primary point
void commitPointDrag(EditorState& s, const PointDrag& d);
void cancelPointDrag(EditorState& s, const PointDrag& d);

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Curve drag (curve_drag_gesture.cpp): the curve itself, or an interpolating curve's nearest knot
// ---------------------------------------------------------------------------------------------------------

// An approximating kind grabbed at the picked t (a CurveDrag), an interpolating kind by its knot nearest to the
// press (a PointDrag of that knot alone).
Gesture beginCurveGrab(const EditorState& s, glm::dvec2 pixel, const CurveHit& hit);
void stepCurveDrag(EditorState& s, CurveDrag& g, glm::dvec2 pixel, Modifiers mods);  // Ctrl snaps the grabbed point
void commitCurveDrag(EditorState& s, CurveDrag g);
void cancelCurveDrag(EditorState& s, const CurveDrag& g);

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Weight drag (weight_drag.cpp): Alt+drag on a bspline control point
// ---------------------------------------------------------------------------------------------------------

WeightDrag beginWeightDrag(const EditorState& s, const PointRef& ref, glm::dvec2 pixel);
void stepWeightDrag(EditorState& s, WeightDrag& g, glm::dvec2 pixel);
void commitWeightDrag(EditorState& s, WeightDrag g);
void cancelWeightDrag(EditorState& s, WeightDrag g);

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Box select (box_select.cpp): the rubber band from empty canvas
// ---------------------------------------------------------------------------------------------------------

BoxSelect beginBoxSelect(EditorState& s, glm::dvec2 pixel, Modifiers mods);  // clears the points unless Shift
void stepBoxSelect(EditorState& s, BoxSelect& b, glm::dvec2 pixel);         // selects what is inside
bool boxIsBigEnough(const BoxSelect& b);                                     // else it is a click
void cancelBoxSelect(EditorState& s, const BoxSelect& b);                    // the selection before the press

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Shared by the gestures and the edits
// ---------------------------------------------------------------------------------------------------------

std::string pointsLabel(const char* verb, size_t n);  // "move 1 point", "move 3 points"
Point snapToGrid(const Point& p, double step);
bool finitePoint(const Point& p);

}  // namespace splinelab
