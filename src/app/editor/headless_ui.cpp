// The editor's real panels in headless renders (`splinelab render --show ui`): an editor state built from
// the document and style, drawn by the same code as the window, with no interaction.
#include "editor/headless_ui.hpp"

#include <imgui.h>

#include "editor/editor_panels.hpp"

namespace splinelab {

void drawHeadlessPanels(const Document& doc, const SceneStyle& style) {
    const ImGuiIO& io = ImGui::GetIO();
    EditorState s = makeEditorState(doc, "", {static_cast<int>(io.DisplaySize.x), static_cast<int>(io.DisplaySize.y)});
    s.style = style;
    EditorUi ui;
    ui.headless = true;
    drawEditorPanels(s, ui);
}

}  // namespace splinelab
