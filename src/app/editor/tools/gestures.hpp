// The gestures on the canvas as the pointer makes them: press, move, release, and one cancel. What is in progress is
// EditorState::gesture (model/gesture.hpp); each gesture's begin, step, commit and cancel are in its own file here
// (gesture_steps.hpp). Pixel coordinates are framebuffer pixels, as in ViewTransform.
#pragma once

#include <optional>
#include <utility>

#include <glm/vec2.hpp>

#include "editor/model/editor_state.hpp"

namespace splinelab {

struct Modifiers {
    bool shift = false;  // adds to the selection
    bool ctrl = false;   // snaps to the grid while dragging
    bool alt = false;    // on a bspline control point: the vertical drag sets its weight (WeightDrag)
};

// Left button down: picks a point (selects it, shift toggles it in the selection, and starts a drag of the
// selection; with Alt on a bspline's control point, a drag of its weight instead, WeightDrag), else a curve
// (selects it and grabs it: a bezier, bezier-spline or bspline is dragged by the curve itself at the picked t, see CurveDrag; an interpolating kind by its knot nearest to the press), else clears the
// point selection (the selected curve stays, so a double-click on empty canvas can append to it; Shift keeps it)
// and starts a rubber band.
void pointerDown(EditorState& s, glm::dvec2 pixel, Modifiers mods);
// Mouse moved: drags the selection (Ctrl snaps the point under the mouse to the grid) or the grabbed curve (Ctrl
// snaps the grabbed point), moves the rubber band (selecting the points inside it), or updates the hover. A
// bezier-spline's joints carry their handles, and its handles follow their joints' modes (joint_modes.hpp).
void pointerMove(EditorState& s, glm::dvec2 pixel, Modifiers mods);
// Left button up: ends the drag (a drag that moved something is one undo step) or the rubber band.
void pointerUp(EditorState& s);
// The one cancel of whatever gesture is in progress (Escape, a lost focus, undo and redo, a new document, another
// tour stop all come here): during a drag everything goes back to where it was and nothing is recorded; during a
// rubber band, the selection goes back to what it was before the press.
void cancelDrag(EditorState& s);
bool gestureInProgress(const EditorState& s);  // any gesture (a drag, a rubber band): Escape cancels it
// The rubber band's corners in framebuffer pixels (for drawing), when one is being dragged far enough to count.
std::optional<std::pair<glm::dvec2, glm::dvec2>> selectionBox(const EditorState& s);
// Every knot and control point of every visible curve (Ctrl+A); the arrow keys then nudge them all.
void selectAll(EditorState& s);
// A bezier-spline joint: curve, and joint index (points[3 joint]).
struct JointRef {
    int curve = -1;
    size_t joint = 0;
    bool operator==(const JointRef&) const = default;
};
// The bezier-spline joint whose point or handle is under the pixel (as a click would pick it), for the right-click
// menu of handle modes; it becomes the selection (the joint's point).
std::optional<JointRef> jointUnder(EditorState& s, glm::dvec2 pixel);

}  // namespace splinelab
