// The editor's window in headless renders (`splinelab render --show ui`), drawn by the same code as the window.
#pragma once

#include "io/document.hpp"
#include "render/renderer.hpp"
#include "render/scene_style.hpp"

namespace splinelab {

// Draws the editor's window as a user would see it on this document, style and focus in a window of the target's
// size: the menu bar, sidebar and status bar of the editor's layout, and the scene fitted into the canvas they
// leave (the same rule as the window's). Needs the current GL context that renderer and target belong to (an
// offscreen one). edits as for Renderer::draw.
void drawHeadlessEditor(Renderer& renderer, const Document& doc, const SceneStyle& style, const SceneFocus& focus,
                        RenderTarget target,
                        const SceneEdits* edits);

}  // namespace splinelab
