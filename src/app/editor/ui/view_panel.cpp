// The Layers and drawing panel: what the canvas shows and how, as render's options name it.
#include "editor/ui/view_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "editor/model/view.hpp"

namespace splinelab {

void viewPanel(EditorState& s, ViewPanel&) {
    if (!ImGui::CollapsingHeader("Layers and drawing")) return;
    Layers& L = s.style.layers;
    // Every layer render's --show knows, in its order (the View menu lists the same), three to a row.
    if (ImGui::BeginTable("##layers", 3)) {
        for (const LayerField& f : layerFields()) {
            ImGui::TableNextColumn();
            ImGui::Checkbox(std::string(f.name).c_str(), &(L.*f.member));
        }
        ImGui::EndTable();
    }
    if (L.comb) {  // a tooth is scale x |curvature| long: from a radius of curvature of 10^-5 to 10 views, a tenth of it
        const Box2 v = effectiveView(s.doc);
        const double side2 = std::pow(std::min(v.max.x - v.min.x, v.max.y - v.min.y), 2), lo = side2 * 1e-6, hi = side2 * 10;
        ImGui::SliderScalar("comb scale", ImGuiDataType_Double, &s.style.combScale, &lo, &hi, "%.3g", ImGuiSliderFlags_Logarithmic);
    }
    const double tlo = 0.01, thi = 5;
    ImGui::SliderScalar("tolerance px", ImGuiDataType_Double, &s.style.tolerancePx, &tlo, &thi, "%.3f",
                        ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("line width px", &s.style.lineWidthPx, 0.5f, 12.0f, "%.1f");
    int theme = s.style.theme == Theme::Dark ? 1 : 0;
    ImGui::RadioButton("light", &theme, 0);
    ImGui::SameLine();
    ImGui::RadioButton("dark", &theme, 1);
    s.style.theme = theme == 1 ? Theme::Dark : Theme::Light;
    if (ImGui::Button("Fit view (F)")) fitView(s);
}

}  // namespace splinelab
