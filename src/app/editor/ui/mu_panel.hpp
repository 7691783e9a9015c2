// The sidebar's mu panel: the parameter mu of the construction, Play, and what the selected curve's mathematics
// says at mu, per kind (mu_readout.hpp has the numbers): Bernstein weights, Hermite basis and matrix form,
// Lagrange basis, a quadratic's or a parabola's coefficients, a bspline's basis functions and its knot ruler.
#pragma once

#include <optional>

#include "editor/model/editor_state.hpp"
#include "editor/readouts/mu_readout.hpp"

namespace splinelab {

// What the panel keeps between frames: a knot being dragged along the ruler.
struct MuPanelUi {
    std::optional<KnotDrag> knotDrag;
    double knotGrab = 0;  // the knot's value minus the value under the cursor when the drag began
};

void muPanel(EditorState& s, MuPanelUi& ui);  // between ImGui::Begin and End of the sidebar: one collapsing header

}  // namespace splinelab
