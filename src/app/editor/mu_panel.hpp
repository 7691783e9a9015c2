// The sidebar's mu panel: the parameter mu of the construction, Play, and what the selected curve's
// mathematics says at mu.
#pragma once

#include "editor/editor_state.hpp"

namespace splinelab {

void muPanel(EditorState& s);  // between ImGui::Begin and End of the sidebar: one collapsing header

}  // namespace splinelab
