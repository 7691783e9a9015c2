// The hook through which `splinelab render --show ui` draws the editor's panels headless.
#pragma once

#include "io/document.hpp"
#include "render/scene_style.hpp"

namespace splinelab {

// Called between ImGui::NewFrame() and ImGui::Render(), with io.DisplaySize set to the image size, a few
// frames in a row (so that auto-sized windows settle); only the last frame is drawn. The editor replaces
// the placeholder body with its real panels built from doc and style, so the picture shows what a user sees.
void drawHeadlessPanels(const Document& doc, const SceneStyle& style);

}  // namespace splinelab
