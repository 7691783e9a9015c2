// The spline families' parameters in the sidebar, each change one undo step (curve_params.hpp, setCurveClosed).
#include "editor/ui/curve_params_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include "editor/edits/curve_params.hpp"
#include "editor/edits/edits.hpp"

namespace splinelab {

namespace {

// The alpha slider while it is dragged: the curve and its alpha at the press. The curve follows the slider live
// (previewCurveAlpha); the release makes the whole drag one undo step.
struct AlphaDrag {
    int curve = -1;
    double before = 0.5;
};
std::optional<AlphaDrag> alphaDrag;

void closedCheckbox(EditorState& s, int ci, const char* why) {
    bool closed = s.doc.curves[static_cast<size_t>(ci)].closed;
    if (ImGui::Checkbox("closed", &closed)) setCurveClosed(s, ci, closed);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", why);
}

void catmullRomParams(EditorState& s, int ci) {
    double alpha = s.doc.curves[static_cast<size_t>(ci)].alpha;
    const double lo = 0, hi = 1;
    ImGui::SetNextItemWidth(-60);
    const bool moved = ImGui::SliderScalar("alpha", ImGuiDataType_Double, &alpha, &lo, &hi, "%.3f");
    if (ImGui::IsItemActivated()) alphaDrag = AlphaDrag{ci, s.doc.curves[static_cast<size_t>(ci)].alpha};
    // The named values marked under the slider's track.
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const float grab = ImGui::GetStyle().GrabMinSize * 0.5f + ImGui::GetStyle().FramePadding.x;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (const NamedAlpha& n : kNamedAlphas) {
        const float x = a.x + grab + static_cast<float>(n.alpha) * (b.x - a.x - 2 * grab);
        dl->AddLine(ImVec2(x, b.y - 4), ImVec2(x, b.y), ImGui::GetColorU32(ImGuiCol_Text), 1.5f);
    }
    if (moved && alphaDrag && alphaDrag->curve == ci) previewCurveAlpha(s, ci, alpha);
    if (ImGui::IsItemDeactivated() && alphaDrag) {
        const AlphaDrag d = *alphaDrag;
        alphaDrag.reset();
        if (d.curve == ci) {
            const double now = s.doc.curves[static_cast<size_t>(ci)].alpha;
            previewCurveAlpha(s, ci, d.before);  // back, so that the release is one step from before to now
            setCurveAlpha(s, ci, now);
        }
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("knot intervals |P(k+1) - P(k)|^alpha: 0 uniform, 0.5 centripetal (no cusps or loops inside a "
                          "segment), 1 chordal");
    const double current = s.doc.curves[static_cast<size_t>(ci)].alpha;
    for (const NamedAlpha& n : kNamedAlphas) {
        if (&n != &kNamedAlphas[0]) ImGui::SameLine();
        const bool on = current == n.alpha;
        if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
        char label[48];
        std::snprintf(label, sizeof label, "%s %g", std::string(n.name).c_str(), n.alpha);
        if (ImGui::Button(label)) setCurveAlpha(s, ci, n.alpha);
        if (on) ImGui::PopStyleColor();
    }
    closedCheckbox(s, ci, "wrap around: the segment from the last knot back to the first (at least 3 knots)");
}

// One end of a natural cubic: natural (second derivative 0) or clamped to a typed first derivative.
void naturalEnd(EditorState& s, int ci, int end) {
    ImGui::PushID(end);
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    const std::optional<Point> tangent = c.endTangents[static_cast<size_t>(end)];
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(end == 0 ? "start" : "end  ");
    ImGui::SameLine();
    if (ImGui::RadioButton("natural", !tangent) && tangent) setEndTangent(s, ci, end, std::nullopt);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("second derivative zero at this end");
    ImGui::SameLine();
    if (ImGui::RadioButton("clamped", tangent.has_value()) && !tangent)
        setEndTangent(s, ci, end, presentEndDerivative(c, end));  // from the present slope: the shape does not jump
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("this first derivative dC/dt at the end (type it, Enter)");
    const Curve& now = s.doc.curves[static_cast<size_t>(ci)];
    if (const std::optional<Point> t = now.endTangents[static_cast<size_t>(end)]) {
        double v[3] = {t->x, t->y, t->z};
        ImGui::SetNextItemWidth(-50);
        if (ImGui::InputScalarN("dC/dt", ImGuiDataType_Double, v, now.dim, nullptr, nullptr, "%.6g",
                                ImGuiInputTextFlags_EnterReturnsTrue))
            setEndTangent(s, ci, end, Point(v[0], v[1], v[2]));
    }
    ImGui::PopID();
}

void naturalCubicParams(EditorState& s, int ci) {
    if (s.doc.curves[static_cast<size_t>(ci)].closed) {
        ImGui::TextDisabled("closed: periodic, C2 all round (no ends)");
    } else {
        naturalEnd(s, ci, 0);
        naturalEnd(s, ci, 1);
    }
    closedCheckbox(s, ci, "the periodic C2 spline through the knots (at least 3); a closed curve has no end conditions");
}

void bsplineParams(EditorState& s, int ci) {
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    int degree = c.degree;
    const int most = maxDegreeFor(c);
    ImGui::SetNextItemWidth(7.5f * ImGui::GetFontSize());  // 120 px at the default 16 px font, scale 1
    if (ImGui::InputInt("degree", &degree, 1, 1, ImGuiInputTextFlags_EnterReturnsTrue)) {
        degree = std::clamp(degree, 1, most);  // kept valid against the point count
        setCurveDegree(s, ci, degree);
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("1 to %d for %zu control points (at most %d): C%d at simple knots", most, c.points.size(),
                          kMaxBSplineDegree, degree - 1);
    ImGui::SameLine();
    const Curve& now = s.doc.curves[static_cast<size_t>(ci)];
    ImGui::TextDisabled("(1..%d)%s", most, now.weights.empty() ? "" : "  NURBS");
    closedCheckbox(s, ci, "the periodic uniform B-spline: P(i mod m), knots u_i = i - p (explicit knots are dropped)");
}

}  // namespace

void curveParamsPanel(EditorState& s, int ci) {
    if (ci < 0 || ci >= static_cast<int>(s.doc.curves.size())) return;
    void (*params)(EditorState&, int) = nullptr;
    switch (s.doc.curves[static_cast<size_t>(ci)].kind) {
        case CurveKind::CatmullRom: params = catmullRomParams; break;
        case CurveKind::NaturalCubic: params = naturalCubicParams; break;
        case CurveKind::BSpline: params = bsplineParams; break;
        // No parameters panel (a hermite has its closed box beside its kind).
        case CurveKind::Bezier:
        case CurveKind::BezierSpline:
        case CurveKind::Hermite:
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
        case CurveKind::Polynomial: return;
    }
    if (!ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::PushID("curve params");
    params(s, ci);
    ImGui::PopID();
}

}  // namespace splinelab
