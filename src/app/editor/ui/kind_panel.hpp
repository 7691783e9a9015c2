// The sidebar's Kind panel (Dear ImGui): the selected curve's kind, and its conversion to another kind keeping the
// shape (exact, or greyed with the reason) or the points.
#pragma once

#include <cstdint>
#include <optional>

#include "editor/edits/kind_choice.hpp"
#include "editor/model/editor_state.hpp"

namespace splinelab {

struct KindPanel {
    // The conversion target, chosen for curve convertFor while it is of kind convertFrom (otherwise the counterpart
    // kind is offered afresh).
    int convertFor = -1;
    CurveKind convertFrom = CurveKind::Bezier;
    CurveKind convertTarget = CurveKind::Bezier;
    // What the panel offers for that target, made again only when the document or the target changes: a
    // conversion of a long curve costs its length.
    std::optional<KindChoice> kindChoice;
    std::uint64_t kindChoiceHistory = 0;
    Curve kindChoiceSketch;  // the curve's kind, flags and end points then (another document has the same history ids)
};

// The selected curve's kind and conversions; nothing when no curve is selected.
void kindPanel(EditorState& s, KindPanel& panel);

// A combo of every kind, grouped interpolating / approximating, showing `shown`; true when one was picked (the
// Curves panel's new kind uses it too).
bool kindCombo(const char* id, CurveKind shown, CurveKind& picked, float width);

}  // namespace splinelab
