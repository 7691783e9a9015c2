// The sidebar's File panel (Dear ImGui): the file's name with Save, Save as, Open, Export, Undo and Redo. The file buttons ask through the file dialogs (file_dialogs.hpp), so they take the EditorUi.
#pragma once

#include "editor/ui/editor_panels.hpp"

namespace splinelab {

void filePanel(EditorState& s, EditorUi& ui);

}  // namespace splinelab
