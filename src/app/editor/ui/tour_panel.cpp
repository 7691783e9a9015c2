// The Lecture tour panel: the stop shown, the moves to the next and previous, and the stop's text.
#include "editor/ui/tour_panel.hpp"

#include <imgui.h>

#include "editor/tour/tour.hpp"

namespace splinelab {

// The tour's stop and its text, at the top of the sidebar (never over the curve).
void tourPanel(EditorState& s, TourPanel&) {
    if (s.tourIndex < 0 || s.tourIndex >= static_cast<int>(s.tour.size())) return;
    if (!ImGui::CollapsingHeader("Lecture tour", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::BeginDisabled(s.tourIndex == 0);
    if (ImGui::Button("< Previous")) goToTourStop(s, s.tourIndex - 1);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Text("%d / %d", s.tourIndex + 1, static_cast<int>(s.tour.size()));
    ImGui::SameLine();
    ImGui::BeginDisabled(s.tourIndex + 1 >= static_cast<int>(s.tour.size()));
    if (ImGui::Button("Next >")) goToTourStop(s, s.tourIndex + 1);
    ImGui::EndDisabled();
    const TourStop& shown = s.tour[static_cast<size_t>(s.tourIndex)];
    if (!shown.part.empty()) ImGui::TextDisabled("%s", shown.part.c_str());
    ImGui::TextWrapped("%s", shown.title.c_str());
    ImGui::Spacing();
    ImGui::TextWrapped("%s", shown.text.c_str());
    ImGui::TextDisabled("PageUp / PageDown: previous / next");
    ImGui::Spacing();
}

}  // namespace splinelab
