// The sidebar's Curves panel (Dear ImGui): the list (select, show or hide), the kind Add curve makes, the selected
// curve's name and Delete.
#pragma once

#include <string>

#include "editor/model/editor_state.hpp"

namespace splinelab {

struct CurvesPanel {
    int newCurveKind = 2;       // index into kAllKinds (hermite): the kind Add curve makes
    std::string renameField;    // the selected curve's name as it is typed
    int renameFieldCurve = -1;  // the curve renameField belongs to
};

void curvesPanel(EditorState& s, CurvesPanel& panel);  // between ImGui::Begin and End of the sidebar

}  // namespace splinelab
