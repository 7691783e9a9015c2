// GLFW window creation with an OpenGL 3.3 core context, and GLFW's input callbacks turned into a queue of
// InputEvents (a press and its release within one frame both count). GLFW's errors are collected, not printed.
#include "platform/window.hpp"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstddef>
#include <iterator>
#include <vector>

#include "platform/glfw_input.hpp"
#include "platform/glfw_library.hpp"
#include "platform/input_frames.hpp"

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

struct Window::Events {
    std::vector<InputEvent> queue;
    // The cursor as the last motion event left it. glfwGetCursorPos asks the X server for the position now,
    // which, when a press, a move and a release arrive in one frame, is already past the press.
    glm::dvec2 cursor{0, 0};

    static Events& of(GLFWwindow* w) { return *static_cast<Events*>(glfwGetWindowUserPointer(w)); }

    // An event of the given type at the cursor, with the modifiers held now.
    static InputEvent& push(GLFWwindow* w, InputEvent::Type type) {
        Events& q = of(w);
        InputEvent e;
        e.type = type;
        e.cursor = q.cursor;
        e.mods = modsHeld(w);
        q.queue.push_back(std::move(e));
        return q.queue.back();
    }

    static void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
        InputEvent& e = push(w, InputEvent::Type::MouseButton);
        e.button = buttonFromGlfw(button);
        e.action = actionFromGlfw(action);
        e.mods = modsFromGlfw(mods);
    }
    static void onCursor(GLFWwindow* w, double x, double y) {
        of(w).cursor = {x, y};
        push(w, InputEvent::Type::CursorMove);
    }
    static void onScroll(GLFWwindow* w, double dx, double dy) { push(w, InputEvent::Type::Scroll).scroll = {dx, dy}; }
    static void onKey(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
        InputEvent& e = push(w, InputEvent::Type::Key);
        e.key = keyFromGlfw(key);
        e.action = actionFromGlfw(action);
        e.mods = modsFromGlfw(mods);
    }
    static void onChar(GLFWwindow* w, unsigned c) { push(w, InputEvent::Type::Char).codepoint = c; }
    static void onDrop(GLFWwindow* w, int count, const char** paths) {
        InputEvent& e = push(w, InputEvent::Type::Drop);
        for (int i = 0; i < count; ++i)
            if (paths[i]) e.paths.emplace_back(paths[i]);
    }
};

std::unique_ptr<Window> Window::create(const WindowOptions& options, std::string& error) {
    if (!loadGlfwLibrary(error)) return nullptr;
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
    result->events_ = std::make_unique<Events>();
    if (const GLubyte* v = glGetString(GL_VERSION)) result->version_ = reinterpret_cast<const char*>(v);

    glfwSetWindowUserPointer(w, result->events_.get());
    glfwSetMouseButtonCallback(w, Events::onMouseButton);
    glfwSetCursorPosCallback(w, Events::onCursor);
    glfwSetScrollCallback(w, Events::onScroll);
    glfwSetKeyCallback(w, Events::onKey);
    glfwSetCharCallback(w, Events::onChar);
    glfwSetDropCallback(w, Events::onDrop);
    glfwGetCursorPos(w, &result->events_->cursor.x, &result->events_->cursor.y);
    return result;
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

WindowFrame Window::beginFrame(double waitSeconds) {
    // Input still queued from a burst is the next frame's: take it now, and wait for nothing.
    if (waitSeconds > 0 && events_->queue.empty()) glfwWaitEventsTimeout(waitSeconds);
    else glfwPollEvents();
    WindowFrame frame;
    std::vector<InputEvent>& queue = events_->queue;
    const auto take = static_cast<std::ptrdiff_t>(eventsForOneFrame(queue));
    frame.events.assign(std::make_move_iterator(queue.begin()), std::make_move_iterator(queue.begin() + take));
    queue.erase(queue.begin(), queue.begin() + take);
    frame.inputPending = !queue.empty();
    if (glfwWindowShouldClose(window_)) {
        glfwSetWindowShouldClose(window_, GLFW_FALSE);
        frame.closeRequested = true;
    }
    frame.framebufferSize = framebufferSize();
    frame.scale = framebufferScale();
    return frame;
}

void Window::endFrame() { glfwSwapBuffers(window_); }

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

glm::dvec2 Window::cursor() const { return events_->cursor; }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

}  // namespace splinelab
