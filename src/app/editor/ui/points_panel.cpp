// The Points panel: a row per point (and per hermite gradient), typed as numbers; each change one undo step.
#include "editor/ui/points_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "curves/hermite.hpp"
#include "curves/joint_modes.hpp"
#include "editor/edits/edits.hpp"
#include "editor/model/curve_edits.hpp"

namespace splinelab {

namespace {

// A bezier-spline joint's handle mode, in its row of the points table.
void jointModeCombo(EditorState& s, int ci, size_t joint) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    const JointMode now = jointModeAt(s.doc.curves[static_cast<size_t>(ci)], joint);
    if (!ImGui::BeginCombo("##mode", std::string(jointModeName(now)).c_str())) return;
    for (JointMode m : kAllJointModes)
        if (ImGui::Selectable(std::string(jointModeName(m)).c_str(), m == now) && m != now) setJointModes(s, ci, {joint}, m);
    ImGui::EndCombo();
}

// A bspline control point's weight, in its row of the points table: a curve gains weights when one is set != 1.
void weightField(EditorState& s, int ci, int i) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    double w = weightOf(s.doc.curves[static_cast<size_t>(ci)], static_cast<size_t>(i));
    if (ImGui::InputDouble("##w", &w, 0, 0, "%.6g", ImGuiInputTextFlags_EnterReturnsTrue)) setWeight(s, ci, i, w);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("weight (NURBS): a finite number > 0; Alt+drag the point to scale it");
}

}  // namespace


void pointsPanel(EditorState& s, PointsPanel&) {
    const int ci = s.focus.selection.curve;
    if (ci < 0 || ci >= static_cast<int>(s.doc.curves.size())) return;
    if (!ImGui::CollapsingHeader("Points and gradients", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const Curve& c0 = s.doc.curves[static_cast<size_t>(ci)];
    const bool hermite = c0.kind == CurveKind::Hermite;
    const int n = static_cast<int>(c0.points.size());
    const std::vector<Point> tangents = hermite ? curveTangents(c0) : std::vector<Point>{};
    const int rows = hermite ? 2 * n : n;
    if (c0.kind == CurveKind::BSpline) ImGui::TextDisabled("x, y (z) and the weight w (NURBS)");
    ImGui::BeginChild("points", ImVec2(0, std::min(rows, 10) * ImGui::GetFrameHeightWithSpacing() + 4), true);
    ImGuiListClipper clipper;  // a curve of 100,000 knots draws only the visible rows
    clipper.Begin(rows);
    while (clipper.Step()) {
        for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
            const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
            if (static_cast<int>(c.points.size()) != n) break;  // an edit changed the count: next frame
            const int i = hermite ? row / 2 : row;
            const bool handle = hermite && row % 2 == 1;
            ImGui::PushID(row);
            const PointRef ref{ci, i, handle};
            const bool selected = isSelected(s, ref);
            double v[3];
            const Point p = handle ? tangents[static_cast<size_t>(i)] : c.points[static_cast<size_t>(i)];
            v[0] = p.x, v[1] = p.y, v[2] = p.z;
            char label[32];
            std::snprintf(label, sizeof label, handle ? "P'%d" : "P%d", i);
            if (ImGui::Selectable(label, selected, 0, ImVec2(2.75f * ImGui::GetFontSize(), 0))) s.focus.selection.points = {ref};  // 44 px at 16
            ImGui::SameLine();
            const bool joint = c.kind == CurveKind::BezierSpline && i % 3 == 0;
            const bool weighted = c.kind == CurveKind::BSpline;  // the weight column (NURBS)
            ImGui::SetNextItemWidth((hermite && handle) || joint || weighted ? -90 : -1);
            if (ImGui::InputScalarN("##v", ImGuiDataType_Double, v, c.dim, nullptr, nullptr, "%.6g",
                                    ImGuiInputTextFlags_EnterReturnsTrue))
                setPoint(s, ref, Point(v[0], v[1], c.dim == 3 ? v[2] : 0.0));
            if (joint) jointModeCombo(s, ci, static_cast<size_t>(i / 3));
            if (weighted) weightField(s, ci, i);
            if (handle) {
                ImGui::SameLine();
                const bool explicitTangent =
                    static_cast<size_t>(i) < c.tangents.size() && c.tangents[static_cast<size_t>(i)].has_value();
                if (explicitTangent) {
                    if (ImGui::SmallButton("default")) setTangentDefault(s, ci, i);
                } else {
                    ImGui::TextDisabled("central");
                }
            }
            ImGui::PopID();
        }
    }
    ImGui::EndChild();
}

// The right-click menu of a bezier-spline joint (PointsPanel::jointMenu): its handle mode.
void jointModeMenu(EditorState& s, PointsPanel& panel) {
    if (panel.jointMenu) {
        ImGui::OpenPopup("joint mode");
        panel.jointMenuShown = *panel.jointMenu;
        panel.jointMenu.reset();
    }
    if (!ImGui::BeginPopup("joint mode")) return;
    const JointRef j = panel.jointMenuShown;
    if (j.curve < 0 || j.curve >= static_cast<int>(s.doc.curves.size()) ||
        s.doc.curves[static_cast<size_t>(j.curve)].kind != CurveKind::BezierSpline ||
        3 * j.joint >= s.doc.curves[static_cast<size_t>(j.curve)].points.size()) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        return;
    }
    ImGui::TextDisabled("joint %zu", j.joint);
    const JointMode now = jointModeAt(s.doc.curves[static_cast<size_t>(j.curve)], j.joint);
    for (JointMode m : kAllJointModes)
        if (ImGui::MenuItem(std::string(jointModeName(m)).c_str(), nullptr, m == now) && m != now)
            setJointModes(s, j.curve, {j.joint}, m);
    ImGui::EndPopup();
}

}  // namespace splinelab
