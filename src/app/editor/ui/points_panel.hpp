// The sidebar's Points panel (Dear ImGui): the selected curve's points and gradients as numbers, a bspline's
// weights, a bezier-spline joint's handle mode; and the joint's right-click menu on the canvas.
#pragma once

#include <optional>

#include "editor/model/editor_state.hpp"
#include "editor/tools/gestures.hpp"

namespace splinelab {

struct PointsPanel {
    std::optional<JointRef> jointMenu;  // a right-click on a bezier-spline joint: its handle-mode menu opens
    JointRef jointMenuShown;            // the joint whose menu is open
};

// The selected curve's points table; nothing when no curve is selected.
void pointsPanel(EditorState& s, PointsPanel& panel);
// The handle-mode menu of the joint panel.jointMenu asks for (after a right-click), while it is open.
void jointModeMenu(EditorState& s, PointsPanel& panel);

}  // namespace splinelab
