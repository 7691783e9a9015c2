// The editor's real panels in headless renders: an editor state built from the document and style, drawn by
// the same code as the window through an offscreen Dear ImGui (src/platform), with no interaction.
#include "editor/headless_ui.hpp"

#include "editor/editor_panels.hpp"
#include "platform/ui_context.hpp"

namespace splinelab {

void drawHeadlessPanels(const Document& doc, const SceneStyle& style, RenderTarget target) {
    const glm::ivec2 size{target.width, target.height};
    const std::unique_ptr<UiContext> imgui =
        UiContext::offscreen(size, style.theme == Theme::Dark ? UiTheme::Dark : UiTheme::Light);
    constexpr int kSettleFrames = 3;  // auto-sized windows take a couple of frames to measure themselves
    for (int frame = 0; frame < kSettleFrames; ++frame) {
        imgui->beginFrame();
        EditorState s = makeEditorState(doc, "", size);
        s.style = style;
        EditorUi ui;
        ui.headless = true;
        drawEditorPanels(s, ui);
        imgui->endFrame();
    }
    imgui->draw(target.framebuffer, size);
}

}  // namespace splinelab
