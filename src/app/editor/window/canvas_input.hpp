// The window's input applied to the editor: pointer events on the canvas (pick, drag, pan, zoom, double-click)
// and the keyboard shortcuts. Events come from src/platform in its own vocabulary, not the windowing library's.
#pragma once

#include <glm/vec2.hpp>

#include "editor/ui/editor_panels.hpp"
#include "editor/model/editor_state.hpp"
#include "platform/input.hpp"

namespace splinelab {

// What the canvas remembers between events.
struct CanvasInput {
    double lastClickTime = -1;
    glm::dvec2 lastClickPixel{0, 0};
    bool leftDown = false;         // a left press that went to the canvas
    bool panning = false;
    glm::dvec2 panLast{0, 0};
    bool spaceDown = false;
};

// Whether Dear ImGui claims the input this frame (a panel under the mouse, a text field with the keys).
struct UiCapture {
    bool mouse = false;
    bool text = false;
};

constexpr double kPickRadius = 8;  // in screen coordinates; the window scales it to framebuffer pixels

// Applies one event: keys and characters to the shortcuts, drops to Open, the rest to the canvas. scale is
// framebuffer pixels per screen coordinate (the ViewTransform works in framebuffer pixels); now is in seconds.
void handleInputEvent(EditorState& s, EditorUi& ui, CanvasInput& in, const InputEvent& e, glm::dvec2 scale,
                      UiCapture capture, double now);

}  // namespace splinelab
