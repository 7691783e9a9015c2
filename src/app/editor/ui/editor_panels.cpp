// The editor's frame in Dear ImGui: the menu bar, the sidebar (each panel in a file of its own), the status bar,
// help and about, and the commands that keys and menu items share (every edit one undo step).
//
// [SECTION] Commands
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
#include "editor/ui/curves_panel.hpp"
#include "editor/ui/file_panel.hpp"
#include "editor/ui/kind_panel.hpp"
#include "editor/ui/points_panel.hpp"
#include "editor/ui/view_panel.hpp"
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
// [SECTION] Commands
// ---------------------------------------------------------------------------------------------------------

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
    tourPanel(s, ui.tour);
    filePanel(s, ui);
    curvesPanel(s, ui.curves);
    const int ci = s.focus.selection.curve;
    if (ci >= 0 && ci < static_cast<int>(s.doc.curves.size())) {
        if (ImGui::CollapsingHeader("Kind", ImGuiTreeNodeFlags_DefaultOpen)) kindPanel(s, ui.kind);
        curveParamsPanel(s, ci);
        if (s.focus.selection.curve == ci && ci < static_cast<int>(s.doc.curves.size())) pointsPanel(s, ui.points);
    }
    muPanel(s, ui.mu);
    measurePanel(s, ui.measuring, ui.measure, ui.headless);
    viewPanel(s, ui.view);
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
        if (ui.statusBar.readoutPixel != s.cursorPixel || !(ui.statusBar.readoutView == s.view) || ui.statusBar.readoutHistory != s.history.currentId() || std::get_if<PointDrag>(&s.gesture)) {
            const std::optional<CursorReadout> r = cursorReadout(s);
            ui.statusBar.curveReadout = r ? readoutText(*r, s.doc.curves[static_cast<size_t>(r->curve)].dim) : "";
            ui.statusBar.readoutPixel = s.cursorPixel;
            ui.statusBar.readoutView = s.view;
            ui.statusBar.readoutHistory = s.history.currentId();
        }
        readout = ui.statusBar.curveReadout;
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
    if (!ui.headless) jointModeMenu(s, ui.points);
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
