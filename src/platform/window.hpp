// The editor's window: a GLFW window with an OpenGL 3.3 core context, GL loaded through glad.
#pragma once

#include <memory>
#include <string>

#include <glm/vec2.hpp>

struct GLFWwindow;

namespace splinelab {

struct WindowOptions {
    std::string title = "splinelab";
    int width = 1280;   // in screen coordinates (window size); the framebuffer may be larger on high-DPI screens
    int height = 720;
    bool visible = true;
    bool vsync = true;
};

// One window per process (GLFW is initialised with the first and terminated with it). Input is read through
// the GLFWwindow* (callbacks, or Dear ImGui's GLFW backend); this class owns only creation and buffers.
class Window {
public:
    // Creates the window, makes its context current and loads GL. nullptr + one-line error on failure
    // (no display, no GL 3.3 core).
    static std::unique_ptr<Window> create(const WindowOptions& options, std::string& error);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    glm::ivec2 framebufferSize() const;  // pixels: what a RenderTarget for the default framebuffer takes
    glm::ivec2 windowSize() const;       // screen coordinates: what cursor positions are in
    glm::dvec2 framebufferScale() const; // framebufferSize / windowSize (2 on a typical high-DPI screen)
    bool shouldClose() const;
    void setShouldClose(bool value);
    void setTitle(const std::string& title);
    void swapBuffers();
    static void pollEvents();
    static void waitEvents(double timeoutSeconds);  // sleeps until an event or the timeout
    const std::string& glVersion() const { return version_; }

private:
    Window() = default;
    GLFWwindow* window_ = nullptr;
    std::string version_;
};

}  // namespace splinelab
