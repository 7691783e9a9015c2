// The sidebar's Lecture tour panel (Dear ImGui), at its top: the stop, Previous and Next, the stop's text.
#pragma once

#include "editor/model/editor_state.hpp"

namespace splinelab {

struct TourPanel {};  // nothing of its own: the stops are the editor's

void tourPanel(EditorState& s, TourPanel& panel);  // nothing unless a tour is open

}  // namespace splinelab
