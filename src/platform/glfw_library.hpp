// libglfw.so.3, loaded at run time by the first window, so that commands which never open one do not load
// GLFW (nor libX11 and the libraries behind it) at startup.
#pragma once

#include <string>

namespace splinelab {

// Loads libglfw.so.3 once per process. Call before any glfw* function (Window::create does); those are
// defined in glfw_library.cpp and forward to the loaded library. false + a one-line error if it is missing.
bool loadGlfwLibrary(std::string& error);

}  // namespace splinelab
