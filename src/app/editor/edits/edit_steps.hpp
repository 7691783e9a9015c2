// How an edit of the open document becomes one undo step, shared by the edits' files.
#pragma once

#include <string>

#include "editor/model/editor_state.hpp"

namespace splinelab {

// Replaces curve ci by after and records it as one undo step named label; false (and nothing recorded) when
// nothing changes.
bool recordCurveChange(EditorState& s, int ci, Curve after, std::string label);
std::string curveLabel(const EditorState& s, int ci);  // its name, or "curve 2"

}  // namespace splinelab
