// Dear ImGui's one set-up: its context and backends for a window (GLFW input + OpenGL3 drawing) or for an
// offscreen picture (OpenGL3 drawing only, a fixed display size, no input). Between beginFrame and endFrame
// the application calls ImGui:: itself; it never touches the backends.
#pragma once

#include <memory>

#include <glm/vec2.hpp>

namespace splinelab {

class Window;

enum class UiTheme { Light, Dark };  // Dear ImGui's own light and dark colours

// One per process at a time (Dear ImGui's context is global). Needs the GL context it draws with current,
// from creation to destruction.
class UiContext {
public:
    // Reads the window's input through Dear ImGui's GLFW backend (beside the window's own event queue, which
    // still gets every event) and draws into the window's framebuffer. The window must outlive it.
    static std::unique_ptr<UiContext> forWindow(Window& window, UiTheme theme);
    // Draws offscreen a displaySize picture (pixels, scale 1) at 60 frames a second, with no input.
    static std::unique_ptr<UiContext> offscreen(glm::ivec2 displaySize, UiTheme theme);
    ~UiContext();  // shuts the backends down and destroys Dear ImGui's context
    UiContext(const UiContext&) = delete;
    UiContext& operator=(const UiContext&) = delete;

    void setTheme(UiTheme theme);  // takes effect from the next frame
    void beginFrame();             // starts a frame: ImGui:: calls may follow
    void endFrame();               // ends it (ImGui::Render): its draw data waits for draw()
    bool wantsMouse() const;       // this frame: the mouse is over a Dear ImGui window (or dragging in one)
    bool wantsText() const;        // this frame: a text field has the keyboard
    // Draws the last ended frame over what framebuffer (0: the window's) of size pixels already holds.
    void draw(unsigned framebuffer, glm::ivec2 size);

private:
    UiContext() = default;
    Window* window_ = nullptr;  // nullptr: offscreen
};

}  // namespace splinelab
