// The edits of the open document, each one undo step: on refusal the document is unchanged and the status says
// why. The panels, the keys and the double-click call them; tests call them directly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "curves/joint_modes.hpp"
#include "editor/model/curve_edits.hpp"
#include "editor/model/editor_state.hpp"

namespace splinelab {

bool nudgeSelection(EditorState& s, glm::dvec2 pixelDelta);   // arrow keys: moves by pixels (y down)
bool deleteSelection(EditorState& s);                         // points; selected handles reset their gradient
bool setPoint(EditorState& s, const PointRef& ref, const Point& value);  // numeric field: position or, for a
                                                                         // handle, the gradient itself
bool setTangentDefault(EditorState& s, int curve, int knot);  // back to the central difference
// A bspline control point's weight (the points table, WeightDrag): a finite number > 0, else refused with a
// message. A curve without weights gains them (all 1) when one is set to anything but 1, and loses them when every
// weight is 1 again (the same curve, non-rational).
bool setWeight(EditorState& s, int curve, int index, double weight);
// The handle mode of bezier-spline joints (joint indices: joint i is points[3i]), applied at once (setJointMode in
// joint_modes.hpp): one undo step. Refused for other kinds and when nothing would change.
bool setJointModes(EditorState& s, int curve, const std::vector<size_t>& joints, JointMode mode);
// The same for the joints of the selected points of bezier-splines (a selected handle stands for its joint): the
// keys Shift+C, Shift+S, Shift+Y, Shift+A.
bool setSelectedJointModes(EditorState& s, JointMode mode);
// Inserts a point at parameter t (see insertPointAt; clicked: where the user clicked, world units). The status
// says whether the shape was kept, and for a hermite curve by how many pixels the split patch moved.
bool insertAt(EditorState& s, int curve, double t, std::optional<Point> clicked = std::nullopt);
bool raiseCurveDegree(EditorState& s, int curve);              // bezier: degree elevation, the same shape
bool appendTo(EditorState& s, int curve, const Point& world);
bool addCurve(EditorState& s, CurveKind kind);                // a small example of the kind, centred in view
bool removeCurve(EditorState& s, int curve);
bool renameCurve(EditorState& s, int curve, const std::string& name);
bool setCurveHidden(EditorState& s, int curve, bool hidden);
// Hermite, bspline (periodic uniform: explicit knots are dropped), natural-cubic (its end tangents too) and
// catmull-rom; refused with the reason when the curve cannot be closed (too few points).
bool setCurveClosed(EditorState& s, int curve, bool closed);
// Switches a curve's kind: keepShape uses the exact conversion (refused when none exists); otherwise the same
// points are read as the other kind (counts adjusted minimally).
bool changeKind(EditorState& s, int curve, CurveKind kind, bool keepShape);
// Replaces a curve by another (a general edit, e.g. from a panel); refused when the new curve is invalid.
bool replaceCurve(EditorState& s, int curve, Curve replacement, const std::string& label);

// Double-click: on a curve inserts a point there (see insertPointAt); on empty canvas appends a point to the
// selected curve. On a point it does nothing more than the click did.
void doubleClick(EditorState& s, glm::dvec2 pixel);

// Undo and redo: a gesture in progress is cancelled first (cancelDrag), then the step is applied and told to the
// caches; the selection drops what no longer exists.
bool undo(EditorState& s);
bool redo(EditorState& s);

}  // namespace splinelab
