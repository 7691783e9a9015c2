// The editor's panels in headless renders (`splinelab render --show ui`), drawn by the same code as the window.
#pragma once

#include "io/document.hpp"
#include "render/renderer.hpp"
#include "render/scene_style.hpp"

namespace splinelab {

// Draws the editor's panels, as a user would see them on this document and style in a window of the target's
// size, over what target already holds. Needs the current GL context that drew target (an offscreen one).
void drawHeadlessPanels(const Document& doc, const SceneStyle& style, RenderTarget target);

}  // namespace splinelab
