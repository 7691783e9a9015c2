// Dear ImGui's one set-up: its context and backends for a window (GLFW input + OpenGL3 drawing) or for an
// offscreen picture (OpenGL3 drawing only, a fixed display size, no input). Between beginFrame and endFrame
// the application calls ImGui:: itself; it never touches the backends.
#pragma once

#include <memory>

#include <glm/vec2.hpp>

namespace splinelab {

class Window;

enum class UiTheme { Light, Dark };  // Dear ImGui's own light and dark colours, frames outlined

// The UI's font: DejaVu Sans (Debian's fonts-dejavu-core) at the path fontconfig knows it by; when it is not
// there, Dear ImGui's built-in bitmap font, and one line on stderr saying so.
inline constexpr const char* kUiFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr float kUiFontDefaultPixels = 16;

// One per process at a time (Dear ImGui's context is global). Needs the GL context it draws with current,
// from creation to destruction.
class UiContext {
public:
    // Reads the window's input through Dear ImGui's GLFW backend (beside the window's own event queue, which
    // still gets every event) and draws into the window's framebuffer. The window must outlive it. The font is
    // fontPixels times the monitor's content scale (glfwGetWindowContentScale), followed as the window moves.
    static std::unique_ptr<UiContext> forWindow(Window& window, UiTheme theme, float fontPixels = kUiFontDefaultPixels);
    // Draws offscreen a displaySize picture (pixels, scale 1) at 60 frames a second, with no input, in the same
    // font as a window on a monitor of scale 1.
    static std::unique_ptr<UiContext> offscreen(glm::ivec2 displaySize, UiTheme theme, float fontPixels = kUiFontDefaultPixels);
    ~UiContext();  // shuts the backends down and destroys Dear ImGui's context
    UiContext(const UiContext&) = delete;
    UiContext& operator=(const UiContext&) = delete;

    void setTheme(UiTheme theme);  // takes effect from the next frame
    // The font's size before the content scale (View > Font size); the atlas is rebuilt before the next frame.
    void setFontPixels(float pixels);
    float fontPixels() const { return appliedPixels_; }       // the size drawn: setFontPixels x content scale
    bool fontIsTrueType() const { return trueType_; }        // false: the built-in fallback
    void beginFrame();             // starts a frame: ImGui:: calls may follow
    void endFrame();               // ends it (ImGui::Render): its draw data waits for draw()
    bool wantsMouse() const;       // this frame: the mouse is over a Dear ImGui window (or dragging in one)
    bool wantsText() const;        // this frame: a text field has the keyboard
    // Draws the last ended frame over what framebuffer (0: the window's) of size pixels already holds.
    void draw(unsigned framebuffer, glm::ivec2 size);

private:
    UiContext() = default;
    void applyFont();  // between frames: rebuilds the atlas when the wanted size changed
    Window* window_ = nullptr;  // nullptr: offscreen
    float wantedPixels_ = kUiFontDefaultPixels;
    float appliedPixels_ = 0;
    float contentScale_ = 1;
    bool trueType_ = false;
};

}  // namespace splinelab
