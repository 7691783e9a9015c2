// Dear ImGui's one set-up: its context and backends for a window (GLFW input + OpenGL3 drawing) or for an
// offscreen picture (OpenGL3 drawing only, a fixed display size, no input). Between beginFrame and endFrame
// the application calls ImGui:: itself; it never touches the backends.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>

#include "platform/input.hpp"

struct ImGuiStyle;

namespace splinelab {

class Window;

enum class UiTheme { Light, Dark };  // Dear ImGui's own light and dark colours, frames outlined

// The UI's font: DejaVu Sans (Debian's fonts-dejavu-core) at the path fontconfig knows it by; when it is not
// there, Dear ImGui's built-in bitmap font, and one line on stderr saying so.
inline constexpr const char* kUiFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr float kUiFontDefaultPixels = 16;

// Dear ImGui's style for a theme at a UI scale, built anew from a pristine ImGuiStyle: the theme's colours, frames
// outlined (FrameBorderSize 1: the light theme's fields and unchosen radio circles are white on a white dialog
// otherwise), then ScaleAllSizes(scale) (padding, spacing, rounding, scrollbar and grab sizes; borders stay 1).
// Never scaled twice: the same theme and scale give the same style whatever style came before.
void buildUiStyle(ImGuiStyle& out, UiTheme theme, float scale);

// One per process at a time (Dear ImGui's context is global). Needs the GL context it draws with current,
// from creation to destruction.
class UiContext {
public:
    // Reads the window's input through Dear ImGui's GLFW backend (beside the window's own event queue, which
    // still gets every event) and draws into the window's framebuffer. The window must outlive it. The UI follows
    // the monitor's content scale (glfwGetWindowContentScale, from Xft.dpi on X11) as the window moves: the font's
    // atlas is fontPixels times it, and uiScale() says how much larger than at scale 1 the UI is in screen
    // coordinates.
    static std::unique_ptr<UiContext> forWindow(Window& window, UiTheme theme, float fontPixels = kUiFontDefaultPixels);
    // Draws offscreen a displaySize picture (pixels, one per screen coordinate) at 60 frames a second, with no
    // input, as a window on a monitor of this content scale draws it (1: the usual monitor).
    static std::unique_ptr<UiContext> offscreen(glm::ivec2 displaySize, UiTheme theme, float fontPixels = kUiFontDefaultPixels,
                                                float contentScale = 1);
    ~UiContext();  // shuts the backends down and destroys Dear ImGui's context
    UiContext(const UiContext&) = delete;
    UiContext& operator=(const UiContext&) = delete;

    void setTheme(UiTheme theme);  // takes effect from the next frame
    // The font's size before the content scale (View > Font size); the atlas is rebuilt before the next frame.
    void setFontPixels(float pixels);
    float fontPixels() const { return appliedPixels_; }       // the atlas's size: setFontPixels x content scale
    // How much larger the UI is in screen coordinates than at content scale 1: the content scale over the
    // framebuffer's pixels per screen coordinate. On X11 and Windows (screen coordinates are pixels) it is the
    // content scale; on macOS and Wayland, whose screen coordinates are already scaled, 1. The style's sizes and
    // the font are this times their scale-1 sizes, and the editor's layout scales by it. Set by beginFrame.
    float uiScale() const { return uiScale_; }
    bool fontIsTrueType() const { return trueType_; }        // false: the built-in fallback
    // Starts a frame: ImGui:: calls may follow. The UI takes its input from events: a window's, the window frame's
    // (WindowFrame::events, the same the application handles in that frame); offscreen, a test's.
    void beginFrame(const std::vector<InputEvent>& events = {});
    void endFrame();               // ends it (ImGui::Render): its draw data waits for draw()
    bool wantsMouse() const;       // this frame: the mouse is over a Dear ImGui window (or dragging in one)
    bool wantsText() const;        // this frame: a text field has the keyboard
    // Draws the last ended frame over what framebuffer (0: the window's) of size pixels already holds.
    void draw(unsigned framebuffer, glm::ivec2 size);

private:
    UiContext() = default;
    void applyScale();  // between frames: the style and the font atlas again when the scale, theme or size changed
    void feedEvents(const std::vector<InputEvent>& events);  // before NewFrame: keys, characters, buttons, wheel
    std::array<bool, 512> keysDown_{};     // by Key, as the events left them (io.KeysDown's size)
    std::array<bool, 5> buttonsDown_{};    // by ImGuiMouseButton
    glm::dvec2 cursor_{-3.4e38, -3.4e38};  // screen coordinates, as the events left them (-FLT_MAX: none yet)
    Window* window_ = nullptr;  // nullptr: offscreen
    float wantedPixels_ = kUiFontDefaultPixels;
    float appliedPixels_ = 0;
    float contentScale_ = 1;     // the monitor's (offscreen: as asked)
    float framebufferScale_ = 1; // framebuffer pixels per screen coordinate
    float uiScale_ = 1;
    UiTheme theme_ = UiTheme::Light;
    float styledScale_ = 0;      // the uiScale_ and theme the style was built for (0: not yet)
    UiTheme styledTheme_ = UiTheme::Light;
    bool trueType_ = false;
};

}  // namespace splinelab
