// GLFW window creation with an OpenGL 3.3 core context; GLFW's errors are collected, not printed.
#include "platform/window.hpp"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace splinelab {

namespace {
std::string lastGlfwError;

void onGlfwError(int code, const char* description) {
    lastGlfwError = std::string(description ? description : "unknown error") + " (GLFW error " +
                    std::to_string(code) + ")";
}

std::string glfwFailure(const std::string& what) {
    return lastGlfwError.empty() ? what : what + ": " + lastGlfwError;
}
}  // namespace

std::unique_ptr<Window> Window::create(const WindowOptions& options, std::string& error) {
    glfwSetErrorCallback(onGlfwError);
    lastGlfwError.clear();
    if (!glfwInit()) {
        error = glfwFailure("cannot initialise GLFW (is there a display?)");
        return nullptr;
    }
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    GLFWwindow* w = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!w) {
        error = glfwFailure("cannot create an OpenGL 3.3 core window");
        glfwTerminate();
        return nullptr;
    }
    glfwMakeContextCurrent(w);
    if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress))) {
        error = "cannot load OpenGL 3.3 core functions";
        glfwDestroyWindow(w);
        glfwTerminate();
        return nullptr;
    }
    glfwSwapInterval(options.vsync ? 1 : 0);
    std::unique_ptr<Window> result(new Window);
    result->window_ = w;
    if (const GLubyte* v = glGetString(GL_VERSION)) result->version_ = reinterpret_cast<const char*>(v);
    return result;
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

glm::ivec2 Window::framebufferSize() const {
    glm::ivec2 s{0, 0};
    glfwGetFramebufferSize(window_, &s.x, &s.y);
    return s;
}

glm::ivec2 Window::windowSize() const {
    glm::ivec2 s{0, 0};
    glfwGetWindowSize(window_, &s.x, &s.y);
    return s;
}

glm::dvec2 Window::framebufferScale() const {
    const glm::ivec2 fb = framebufferSize(), ws = windowSize();
    if (ws.x <= 0 || ws.y <= 0) return {1, 1};
    return {double(fb.x) / ws.x, double(fb.y) / ws.y};
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::setShouldClose(bool value) { glfwSetWindowShouldClose(window_, value ? GLFW_TRUE : GLFW_FALSE); }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
void Window::swapBuffers() { glfwSwapBuffers(window_); }
void Window::pollEvents() { glfwPollEvents(); }
void Window::waitEvents(double timeoutSeconds) { glfwWaitEventsTimeout(timeoutSeconds); }

}  // namespace splinelab
