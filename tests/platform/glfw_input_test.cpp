// GLFW's input codes translated into platform/input.hpp's: every named key comes from exactly one GLFW key, so
// no shortcut is unreachable and none fires for two keys; buttons, actions and modifier bits keep their meaning.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <map>

#include "platform/glfw_input.hpp"

namespace splinelab {
namespace {

TEST(GlfwInput, EveryNamedKeyComesFromExactlyOneGlfwKey) {
    std::map<Key, int> source;
    for (int code = GLFW_KEY_SPACE; code <= GLFW_KEY_LAST; ++code) {
        const Key k = keyFromGlfw(code);
        if (k == Key::Unknown) continue;
        EXPECT_FALSE(source.count(k)) << "GLFW keys " << source[k] << " and " << code << " give the same Key";
        source[k] = code;
    }
    for (int k = static_cast<int>(Key::Unknown) + 1; k <= static_cast<int>(Key::Menu); ++k)
        EXPECT_TRUE(source.count(static_cast<Key>(k))) << "Key " << k << " comes from no GLFW key";
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_UNKNOWN), Key::Unknown);
}

TEST(GlfwInput, RunsOfKeysKeepTheirOrder) {
    // Letters, digits and function keys are consecutive in both numberings: the n-th maps to the n-th.
    for (int i = 0; i < 26; ++i) EXPECT_EQ(keyFromGlfw(GLFW_KEY_A + i), static_cast<Key>(static_cast<int>(Key::A) + i));
    for (int i = 0; i < 10; ++i) EXPECT_EQ(keyFromGlfw(GLFW_KEY_0 + i), static_cast<Key>(static_cast<int>(Key::Num0) + i));
    for (int i = 0; i < 12; ++i) EXPECT_EQ(keyFromGlfw(GLFW_KEY_F1 + i), static_cast<Key>(static_cast<int>(Key::F1) + i));
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_Z), Key::Z);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_F12), Key::F12);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_F13), Key::Unknown);  // beyond what a keyboard usually has
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_PAGE_DOWN), Key::PageDown);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_BACKSPACE), Key::Backspace);
}

TEST(GlfwInput, ButtonsActionsAndModifiers) {
    EXPECT_EQ(buttonFromGlfw(GLFW_MOUSE_BUTTON_LEFT), MouseButton::Left);
    EXPECT_EQ(buttonFromGlfw(GLFW_MOUSE_BUTTON_RIGHT), MouseButton::Right);
    EXPECT_EQ(buttonFromGlfw(GLFW_MOUSE_BUTTON_MIDDLE), MouseButton::Middle);
    EXPECT_EQ(buttonFromGlfw(GLFW_MOUSE_BUTTON_4), MouseButton::Other);
    EXPECT_EQ(actionFromGlfw(GLFW_PRESS), KeyAction::Press);
    EXPECT_EQ(actionFromGlfw(GLFW_RELEASE), KeyAction::Release);
    EXPECT_EQ(actionFromGlfw(GLFW_REPEAT), KeyAction::Repeat);
    for (int bits = 0; bits < 64; ++bits) {  // every combination, caps and num lock included (ignored)
        const InputMods m = modsFromGlfw(bits);
        EXPECT_EQ(m.shift, (bits & GLFW_MOD_SHIFT) != 0);
        EXPECT_EQ(m.ctrl, (bits & GLFW_MOD_CONTROL) != 0);
        EXPECT_EQ(m.alt, (bits & GLFW_MOD_ALT) != 0);
        EXPECT_EQ(m.super, (bits & GLFW_MOD_SUPER) != 0);
    }
}

}  // namespace
}  // namespace splinelab
