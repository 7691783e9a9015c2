// What the status bar reads out about the curve under the cursor: its parameter, point, tangent direction, curvature
// and arc length from the start (curveFactsAt in curves/measure.hpp), and the line of text that shows them.
#pragma once

#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "curves/measure.hpp"
#include "editor/model/editor_state.hpp"

namespace splinelab {

struct CursorReadout {
    int curve = -1;
    CurvePointFacts facts;
};

// The visible curve under pixel (pickCurve within the pick radius, the selected curve first) and its facts at the
// picked t; nullopt when no curve is that close. The arc length comes from the state's table of that curve
// (readoutLengths): O(its patches) once per version of the curve, then O(one piece) per call.
std::optional<CursorReadout> curveReadoutAt(const EditorState& s, glm::dvec2 pixel);
// At the cursor (s.cursorPixel); while the curve itself is dragged, the grabbed curve at its grabbed t (the point
// under the cursor, as it moves).
std::optional<CursorReadout> cursorReadout(const EditorState& s);
// One line: "curve 0  t 0.25  (120.5, 80)  tangent (0.6, 0.8)  curvature 0.0125  length 42.7" (6 significant
// digits; 3D points and tangents have three coordinates; "curvature -" where the speed vanishes).
std::string readoutText(const CursorReadout& r, int dim);

}  // namespace splinelab
