// The file dialogs (Open, Save as, Export, unsaved changes, recovery) and the requests that open them: each asks
// about unsaved changes first where going on would lose them.
#pragma once

#include <string>

#include "editor/ui/editor_panels.hpp"
#include "editor/model/editor_state.hpp"

namespace splinelab {

// Requests from the window's shortcuts and menus.
void requestQuit(EditorState& s, EditorUi& ui);
void requestOpen(EditorState& s, EditorUi& ui, const std::string& path);  // empty path: the Open dialog
void requestSaveAs(EditorState& s, EditorUi& ui);
void requestExport(EditorState& s, EditorUi& ui);
bool requestSave(EditorState& s, EditorUi& ui);  // Save, or Save as when the document has no file yet
void requestNew(EditorState& s, EditorUi& ui);

// A document opened or saved: it goes to the front of the recent files, which are written to ui.rememberedPath.
void rememberFile(EditorUi& ui, const std::string& path);
// File > Open Recent (a file that is no longer there is greyed) and View > Font size: menus the menu bar calls.
void openRecentMenu(EditorState& s, EditorUi& ui);
void fontSizeMenu(EditorUi& ui);

// Between ImGui::NewFrame() and ImGui::Render(): the dialog ui.files.dialog names, if any (the window only; a
// headless picture has none).
void drawFileDialogs(EditorState& s, EditorUi& ui);

}  // namespace splinelab
