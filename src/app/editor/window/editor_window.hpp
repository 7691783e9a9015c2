// The editor's window: what the `splinelab [DOC]` command opens once it has loaded the document.
#pragma once

#include <string>

#include <glm/vec2.hpp>

#include "editor/model/editor_state.hpp"

namespace splinelab {

// Opens a window of windowSize (screen coordinates) on the state and runs the editor until the user quits.
// docPath names the document for its recovery copy ("" for the tour); acceptRecovery takes a crash's copy of
// unsaved changes without asking. Returns "" after a clean quit, or one line saying why the window could not run.
std::string runEditorWindow(EditorState s, glm::ivec2 windowSize, const std::string& docPath, bool acceptRecovery);

}  // namespace splinelab
