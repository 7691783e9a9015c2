// The editor's window: an OpenGL 3.3 core context (GL loaded through glad) that delivers input events and
// frames to draw into. The application sees only this interface and platform/input.hpp, never GLFW.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "platform/input.hpp"

struct GLFWwindow;

namespace splinelab {

struct WindowOptions {
    std::string title = "splinelab";
    int width = 1280;   // in screen coordinates (window size); the framebuffer may be larger on high-DPI screens
    int height = 720;
    bool visible = true;
    bool vsync = true;
};

// What one turn of the main loop gets from the window.
struct WindowFrame {
    // The oldest queued events, as many as one frame can show in order (platform/input_frames.hpp); the rest wait
    // for the next frames, which then do not wait for input (inputPending).
    std::vector<InputEvent> events;
    bool inputPending = false;          // events are queued beyond these: draw the next frame at once
    bool closeRequested = false;        // the user asked to close the window; it stays open until destroyed
    glm::ivec2 framebufferSize{0, 0};   // pixels to draw into (framebuffer 0); (0, 0) while minimised
    glm::dvec2 scale{1, 1};             // framebuffer pixels per screen coordinate (2 on a typical high-DPI screen)
};

// One window per process (GLFW is initialised with the first and terminated with it).
class Window {
public:
    // Creates the window, makes its context current and loads GL. nullptr + one-line error on failure
    // (no display, no GL 3.3 core).
    static std::unique_ptr<Window> create(const WindowOptions& options, std::string& error);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Waits for input up to waitSeconds (0: only takes what has arrived), then hands over the events queued
    // since the last frame. Draw into framebuffer 0 of frame.framebufferSize, then call endFrame.
    WindowFrame beginFrame(double waitSeconds);
    void endFrame();                     // shows what was drawn (swaps the buffers)

    glm::ivec2 framebufferSize() const;  // pixels: what a RenderTarget for the default framebuffer takes
    glm::ivec2 windowSize() const;       // screen coordinates: what cursor positions are in
    glm::dvec2 framebufferScale() const; // framebufferSize / windowSize
    glm::dvec2 cursor() const;           // screen coordinates, as the last motion event left it
    void setTitle(const std::string& title);
    const std::string& glVersion() const { return version_; }

    // For src/platform only (UiContext's GLFW backend): the GLFW window behind this one.
    GLFWwindow* glfwHandle() const { return window_; }

private:
    Window() = default;
    struct Events;  // the queue GLFW's callbacks fill
    GLFWwindow* window_ = nullptr;
    std::unique_ptr<Events> events_;
    std::string version_;
};

}  // namespace splinelab
