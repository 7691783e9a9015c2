// The Kind panel: the selected curve's kind in a combo of every kind, and the two conversions to the kind picked.
#include "editor/ui/kind_panel.hpp"

#include <imgui.h>

#include "editor/edits/edits.hpp"

namespace splinelab {

// A combo of every kind, grouped interpolating / approximating, showing `shown`; true when one was picked.
bool kindCombo(const char* id, CurveKind shown, CurveKind& picked, float width) {
    ImGui::SetNextItemWidth(width);
    if (!ImGui::BeginCombo(id, kindName(shown).data(), ImGuiComboFlags_HeightLargest)) return false;  // all nine, no scrolling
    bool chosen = false;
    for (const KindGroup& g : kindGroups()) {
        ImGui::TextDisabled("%s", std::string(g.name).c_str());
        for (CurveKind k : g.kinds) {
            ImGui::Indent(8);
            if (ImGui::Selectable(kindName(k).data(), k == shown)) {
                picked = k;
                chosen = true;
            }
            ImGui::Unindent(8);
        }
    }
    ImGui::EndCombo();
    return chosen;
}

// The curve's kind in a combo; picking another kind chooses what to convert to (at first the counterpart in the
// other group), and two labelled buttons convert:
// keeping the shape (exact, or greyed with convertKeepingShape's reason) or keeping the points (read anew).
void kindPanel(EditorState& s, KindPanel& panel) {
    const int ci = s.focus.selection.curve;
    if (ci < 0 || ci >= static_cast<int>(s.doc.curves.size())) return;
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    if (panel.convertFor != ci || panel.convertFrom != c.kind) {  // another curve, or converted: offer the counterpart
        panel.convertFor = ci;
        panel.convertFrom = c.kind;
        panel.convertTarget = counterpartKind(c.kind);
        panel.kindChoice.reset();
    }
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Kind:");
    ImGui::SameLine();
    CurveKind picked = c.kind;
    if (kindCombo("##kind", c.kind, picked, ImGui::GetContentRegionAvail().x * 0.55f) && picked != c.kind) panel.convertTarget = picked;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the curve's kind: pick another to choose what it converts to");
    ImGui::SameLine();
    ImGui::TextDisabled("%s", isInterpolating(c.kind) ? "interpolating" : "approximating");
    Curve sketch;  // what tells this curve from another of the same history id, in O(1)
    sketch.kind = c.kind;
    sketch.closed = c.closed;
    sketch.degree = c.degree;
    sketch.alpha = c.alpha;
    sketch.points = {Point(double(c.points.size()), double(c.knots.size()), double(c.weights.size()))};
    if (!c.points.empty()) sketch.points.insert(sketch.points.end(), {c.points.front(), c.points.back()});
    if (!panel.kindChoice || panel.kindChoice->target != panel.convertTarget || panel.kindChoiceHistory != s.history.currentId() ||
        !(panel.kindChoiceSketch == sketch)) {
        panel.kindChoice = kindChoice(c, panel.convertTarget);
        panel.kindChoiceHistory = s.history.currentId();
        panel.kindChoiceSketch = std::move(sketch);
    }
    const KindChoice choice = *panel.kindChoice;
    const std::string to(kindName(choice.target));
    ImGui::Text("Convert to %s:", to.c_str());
    const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
    // Each button acts on a first click only: after it converts, the panel offers the new kind's counterpart, and
    // the second click of a double-click would convert again (issue 24, item 6).
    const bool firstClick = ImGui::GetIO().MouseClickedLastCount[ImGuiMouseButton_Left] < 2;
    ImGui::BeginDisabled(!choice.keepShape.possible);
    if (ImGui::Button("Keep the shape", ImVec2(half, 0)) && firstClick) changeKind(s, ci, choice.target, true);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", choice.keepShape.possible ? ("the same curve as a " + to + ", exactly: other points").c_str()
                                                          : choice.keepShape.reason.c_str());
    ImGui::SameLine();
    ImGui::BeginDisabled(!choice.keepPoints.possible);
    if (ImGui::Button("Keep the points", ImVec2(half, 0)) && firstClick) changeKind(s, ci, choice.target, false);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", choice.keepPoints.possible ? ("the same points read as a " + to + ": the curve changes").c_str()
                                                           : choice.keepPoints.reason.c_str());
    if (!choice.keepShape.possible && choice.target != c.kind) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextDisabled("%s", choice.keepShape.reason.c_str());
        ImGui::PopTextWrapPos();
    }
    if (s.doc.curves[static_cast<size_t>(ci)].kind == CurveKind::Bezier && ImGui::Button("Raise degree (same shape)"))
        raiseCurveDegree(s, ci);
    if (s.doc.curves[static_cast<size_t>(ci)].kind == CurveKind::Hermite) {
        bool closed = s.doc.curves[static_cast<size_t>(ci)].closed;
        if (ImGui::Checkbox("closed", &closed)) setCurveClosed(s, ci, closed);
    }
}

}  // namespace splinelab
