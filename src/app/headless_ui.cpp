// Placeholder for the editor's panels in headless renders: a small window listing the document's curves.
// The editor (issue 4) replaces this body with its real panels.
#include "app/headless_ui.hpp"

#include <imgui.h>

#include <string>

namespace splinelab {

void drawHeadlessPanels(const Document& doc, const SceneStyle& style) {
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_Always);
    ImGui::Begin("splinelab", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    ImGui::Text("%d curve%s", static_cast<int>(doc.curves.size()), doc.curves.size() == 1 ? "" : "s");
    for (size_t i = 0; i < doc.curves.size(); ++i) {
        const Curve& c = doc.curves[i];
        ImGui::BulletText("%s  %s (%d points)", c.name.empty() ? ("curve " + std::to_string(i)).c_str() : c.name.c_str(),
                          std::string(kindName(c.kind)).c_str(), static_cast<int>(c.points.size()));
    }
    ImGui::Separator();
    ImGui::Text("mu = %.3f", style.mu);
    ImGui::End();
}

}  // namespace splinelab
