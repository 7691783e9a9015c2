// The Curves panel: every curve in a list, Add curve of a chosen kind, the selected curve's name and Delete.
#include "editor/ui/curves_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "editor/edits/edits.hpp"
#include "editor/ui/kind_panel.hpp"

namespace splinelab {

namespace {

std::string curveTitle(const Curve& c, int i) {
    return (c.name.empty() ? "curve " + std::to_string(i) : c.name) + "  (" + std::string(kindName(c.kind)) + ")";
}

}  // namespace

void curvesPanel(EditorState& s, CurvesPanel& panel) {
    if (!ImGui::CollapsingHeader("Curves", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const int n = static_cast<int>(s.doc.curves.size());
    const float listHeight = static_cast<float>(std::min(6, std::max(n, 1))) * ImGui::GetFrameHeightWithSpacing() -
                             ImGui::GetStyle().ItemSpacing.y + 2 * ImGui::GetStyle().WindowPadding.y;
    ImGui::BeginChild("curve list", ImVec2(0, listHeight), true);
    for (int i = 0; i < n; ++i) {
        ImGui::PushID(i);
        bool visible = !s.doc.curves[static_cast<size_t>(i)].hidden;
        if (ImGui::Checkbox("##visible", &visible)) setCurveHidden(s, i, !visible);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("show or hide");
        ImGui::SameLine();
        if (ImGui::Selectable(curveTitle(s.doc.curves[static_cast<size_t>(i)], i).c_str(), s.focus.selection.curve == i))
            selectCurve(s, i);
        ImGui::PopID();
    }
    ImGui::EndChild();
    // The new curve's kind, labelled as such, beside the button that adds it.
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("New curve:");
    ImGui::SameLine();
    const float addWidth = ImGui::CalcTextSize("Add curve").x + 2 * ImGui::GetStyle().FramePadding.x;
    CurveKind newKind = kAllKinds[panel.newCurveKind];
    if (kindCombo("##newkind", newKind, newKind, ImGui::GetContentRegionAvail().x - addWidth - ImGui::GetStyle().ItemSpacing.x))
        panel.newCurveKind = static_cast<int>(std::find(std::begin(kAllKinds), std::end(kAllKinds), newKind) - std::begin(kAllKinds));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the kind of the next curve that Add curve makes");
    ImGui::SameLine();
    if (ImGui::Button("Add curve")) addCurve(s, kAllKinds[panel.newCurveKind]);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("adds a %s in an empty place of the view", kindName(kAllKinds[panel.newCurveKind]).data());
    const int sel = s.focus.selection.curve;
    if (sel < 0 || sel >= n) return;
    if (panel.renameFieldCurve != sel || (!ImGui::IsAnyItemActive() && panel.renameField != s.doc.curves[static_cast<size_t>(sel)].name)) {
        panel.renameField = s.doc.curves[static_cast<size_t>(sel)].name;
        panel.renameFieldCurve = sel;
    }
    const float deleteWidth = ImGui::CalcTextSize("Delete curve").x + 2 * ImGui::GetStyle().FramePadding.x;
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Name:");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - deleteWidth - ImGui::GetStyle().ItemSpacing.x);
    if (ImGui::InputText("##name", &panel.renameField, ImGuiInputTextFlags_EnterReturnsTrue) || ImGui::IsItemDeactivatedAfterEdit())
        renameCurve(s, sel, panel.renameField);
    ImGui::SameLine();
    if (ImGui::Button("Delete curve")) removeCurve(s, sel);
}

}  // namespace splinelab
