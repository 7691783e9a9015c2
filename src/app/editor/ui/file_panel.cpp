// The File panel: the file's name and the buttons that save, open, export, undo and redo.
#include "editor/ui/file_panel.hpp"

#include <imgui.h>

#include "editor/edits/edits.hpp"
#include "editor/ui/file_dialogs.hpp"

namespace splinelab {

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

}  // namespace splinelab
