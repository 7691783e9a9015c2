// The sidebar's Layers and drawing panel (Dear ImGui): every layer, the comb's scale, the tolerance, the line
// width, the theme, Fit view.
#pragma once

#include "editor/model/editor_state.hpp"

namespace splinelab {

struct ViewPanel {};  // nothing of its own: it edits the editor's style

void viewPanel(EditorState& s, ViewPanel& panel);

}  // namespace splinelab
