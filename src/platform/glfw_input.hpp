// GLFW's key codes, buttons, actions and modifier bits in platform/input.hpp's vocabulary (src/platform only).
#pragma once

#include "platform/input.hpp"

struct GLFWwindow;

namespace splinelab {

Key keyFromGlfw(int key);              // GLFW_KEY_*; Key::Unknown for keys without a name here
MouseButton buttonFromGlfw(int button);  // GLFW_MOUSE_BUTTON_*
KeyAction actionFromGlfw(int action);    // GLFW_PRESS, GLFW_RELEASE, GLFW_REPEAT
InputMods modsFromGlfw(int mods);        // GLFW_MOD_* bits
InputMods modsHeld(GLFWwindow* window);  // the modifier keys down now, as GLFW last saw them

}  // namespace splinelab
