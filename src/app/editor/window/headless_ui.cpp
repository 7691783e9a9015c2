// The editor's real window in headless renders: an editor state built from the document and style, laid out and
// drawn by the same code as the window through an offscreen Dear ImGui (src/platform), with no interaction.
#include "editor/files/document_files.hpp"
#include "editor/model/view.hpp"
#include "editor/ui/editor_panels.hpp"
#include "editor/window/headless_ui.hpp"
#include "platform/ui_context.hpp"

namespace splinelab {

void drawHeadlessEditor(Renderer& renderer, const Document& doc, const SceneStyle& style, const SceneFocus& focus,
                        RenderTarget target,
                        const SceneEdits* edits) {
    const glm::ivec2 size{target.width, target.height};
    const std::unique_ptr<UiContext> imgui =
        UiContext::offscreen(size, style.theme == Theme::Dark ? UiTheme::Dark : UiTheme::Light);
    EditorState s = makeEditorState(doc, "", size);
    s.style = style;
    s.focus = focus;
    EditorUi ui;
    ui.headless = true;
    constexpr int kSettleFrames = 3;  // auto-sized windows take a couple of frames to measure themselves
    for (int frame = 0; frame < kSettleFrames; ++frame) {
        imgui->beginFrame();
        layoutEditorWindow(ui);
        setCanvas(s, editorCanvas(ui, {1, 1}));  // offscreen: one pixel per screen coordinate
        drawEditorPanels(s, ui);
        imgui->endFrame();
    }
    renderer.draw(doc.curves, s.view, s.style, s.focus, target, edits);
    imgui->draw(target.framebuffer, size);
}

}  // namespace splinelab
