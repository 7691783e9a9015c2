// The editor's panels in Dear ImGui, acting on EditorState through its tools (every edit one undo step).
//
// [SECTION] Small helpers
// [SECTION] File and tour panel
// [SECTION] Curves panel
// [SECTION] Selected curve: kind, points and gradients
// [SECTION] View settings
// [SECTION] Layout: menu bar, sidebar, status bar
// [SECTION] Entry point
#include "editor/ui/editor_panels.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "curves/bezier.hpp"
#include "curves/hermite.hpp"
#include "curves/joint_modes.hpp"
#include "curves/patches.hpp"
#include "editor/readouts/cursor_readout.hpp"
#include "editor/ui/curve_params_panel.hpp"
#include "editor/ui/file_dialogs.hpp"
#include "editor/edits/kind_choice.hpp"
#include "editor/ui/mu_panel.hpp"
#include "editor/ui/shortcuts.hpp"
#include "editor/model/view.hpp"
#include "editor/tools/gestures.hpp"
#include "editor/edits/edits.hpp"
#include "editor/model/curve_edits.hpp"
#include "editor/tour/tour.hpp"
#include "editor/readouts/status_text.hpp"

namespace splinelab {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Small helpers
// ---------------------------------------------------------------------------------------------------------

namespace {

std::string curveTitle(const Curve& c, int i) {
    return (c.name.empty() ? "curve " + std::to_string(i) : c.name) + "  (" + std::string(kindName(c.kind)) + ")";
}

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

}  // namespace

void runCommand(EditorState& s, EditorUi& ui, EditorCommand command) {
    constexpr double kZoomStep = 1.25;
    switch (command) {
        case EditorCommand::None: return;
        case EditorCommand::New: requestNew(s, ui); return;
        case EditorCommand::Open: requestOpen(s, ui, ""); return;
        case EditorCommand::Save: requestSave(s, ui); return;
        case EditorCommand::SaveAs: requestSaveAs(s, ui); return;
        case EditorCommand::Export: requestExport(s, ui); return;
        case EditorCommand::Quit: requestQuit(s, ui); return;
        case EditorCommand::Undo: undo(s); return;
        case EditorCommand::Redo: redo(s); return;
        case EditorCommand::SelectAll: selectAll(s); return;
        case EditorCommand::Delete: deleteSelection(s); return;
        case EditorCommand::Fit: fitView(s); return;
        case EditorCommand::ZoomIn: zoomAt(s, s.view.canvasCentre(), kZoomStep); return;
        case EditorCommand::ZoomOut: zoomAt(s, s.view.canvasCentre(), 1 / kZoomStep); return;
        case EditorCommand::ToggleSidebar: ui.layout.sidebarVisible = !ui.layout.sidebarVisible; return;
        case EditorCommand::Play:
            s.playing = !s.playing;
            if (s.playing) s.style.layers.construction = true;
            return;
        case EditorCommand::Help: ui.helpVisible = !ui.helpVisible; return;
    }
}

namespace {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] File and tour panel
// ---------------------------------------------------------------------------------------------------------

void filePanel(EditorState& s, EditorUi& ui) {
    ImGui::TextUnformatted((s.displayName + (s.dirty() ? " *" : "")).c_str());
    if (ImGui::Button("Save")) requestSave(s, ui);
    ImGui::SameLine();
    if (ImGui::Button("Save as")) requestSaveAs(s, ui);
    ImGui::SameLine();
    if (ImGui::Button("Open")) requestOpen(s, ui, "");
    ImGui::SameLine();
    if (ImGui::Button("Export")) requestExport(s, ui);
    ImGui::BeginDisabled(!s.history.canUndo());
    if (ImGui::Button("Undo")) undo(s);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!s.history.canRedo());
    if (ImGui::Button("Redo")) redo(s);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled("%s", s.history.canUndo() ? ("last: " + s.history.undoLabel()).c_str() : "no edits");
    ImGui::SameLine();
    if (ImGui::SmallButton("?")) ui.helpVisible = !ui.helpVisible;
}

// The tour's stop and its text, at the top of the sidebar (never over the curve).
void tourSection(EditorState& s) {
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

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Curves panel
// ---------------------------------------------------------------------------------------------------------

void curvesPanel(EditorState& s, EditorUi& ui) {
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
    CurveKind newKind = kAllKinds[ui.newCurveKind];
    if (kindCombo("##newkind", newKind, newKind, ImGui::GetContentRegionAvail().x - addWidth - ImGui::GetStyle().ItemSpacing.x))
        ui.newCurveKind = static_cast<int>(std::find(std::begin(kAllKinds), std::end(kAllKinds), newKind) - std::begin(kAllKinds));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the kind of the next curve that Add curve makes");
    ImGui::SameLine();
    if (ImGui::Button("Add curve")) addCurve(s, kAllKinds[ui.newCurveKind]);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("adds a %s in an empty place of the view", kindName(kAllKinds[ui.newCurveKind]).data());
    const int sel = s.focus.selection.curve;
    if (sel < 0 || sel >= n) return;
    if (ui.renameFieldCurve != sel || (!ImGui::IsAnyItemActive() && ui.renameField != s.doc.curves[static_cast<size_t>(sel)].name)) {
        ui.renameField = s.doc.curves[static_cast<size_t>(sel)].name;
        ui.renameFieldCurve = sel;
    }
    const float deleteWidth = ImGui::CalcTextSize("Delete curve").x + 2 * ImGui::GetStyle().FramePadding.x;
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Name:");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - deleteWidth - ImGui::GetStyle().ItemSpacing.x);
    if (ImGui::InputText("##name", &ui.renameField, ImGuiInputTextFlags_EnterReturnsTrue) || ImGui::IsItemDeactivatedAfterEdit())
        renameCurve(s, sel, ui.renameField);
    ImGui::SameLine();
    if (ImGui::Button("Delete curve")) removeCurve(s, sel);
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Selected curve: kind, points and gradients
// ---------------------------------------------------------------------------------------------------------

// The curve's kind in a combo; picking another kind chooses what to convert to (at first the counterpart in the
// other group), and two labelled buttons convert:
// keeping the shape (exact, or greyed with convertKeepingShape's reason) or keeping the points (read anew).
void kindPanel(EditorState& s, EditorUi& ui, int ci) {
    const Curve& c = s.doc.curves[static_cast<size_t>(ci)];
    if (ui.convertFor != ci || ui.convertFrom != c.kind) {  // another curve, or converted: offer the counterpart
        ui.convertFor = ci;
        ui.convertFrom = c.kind;
        ui.convertTarget = counterpartKind(c.kind);
        ui.kindChoice.reset();
    }
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("Kind:");
    ImGui::SameLine();
    CurveKind picked = c.kind;
    if (kindCombo("##kind", c.kind, picked, ImGui::GetContentRegionAvail().x * 0.55f) && picked != c.kind) ui.convertTarget = picked;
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
    if (!ui.kindChoice || ui.kindChoice->target != ui.convertTarget || ui.kindChoiceHistory != s.history.currentId() ||
        !(ui.kindChoiceSketch == sketch)) {
        ui.kindChoice = kindChoice(c, ui.convertTarget);
        ui.kindChoiceHistory = s.history.currentId();
        ui.kindChoiceSketch = std::move(sketch);
    }
    const KindChoice choice = *ui.kindChoice;
    const std::string to(kindName(choice.target));
    ImGui::Text("Convert to %s:", to.c_str());
    const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
    ImGui::BeginDisabled(!choice.keepShape.possible);
    if (ImGui::Button("Keep the shape", ImVec2(half, 0))) changeKind(s, ci, choice.target, true);
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("%s", choice.keepShape.possible ? ("the same curve as a " + to + ", exactly: other points").c_str()
                                                          : choice.keepShape.reason.c_str());
    ImGui::SameLine();
    ImGui::BeginDisabled(!choice.keepPoints.possible);
    if (ImGui::Button("Keep the points", ImVec2(half, 0))) changeKind(s, ci, choice.target, false);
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

// The right-click menu of a bezier-spline joint (EditorUi::jointMenu): its handle mode.
void jointMenu(EditorState& s, EditorUi& ui) {
    if (ui.jointMenu) {
        ImGui::OpenPopup("joint mode");
        ui.jointMenuShown = *ui.jointMenu;
        ui.jointMenu.reset();
    }
    if (!ImGui::BeginPopup("joint mode")) return;
    const JointRef j = ui.jointMenuShown;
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

// A bspline control point's weight, in its row of the points table: a curve gains weights when one is set != 1.
void weightField(EditorState& s, int ci, int i) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    double w = weightOf(s.doc.curves[static_cast<size_t>(ci)], static_cast<size_t>(i));
    if (ImGui::InputDouble("##w", &w, 0, 0, "%.6g", ImGuiInputTextFlags_EnterReturnsTrue)) setWeight(s, ci, i, w);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("weight (NURBS): a finite number > 0; Alt+drag the point to scale it");
}

void pointsPanel(EditorState& s, int ci) {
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

// ---------------------------------------------------------------------------------------------------------
// [SECTION] View settings
// ---------------------------------------------------------------------------------------------------------

void viewPanel(EditorState& s) {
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


void helpWindow(EditorUi& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::Begin("Help: gestures and shortcuts", &ui.helpVisible, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    static const std::string help = shortcutsHelpText();
    ImGui::TextUnformatted(help.c_str());
    ImGui::End();
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Layout: menu bar, sidebar, status bar
// ---------------------------------------------------------------------------------------------------------

ImVec2 imvec(glm::dvec2 v) { return ImVec2(static_cast<float>(v.x), static_cast<float>(v.y)); }

// A window that is a fixed rectangle of the layout: no title, never moved, resized or brought to the front
// (the sidebar's edge and the dialogs stay above it).
bool beginFixedWindow(const char* name, const ScreenRect& r, ImGuiWindowFlags flags, ImVec2 padding, float border) {
    ImGui::SetNextWindowPos(imvec(r.min), ImGuiCond_Always);
    ImGui::SetNextWindowSize(imvec(r.size()), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(1.0f);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, border);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, padding);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
    const bool open = ImGui::Begin(name, nullptr,
                                   flags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                       ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                       ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing);
    ImGui::PopStyleVar(4);
    return open;
}

// A menu item that runs a command and shows its key from the shortcuts table.
bool commandItem(EditorState& s, EditorUi& ui, const char* label, EditorCommand command, bool enabled = true) {
    const std::string key(shortcutFor(command));
    if (!ImGui::MenuItem(label, key.empty() ? nullptr : key.c_str(), false, enabled)) return false;
    runCommand(s, ui, command);
    return true;
}

void curveMenu(EditorState& s) {
    if (ImGui::BeginMenu("Add")) {
        for (CurveKind k : kAllKinds)
            if (ImGui::MenuItem(std::string(kindName(k)).c_str())) addCurve(s, k);
        ImGui::EndMenu();
    }
    const int ci = s.focus.selection.curve;
    const bool selected = ci >= 0 && ci < static_cast<int>(s.doc.curves.size());
    if (ImGui::BeginMenu("Convert to", selected)) {
        const CurveKind current = s.doc.curves[static_cast<size_t>(ci)].kind;
        for (const bool keepShape : {true, false}) {
            if (!ImGui::BeginMenu(keepShape ? "keep the shape (exact where possible)" : "keep the points (read them anew)")) continue;
            for (CurveKind k : kAllKinds)
                if (k != current && ImGui::MenuItem(std::string(kindName(k)).c_str())) changeKind(s, ci, k, keepShape);
            ImGui::EndMenu();
        }
        ImGui::EndMenu();
    }
    const CurveKind kind = selected ? s.doc.curves[static_cast<size_t>(ci)].kind : CurveKind::Bezier;
    const bool closable = kind == CurveKind::Hermite || kind == CurveKind::BSpline || kind == CurveKind::NaturalCubic ||
                          kind == CurveKind::CatmullRom;
    const bool closed = closable && s.doc.curves[static_cast<size_t>(ci)].closed;
    if (ImGui::MenuItem(closed ? "Open the curve" : "Close the curve", nullptr, false, closable)) setCurveClosed(s, ci, !closed);
    if (ImGui::MenuItem("Insert point at mu", nullptr, false, selected)) {
        const Domain d = curveDomain(s.doc.curves[static_cast<size_t>(ci)]);
        insertAt(s, ci, d.t0 + s.focus.mu * (d.t1 - d.t0));
    }
    const bool bezier = selected && s.doc.curves[static_cast<size_t>(ci)].kind == CurveKind::Bezier;
    if (ImGui::MenuItem("Raise degree (degree elevation, the same shape)", nullptr, false, bezier)) raiseCurveDegree(s, ci);
    if (ImGui::MenuItem("Delete curve", nullptr, false, selected)) removeCurve(s, ci);
}

void menuBar(EditorState& s, EditorUi& ui) {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        commandItem(s, ui, "New", EditorCommand::New);
        commandItem(s, ui, "Open...", EditorCommand::Open);
        openRecentMenu(s, ui);
        commandItem(s, ui, "Save", EditorCommand::Save);
        commandItem(s, ui, "Save As...", EditorCommand::SaveAs);
        commandItem(s, ui, "Export...", EditorCommand::Export);
        ImGui::Separator();
        commandItem(s, ui, "Quit", EditorCommand::Quit);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        commandItem(s, ui, "Undo", EditorCommand::Undo, s.history.canUndo());
        commandItem(s, ui, "Redo", EditorCommand::Redo, s.history.canRedo());
        ImGui::Separator();
        commandItem(s, ui, "Select All", EditorCommand::SelectAll);
        commandItem(s, ui, "Delete", EditorCommand::Delete, !s.focus.selection.points.empty());
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        commandItem(s, ui, "Fit", EditorCommand::Fit);
        commandItem(s, ui, "Zoom in", EditorCommand::ZoomIn);
        commandItem(s, ui, "Zoom out", EditorCommand::ZoomOut);
        ImGui::Separator();
        for (const LayerField& f : layerFields()) ImGui::MenuItem(std::string(f.name).c_str(), nullptr, &(s.style.layers.*f.member));
        ImGui::Separator();
        if (ImGui::MenuItem("Light theme", nullptr, s.style.theme == Theme::Light)) s.style.theme = Theme::Light;
        if (ImGui::MenuItem("Dark theme", nullptr, s.style.theme == Theme::Dark)) s.style.theme = Theme::Dark;
        fontSizeMenu(ui);
        ImGui::Separator();
        const std::string sidebarKey(shortcutFor(EditorCommand::ToggleSidebar));
        ImGui::MenuItem("Sidebar", sidebarKey.c_str(), &ui.layout.sidebarVisible);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Curve")) {
        curveMenu(s);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        const std::string helpKey(shortcutFor(EditorCommand::Help));
        ImGui::MenuItem("Shortcuts", helpKey.c_str(), &ui.helpVisible);
        if (ImGui::MenuItem("About splinelab")) ui.aboutVisible = true;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void aboutWindow(EditorUi& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::Begin("About splinelab", &ui.aboutVisible, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextUnformatted("splinelab: an editor for interpolating and approximating spline curves,");
    ImGui::TextUnformatted("drawn live and exact to the number. `splinelab --help` lists the commands.");
    ImGui::End();
}

// The sidebar's left edge: dragging it sets the sidebar's width. A window of its own above the sidebar.
void sidebarEdge(EditorUi& ui) {
    const ScreenRect& r = ui.rects.sidebarEdge;
    if (!(r.size().x > 0 && r.size().y > 0)) return;
    ImGui::SetNextWindowPos(imvec(r.min), ImGuiCond_Always);
    ImGui::SetNextWindowSize(imvec(r.size()), ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
    ImGui::Begin("##sidebar-edge", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoFocusOnAppearing);
    ImGui::PopStyleVar(3);
    ImGui::InvisibleButton("##edge", imvec(r.size()));
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemActivated()) ui.edgeGrab = io.MousePos.x - r.min.x;
    if (ImGui::IsItemActive()) {
        dragSidebarEdge(ui.layout, io.MousePos.x - ui.edgeGrab, io.DisplaySize.x, ui.uiScale);
        ui.rects = layoutWindow(ui.layout, {ui.rects.menuBar.size().y, ui.rects.statusBar.size().y, ui.uiScale},
                                {io.DisplaySize.x, io.DisplaySize.y});
    }
    if (ImGui::IsItemHovered() || ImGui::IsItemActive()) {
        ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
        const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
        ImGui::GetWindowDrawList()->AddRectFilled(a, ImVec2(a.x + 2 * static_cast<float>(ui.uiScale), b.y), ImGui::GetColorU32(ImGuiCol_SeparatorHovered));
    }
    ImGui::End();
}

void sidebar(EditorState& s, EditorUi& ui) {
    const ScreenRect r = ui.rects.sidebar;
    if (!(r.size().x > 0 && r.size().y > 0)) return;
    beginFixedWindow("##sidebar", r, 0, ImGui::GetStyle().WindowPadding, 1.0f);
    if (s.tourIndex >= 0 && s.tourIndex < static_cast<int>(s.tour.size())) tourSection(s);
    filePanel(s, ui);
    curvesPanel(s, ui);
    const int ci = s.focus.selection.curve;
    if (ci >= 0 && ci < static_cast<int>(s.doc.curves.size())) {
        if (ImGui::CollapsingHeader("Kind", ImGuiTreeNodeFlags_DefaultOpen)) kindPanel(s, ui, ci);
        curveParamsPanel(s, ci);
        if (s.focus.selection.curve == ci && ci < static_cast<int>(s.doc.curves.size())) pointsPanel(s, ci);
    }
    muPanel(s, ui.mu);
    measurePanel(s, ui.measuring, ui.measure, ui.headless);
    viewPanel(s);
    ImGui::End();
    sidebarEdge(ui);
}

void statusBar(const EditorState& s, EditorUi& ui) {
    const ImGuiStyle& style = ImGui::GetStyle();
    beginFixedWindow("##statusbar", ui.rects.statusBar,
                     ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoNav,
                     ImVec2(style.FramePadding.x * 2, style.FramePadding.y), 0.0f);
    // Right-aligned: the point under the cursor (or dragged) and the cursor's world coordinates; the message
    // takes the rest, from the left.
    std::string readout = pointUnderCursorText(s);
    if (readout.empty()) {  // no point: the curve under the cursor, if any
        if (ui.readoutPixel != s.cursorPixel || !(ui.readoutView == s.view) || ui.readoutHistory != s.history.currentId() || std::get_if<PointDrag>(&s.gesture)) {
            const std::optional<CursorReadout> r = cursorReadout(s);
            ui.curveReadout = r ? readoutText(*r, s.doc.curves[static_cast<size_t>(r->curve)].dim) : "";
            ui.readoutPixel = s.cursorPixel;
            ui.readoutView = s.view;
            ui.readoutHistory = s.history.currentId();
        }
        readout = ui.curveReadout;
    }
    const std::string cursor = cursorWorldText(s);
    if (!cursor.empty()) readout += (readout.empty() ? "" : "    ") + cursor;
    const float right = ImGui::GetWindowContentRegionMax().x;
    const float readoutWidth = readout.empty() ? 0 : ImGui::CalcTextSize(readout.c_str()).x;
    if (s.status.error) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.84f, 0.19f, 0.15f, 1));
    ImGui::PushClipRect(ImGui::GetCursorScreenPos(),
                        ImVec2(ImGui::GetWindowPos().x + right - readoutWidth - ImGui::GetFontSize(), ImGui::GetWindowPos().y + ImGui::GetWindowHeight()), true);
    ImGui::TextUnformatted(s.status.text.c_str());
    ImGui::PopClipRect();
    if (s.status.error) ImGui::PopStyleColor();
    if (!readout.empty()) {
        ImGui::SameLine(std::max(0.0f, right - readoutWidth));
        ImGui::TextUnformatted(readout.c_str());
    }
    ImGui::End();
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Entry point
// ---------------------------------------------------------------------------------------------------------

void layoutEditorWindow(EditorUi& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    const double bar = ImGui::GetFrameHeight();  // Dear ImGui's main menu bar is one frame high; so is the status bar
    ui.rects = layoutWindow(ui.layout, {bar, bar, ui.uiScale}, {io.DisplaySize.x, io.DisplaySize.y});
}

PixelRect editorCanvas(const EditorUi& ui, glm::dvec2 framebufferScale) { return canvasPixels(ui.rects.canvas, framebufferScale); }

void drawEditorPanels(EditorState& s, EditorUi& ui) {
    layoutEditorWindow(ui);  // Tab may have changed it since the frame began
    menuBar(s, ui);
    sidebar(s, ui);
    statusBar(s, ui);
    if (ui.helpVisible) helpWindow(ui);
    if (ui.aboutVisible) aboutWindow(ui);
    if (!ui.headless) drawFileDialogs(s, ui);
    if (!ui.headless) jointMenu(s, ui);
    if (const auto box = selectionBox(s)) {  // the rubber band, over everything
        const ImVec2 k = ImGui::GetIO().DisplayFramebufferScale;
        const ImVec2 a(float(box->first.x) / k.x, float(box->first.y) / k.y), b(float(box->second.x) / k.x, float(box->second.y) / k.y);
        ImDrawList* draw = ImGui::GetForegroundDrawList();
        draw->AddRectFilled(a, b, IM_COL32(60, 120, 220, 40));
        draw->AddRect(a, b, IM_COL32(60, 120, 220, 220));
    }
    layoutEditorWindow(ui);  // what a drag of the sidebar's edge or the View menu changed, for this frame's canvas
}

}  // namespace splinelab
