// The sidebar's mu panel: the slider and Play, the patch at mu, its coefficients and its Bernstein weights.
#include "editor/mu_panel.hpp"

#include <imgui.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "curves/bezier.hpp"
#include "curves/hermite.hpp"
#include "curves/patches.hpp"

namespace splinelab {

namespace {


struct PatchAtMu {
    std::vector<Point> ctrl;  // the patch's Bezier form
    double localMu = 0;
    int index = 0, count = 0;
};

// The patch that de Casteljau's construction shows at mu in [0, 1] over the whole curve (atConstructionMu).
std::optional<PatchAtMu> patchAtMu(const Curve& c, double mu) {
    if (curveProblem(c)) return std::nullopt;
    const CurvePatches patches(c);
    if (patches.count() == 0) return std::nullopt;
    const PatchAt at = patches.atConstructionMu(mu);
    return PatchAtMu{patches.patch(at.index).ctrl, at.mu, static_cast<int>(at.index), static_cast<int>(patches.count())};
}

void coefficientsPanel(const Curve& c, double mu) {
    const std::optional<PatchAtMu> patch = patchAtMu(c, mu);
    if (!patch) return;
    std::vector<Point> P = patch->ctrl;
    while (P.size() < 4) P = bezierElevate(P);
    ImGui::Text("patch %d of %d, local mu = %.4f", patch->index + 1, patch->count, patch->localMu);
    if (P.size() != 4) {
        ImGui::TextDisabled("degree %d: not a cubic patch (no a0..a3 form)", static_cast<int>(P.size()) - 1);
        return;
    }
    // The geometry vector (P_i, P'_i, P_i+1, P'_i+1) of the patch's Hermite form: the gradients of its handles.
    const Point G[4] = {P[0], gradientFromHandle(P[0], P[1]), P[3], -gradientFromHandle(P[3], P[2])};
    const CubicCoeffs coeffs = hermitePatchCoeffs(G[0], G[1], G[2], G[3]);
    const Point A[4] = {coeffs.a0, coeffs.a1, coeffs.a2, coeffs.a3};
    const Mat4 Hinv = hermiteInverseMatrix();
    const char* gNames[4] = {"P_i", "P'_i", "P_i+1", "P'_i+1"};
    ImGui::TextUnformatted("(a0 a1 a2 a3)^T = H^-1 (P_i P'_i P_i+1 P'_i+1)^T");
    if (ImGui::BeginTable("coeffs", 9, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_BordersInnerV)) {
        for (int r = 0; r < 4; ++r) {
            ImGui::TableNextRow();
            const Point& a = A[r];
            ImGui::TableNextColumn();
            ImGui::Text("a%d =", r);
            for (int k = 0; k < 4; ++k) {
                ImGui::TableNextColumn();
                ImGui::Text("%3.0f", Hinv[static_cast<size_t>(r)][static_cast<size_t>(k)]);
            }
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(gNames[r]);
            ImGui::TableNextColumn();
            ImGui::Text("(%.4g, %.4g)", G[r].x, G[r].y);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted("->");
            ImGui::TableNextColumn();
            ImGui::Text("(%.4g, %.4g)", a.x, a.y);
        }
        ImGui::EndTable();
    }
}

void bernsteinPlot(const Curve& c, double mu) {
    const std::optional<PatchAtMu> patch = patchAtMu(c, mu);
    if (!patch) return;
    const int n = static_cast<int>(patch->ctrl.size()) - 1;
    const std::vector<double> w = bernsteinWeights(n, patch->localMu);
    ImGui::Text("Bernstein weights of degree %d at mu = %.3f (they sum to 1)", n, patch->localMu);
    const ImVec2 size(ImGui::GetContentRegionAvail().x, 110);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("bernstein", size);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), ImGui::GetColorU32(ImGuiCol_Border));
    auto at = [&](double x, double y) {
        return ImVec2(origin.x + 4 + static_cast<float>(x) * (size.x - 8), origin.y + size.y - 4 - static_cast<float>(y) * (size.y - 8));
    };
    constexpr int kSamples = 64;
    for (int i = 0; i <= n; ++i) {
        const float hue = n > 0 ? static_cast<float>(i) / (n + 1) : 0.0f;
        float r, g, b;
        ImGui::ColorConvertHSVtoRGB(hue, 0.75f, 0.8f, r, g, b);
        const ImU32 col = ImGui::GetColorU32(ImVec4(r, g, b, 1));
        ImVec2 pts[kSamples + 1];
        for (int k = 0; k <= kSamples; ++k) {
            const double x = static_cast<double>(k) / kSamples;
            pts[k] = at(x, bernsteinWeight(n, i, x));
        }
        dl->AddPolyline(pts, kSamples + 1, col, 0, 1.5f);
        dl->AddCircleFilled(at(patch->localMu, w[static_cast<size_t>(i)]), 3.5f, col);
    }
    dl->AddLine(at(patch->localMu, 0), at(patch->localMu, 1), ImGui::GetColorU32(ImGuiCol_Text), 1.0f);
    std::string values;
    for (int i = 0; i <= n && i < 12; ++i) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%sB%d=%.3f", i ? "  " : "", i, w[static_cast<size_t>(i)]);
        values += buf;
    }
    ImGui::TextWrapped("%s", values.c_str());
}

}  // namespace

void muPanel(EditorState& s) {
    if (!ImGui::CollapsingHeader("mu and de Casteljau", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const double lo = 0, hi = 1;
    ImGui::SetNextItemWidth(-70);
    ImGui::SliderScalar("##mu", ImGuiDataType_Double, &s.style.mu, &lo, &hi, "mu = %.3f");
    ImGui::SameLine();
    if (ImGui::Button(s.playing ? "Pause" : "Play", ImVec2(60, 0))) {
        s.playing = !s.playing;
        if (s.playing) s.style.layers.construction = true;
    }
    const int ci = s.style.selection.curve;
    if (ci < 0 || ci >= static_cast<int>(s.doc.curves.size())) {
        ImGui::TextDisabled("select a curve to see its patch at mu");
        return;
    }
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    if (curveProblem(c)) return;
    coefficientsPanel(c, s.style.mu);
    bernsteinPlot(c, s.style.mu);
}

}  // namespace splinelab
