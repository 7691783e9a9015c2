// The file dialogs: Open, Save as, Export, the unsaved-changes question and the recovery offer, and the
// requests (from the menu, the keys, a dropped file) that open them or ask about unsaved changes first.
#include "editor/file_dialogs.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>
#include <string>
#include <vector>

namespace splinelab {

namespace {

constexpr const char* kFormatNames[] = {"csv", "json", "svg", "obj"};
constexpr ExportFormat kFormats[] = {ExportFormat::Csv, ExportFormat::Json, ExportFormat::Svg, ExportFormat::Obj};

void openDialog(EditorUi& ui, EditorDialog d) {
    ui.dialog = d;
    ui.dialogJustOpened = true;
}

std::string withExtension(const std::string& path, const char* ext) {
    if (path.empty()) return std::string("curves.") + ext;
    return std::filesystem::path(path).replace_extension(ext).string();
}

// Runs what waited for the unsaved-changes question.
void runPending(EditorState& s, EditorUi& ui) {
    const PendingAction p = ui.pending;
    ui.pending = PendingAction::None;
    switch (p) {
        case PendingAction::Quit: ui.quitNow = true; break;
        case PendingAction::Open:
            ui.pathField = s.path;
            openDialog(ui, EditorDialog::Open);
            break;
        case PendingAction::OpenPath: openDocument(s, ui.pendingPath); break;
        case PendingAction::New: newDocument(s); break;
        case PendingAction::None: break;
    }
}


}  // namespace

void requestQuit(EditorState& s, EditorUi& ui) {
    ui.pending = PendingAction::Quit;
    if (anyTourStopDirty(s)) openDialog(ui, EditorDialog::Unsaved);
    else runPending(s, ui);
}

void requestOpen(EditorState& s, EditorUi& ui, const std::string& path) {
    ui.pending = path.empty() ? PendingAction::Open : PendingAction::OpenPath;
    ui.pendingPath = path;
    if (anyTourStopDirty(s)) openDialog(ui, EditorDialog::Unsaved);
    else runPending(s, ui);
}

void requestSaveAs(EditorState& s, EditorUi& ui) {
    ui.pathField = s.path.empty() ? (std::filesystem::current_path() / "curves.json").string() : s.path;
    openDialog(ui, EditorDialog::SaveAs);
}

void requestExport(EditorState& s, EditorUi& ui) {
    ui.pathField = withExtension(s.path, kFormatNames[ui.exportFormat]);
    openDialog(ui, EditorDialog::Export);
}

bool requestSave(EditorState& s, EditorUi& ui) {
    if (s.path.empty()) {
        requestSaveAs(s, ui);
        return false;
    }
    return saveDocument(s);
}

void requestNew(EditorState& s, EditorUi& ui) {
    ui.pending = PendingAction::New;
    if (anyTourStopDirty(s)) openDialog(ui, EditorDialog::Unsaved);
    else runPending(s, ui);
}


namespace {

bool pathDialog(const char* title, EditorUi& ui, const char* action, bool withFormat) {
    bool accepted = false;
    if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        if (withFormat) {
            for (int k = 0; k < 4; ++k) {
                if (k) ImGui::SameLine();
                if (ImGui::RadioButton(kFormatNames[k], ui.exportFormat == k)) {
                    ui.exportFormat = k;
                    ui.pathField = std::filesystem::path(ui.pathField).replace_extension(kFormatNames[k]).string();
                }
            }
        }
        if (ui.dialogJustOpened) ImGui::SetKeyboardFocusHere();
        ui.dialogJustOpened = false;
        ImGui::SetNextItemWidth(460);
        if (ImGui::InputText("##path", &ui.pathField, ImGuiInputTextFlags_EnterReturnsTrue)) accepted = true;
        if (ImGui::Button(action)) accepted = true;
        ImGui::SameLine();
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            ui.dialog = EditorDialog::None;
            ImGui::CloseCurrentPopup();
        }
        if (accepted) {
            ui.dialog = EditorDialog::None;
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
    return accepted;
}

}  // namespace

void drawFileDialogs(EditorState& s, EditorUi& ui) {
    const char* names[] = {"", "Save as", "Open", "Export", "Unsaved changes", "Recover unsaved changes"};
    const char* name = names[static_cast<int>(ui.dialog)];
    if (ui.dialog != EditorDialog::None && !ImGui::IsPopupOpen(name)) ImGui::OpenPopup(name);
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    switch (ui.dialog) {
        case EditorDialog::SaveAs:
            if (ui.saveStop >= 0) {  // one stop of the unsaved-changes list; then back to the list, or on
                if (pathDialog(name, ui, "Save", false) && saveTourStopAs(s, ui.saveStop, ui.pathField)) {
                    ui.saveStop = -1;
                    if (!editedTourStops(s).empty()) openDialog(ui, EditorDialog::Unsaved);
                    else runPending(s, ui);
                } else if (ui.dialog == EditorDialog::None) {
                    ui.saveStop = -1;
                    if (ui.pending != PendingAction::None) openDialog(ui, EditorDialog::Unsaved);
                }
                break;
            }
            if (pathDialog(name, ui, "Save", false) && saveDocumentAs(s, ui.pathField) && ui.pending != PendingAction::None)
                runPending(s, ui);
            break;
        case EditorDialog::Open:
            if (pathDialog(name, ui, "Open", false)) openDocument(s, ui.pathField);
            break;
        case EditorDialog::Export:
            if (pathDialog(name, ui, "Export", true)) exportTo(s, ui.pathField, kFormats[ui.exportFormat]);
            break;
        case EditorDialog::Unsaved:
            if (ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
                const std::vector<int> edited = editedTourStops(s);
                if (!edited.empty()) {  // the tour: every edited stop, each with its own Save
                    ImGui::TextUnformatted(edited.size() == 1 ? "This stop of the tour has unsaved edits:"
                                                              : "These stops of the tour have unsaved edits:");
                    for (int i : edited) {
                        const TourStop& t = s.tour[static_cast<size_t>(i)];
                        ImGui::PushID(i);
                        if (ImGui::Button("Save as...")) {
                            ui.saveStop = i;
                            const std::string file = std::filesystem::path(t.path.empty() ? t.sourceName : t.path).filename().string();
                            ui.pathField = t.path.empty() ? (std::filesystem::current_path() / file).string() : t.path;
                            ImGui::CloseCurrentPopup();
                            openDialog(ui, EditorDialog::SaveAs);
                        }
                        ImGui::SameLine();
                        ImGui::TextUnformatted(t.title.c_str());
                        ImGui::PopID();
                    }
                    if (ui.folderField.empty()) ui.folderField = (std::filesystem::current_path() / "splinelab-tour").string();
                    ImGui::SetNextItemWidth(360);
                    ImGui::InputText("##folder", &ui.folderField);
                    ImGui::SameLine();
                    if (ImGui::Button("Save all into this folder") && saveEditedTourStopsInto(s, ui.folderField)) {
                        ImGui::CloseCurrentPopup();
                        ui.dialog = EditorDialog::None;
                        runPending(s, ui);
                    }
                    if (ImGui::Button("Discard all")) {
                        ImGui::CloseCurrentPopup();
                        ui.dialog = EditorDialog::None;
                        runPending(s, ui);
                    }
                    ImGui::SameLine();
                    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
                        ImGui::CloseCurrentPopup();
                        ui.dialog = EditorDialog::None;
                        ui.pending = PendingAction::None;
                    }
                    ImGui::EndPopup();
                    break;
                }
                ImGui::TextUnformatted((s.displayName + " has unsaved changes.").c_str());
                if (s.dirty()) {
                    if (ImGui::Button(s.path.empty() ? "Save as..." : "Save")) {
                        ImGui::CloseCurrentPopup();
                        ui.dialog = EditorDialog::None;
                        if (s.path.empty()) requestSaveAs(s, ui);  // the pending action runs after saving
                        else if (saveDocument(s)) runPending(s, ui);
                    }
                    ImGui::SameLine();
                }
                if (ImGui::Button("Discard changes")) {
                    ImGui::CloseCurrentPopup();
                    ui.dialog = EditorDialog::None;
                    runPending(s, ui);
                }
                ImGui::SameLine();
                if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
                    ImGui::CloseCurrentPopup();
                    ui.dialog = EditorDialog::None;
                    ui.pending = PendingAction::None;
                }
                ImGui::EndPopup();
            }
            break;
        case EditorDialog::Recover:
            // No Cancel: editing on would overwrite the copy, so the user decides now. Enter recovers.
            if (ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
                ImGui::TextUnformatted(recoveryQuestion(ui.recovery).c_str());
                ImGui::TextUnformatted("The file itself is unchanged until you save.");
                const bool enter = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
                                   ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter));
                const bool recover = ImGui::Button("Recover") || enter;
                ImGui::SameLine();
                const bool discard = !recover && ImGui::Button("Discard");
                if (recover || discard) {
                    if (recover) applyRecoveries(s, ui.recovery);
                    if (discard) {
                        removeRecoveries(ui.recovery);
                        setStatus(s, ui.recovery.size() == 1 ? "discarded the recovery copy" : "discarded the recovery copies");
                    }
                    ui.recovery.clear();
                    ImGui::CloseCurrentPopup();
                    ui.dialog = EditorDialog::None;
                }
                ImGui::EndPopup();
            }
            break;
        case EditorDialog::None: break;
    }
}

}  // namespace splinelab
