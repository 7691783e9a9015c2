// The sidebar's panel of a spline family's own parameters (Dear ImGui): catmull-rom's alpha, a natural cubic's end
// conditions, a bspline's degree, and closing any of them. The edits are curve_params.hpp's and setCurveClosed.
#pragma once

#include "editor/model/editor_state.hpp"

namespace splinelab {

// Draws the panel for s.doc.curves[curve] when it is a bspline, natural-cubic or catmull-rom; nothing otherwise.
void curveParamsPanel(EditorState& s, int curve);

}  // namespace splinelab
