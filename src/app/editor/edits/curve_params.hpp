// The spline families' own parameters as editor edits: catmull-rom's alpha, a bspline's degree, a natural cubic's end
// conditions (closing any of them is setCurveClosed). Each is one undo step; a refusal leaves the document as it was
// and the status says why. The panel that shows them is curve_params_panel.hpp.
#pragma once

#include <optional>
#include <string_view>

#include "editor/model/editor_state.hpp"

namespace splinelab {

// Catmull-rom's three named parameterisations, the alpha slider's marks and buttons.
struct NamedAlpha {
    std::string_view name;
    double alpha;
};
inline constexpr NamedAlpha kNamedAlphas[] = {{"uniform", 0.0}, {"centripetal", 0.5}, {"chordal", 1.0}};
// "uniform" for 0, "centripetal" for 0.5, "chordal" for 1; empty for any other value.
std::string_view alphaName(double alpha);

// A catmull-rom curve's alpha: a number in [0, 1], else refused with a message.
bool setCurveAlpha(EditorState& s, int curve, double alpha);
// The same without a history step, while a slider is dragged (the drawing and picking follow); the panel ends the
// drag by putting the old value back and calling setCurveAlpha once.
bool previewCurveAlpha(EditorState& s, int curve, double alpha);

// The degrees a bspline of this many points can have: 1 .. min(kMaxBSplineDegree, points - 1) (at least 1).
int maxDegreeFor(const Curve& c);
// A bspline's degree, within 1 .. maxDegreeFor (else refused with a message). Explicit knots cannot keep their count
// (points + degree + 1), so they become the clamped uniform default and the status says so; weights are kept.
bool setCurveDegree(EditorState& s, int curve, int degree);

// A natural cubic's end condition at end 0 (start) or 1 (end): nullopt is the natural end (second derivative 0), a
// vector clamps that end to it as the first derivative dC/dt. Refused on a closed curve (it has no ends) and for a
// vector that is not finite (a 2D curve's z is ignored).
bool setEndTangent(EditorState& s, int curve, int end, std::optional<Point> tangent);
// What clamping an end would start from: the curve's present first derivative there, so that the shape does not jump.
Point presentEndDerivative(const Curve& c, int end);

}  // namespace splinelab
