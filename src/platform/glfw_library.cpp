// The glfw* functions splinelab calls (its own and Dear ImGui's GLFW backend's), each forwarding to
// libglfw.so.3 loaded with dlopen: nothing links libglfw, so startup without a window does not load it.
#include "platform/glfw_library.hpp"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace splinelab {

namespace {
constexpr const char* kGlfwLibrary = "libglfw.so.3";  // Debian: libglfw3

struct GlfwLibrary {
    void* handle = nullptr;  // kept until exit: GLFW's atexit-free teardown is glfwTerminate, not dlclose
    std::string error;
};

const GlfwLibrary& glfwLibrary() {
    static const GlfwLibrary library = [] {
        GlfwLibrary lib;
        lib.handle = dlopen(kGlfwLibrary, RTLD_NOW | RTLD_LOCAL);
        if (!lib.handle) {
            const char* why = dlerror();
            lib.error = std::string("cannot load ") + kGlfwLibrary + " (Debian package libglfw3)" +
                        (why ? std::string(": ") + why : std::string());
        }
        return lib;
    }();
    return library;
}
}  // namespace

bool loadGlfwLibrary(std::string& error) {
    error = glfwLibrary().error;
    return error.empty();
}

// A glfw* call before loadGlfwLibrary succeeded, or a GLFW without the function, is a programming error.
void* glfwFunction(const char* name) {
    const GlfwLibrary& lib = glfwLibrary();
    void* fn = lib.handle ? dlsym(lib.handle, name) : nullptr;
    if (!fn) {
        const std::string why = lib.handle ? std::string(kGlfwLibrary) + " has no " + name : lib.error;
        std::fprintf(stderr, "splinelab: %s\n", why.c_str());
        std::abort();
    }
    return fn;
}

}  // namespace splinelab

// Each definition must match glfw3.h's declaration (the compiler checks it: these are extern "C").
#define SPLINELAB_GLFW_FORWARD(ret, name, params, args)                                                   \
    extern "C" ret name params {                                                                           \
        static const auto real = reinterpret_cast<decltype(&name)>(splinelab::glfwFunction(#name));        \
        return real args;                                                                                  \
    }

SPLINELAB_GLFW_FORWARD(GLFWcursor*, glfwCreateStandardCursor, (int shape), (shape))
SPLINELAB_GLFW_FORWARD(GLFWwindow*, glfwCreateWindow,
                       (int width, int height, const char* title, GLFWmonitor* monitor, GLFWwindow* share),
                       (width, height, title, monitor, share))
SPLINELAB_GLFW_FORWARD(void, glfwDefaultWindowHints, (), ())
SPLINELAB_GLFW_FORWARD(void, glfwDestroyCursor, (GLFWcursor* cursor), (cursor))
SPLINELAB_GLFW_FORWARD(void, glfwDestroyWindow, (GLFWwindow* window), (window))
SPLINELAB_GLFW_FORWARD(const char*, glfwGetClipboardString, (GLFWwindow* window), (window))
SPLINELAB_GLFW_FORWARD(void, glfwGetCursorPos, (GLFWwindow* window, double* xpos, double* ypos), (window, xpos, ypos))
SPLINELAB_GLFW_FORWARD(void, glfwGetFramebufferSize, (GLFWwindow* window, int* width, int* height),
                       (window, width, height))
SPLINELAB_GLFW_FORWARD(int, glfwGetInputMode, (GLFWwindow* window, int mode), (window, mode))
SPLINELAB_GLFW_FORWARD(const float*, glfwGetJoystickAxes, (int jid, int* count), (jid, count))
SPLINELAB_GLFW_FORWARD(const unsigned char*, glfwGetJoystickButtons, (int jid, int* count), (jid, count))
SPLINELAB_GLFW_FORWARD(int, glfwGetKey, (GLFWwindow* window, int key), (window, key))
SPLINELAB_GLFW_FORWARD(int, glfwGetMouseButton, (GLFWwindow* window, int button), (window, button))
SPLINELAB_GLFW_FORWARD(GLFWglproc, glfwGetProcAddress, (const char* procname), (procname))
SPLINELAB_GLFW_FORWARD(double, glfwGetTime, (), ())
SPLINELAB_GLFW_FORWARD(int, glfwGetWindowAttrib, (GLFWwindow* window, int attrib), (window, attrib))
SPLINELAB_GLFW_FORWARD(void, glfwGetWindowContentScale, (GLFWwindow* window, float* xscale, float* yscale),
                       (window, xscale, yscale))
SPLINELAB_GLFW_FORWARD(void, glfwGetWindowSize, (GLFWwindow* window, int* width, int* height),
                       (window, width, height))
SPLINELAB_GLFW_FORWARD(void*, glfwGetWindowUserPointer, (GLFWwindow* window), (window))
SPLINELAB_GLFW_FORWARD(int, glfwInit, (), ())
SPLINELAB_GLFW_FORWARD(void, glfwMakeContextCurrent, (GLFWwindow* window), (window))
SPLINELAB_GLFW_FORWARD(void, glfwPollEvents, (), ())
SPLINELAB_GLFW_FORWARD(GLFWcharfun, glfwSetCharCallback, (GLFWwindow* window, GLFWcharfun callback),
                       (window, callback))
SPLINELAB_GLFW_FORWARD(void, glfwSetClipboardString, (GLFWwindow* window, const char* string), (window, string))
SPLINELAB_GLFW_FORWARD(void, glfwSetCursor, (GLFWwindow* window, GLFWcursor* cursor), (window, cursor))
SPLINELAB_GLFW_FORWARD(GLFWcursorenterfun, glfwSetCursorEnterCallback,
                       (GLFWwindow* window, GLFWcursorenterfun callback),
                       (window, callback))
SPLINELAB_GLFW_FORWARD(void, glfwSetCursorPos, (GLFWwindow* window, double xpos, double ypos), (window, xpos, ypos))
SPLINELAB_GLFW_FORWARD(GLFWcursorposfun, glfwSetCursorPosCallback, (GLFWwindow* window, GLFWcursorposfun callback),
                       (window, callback))
SPLINELAB_GLFW_FORWARD(GLFWdropfun, glfwSetDropCallback, (GLFWwindow* window, GLFWdropfun callback),
                       (window, callback))
SPLINELAB_GLFW_FORWARD(GLFWerrorfun, glfwSetErrorCallback, (GLFWerrorfun callback), (callback))
SPLINELAB_GLFW_FORWARD(void, glfwSetInputMode, (GLFWwindow* window, int mode, int value), (window, mode, value))
SPLINELAB_GLFW_FORWARD(GLFWkeyfun, glfwSetKeyCallback, (GLFWwindow* window, GLFWkeyfun callback), (window, callback))
SPLINELAB_GLFW_FORWARD(GLFWmonitorfun, glfwSetMonitorCallback, (GLFWmonitorfun callback), (callback))
SPLINELAB_GLFW_FORWARD(GLFWmousebuttonfun, glfwSetMouseButtonCallback,
                       (GLFWwindow* window, GLFWmousebuttonfun callback),
                       (window, callback))
SPLINELAB_GLFW_FORWARD(GLFWscrollfun, glfwSetScrollCallback, (GLFWwindow* window, GLFWscrollfun callback),
                       (window, callback))
SPLINELAB_GLFW_FORWARD(GLFWwindowfocusfun, glfwSetWindowFocusCallback,
                       (GLFWwindow* window, GLFWwindowfocusfun callback),
                       (window, callback))
SPLINELAB_GLFW_FORWARD(void, glfwSetWindowShouldClose, (GLFWwindow* window, int value), (window, value))
SPLINELAB_GLFW_FORWARD(void, glfwSetWindowTitle, (GLFWwindow* window, const char* title), (window, title))
SPLINELAB_GLFW_FORWARD(void, glfwSetWindowUserPointer, (GLFWwindow* window, void* pointer), (window, pointer))
SPLINELAB_GLFW_FORWARD(void, glfwSwapBuffers, (GLFWwindow* window), (window))
SPLINELAB_GLFW_FORWARD(void, glfwSwapInterval, (int interval), (interval))
SPLINELAB_GLFW_FORWARD(void, glfwTerminate, (), ())
SPLINELAB_GLFW_FORWARD(void, glfwWaitEventsTimeout, (double timeout), (timeout))
SPLINELAB_GLFW_FORWARD(void, glfwWindowHint, (int hint, int value), (hint, value))
SPLINELAB_GLFW_FORWARD(int, glfwWindowShouldClose, (GLFWwindow* window), (window))

