// Input cut into frames (platform/input_frames.hpp): what Dear ImGui 1.86, reading key state once a frame, makes of
// keys typed faster than frames are drawn. The text a field ends with is fixed by the keys typed: "1234", End,
// three Backspaces, "500" is "1500", whatever the speed. Through a real (offscreen) Dear ImGui context.
#include <gtest/gtest.h>

#include <imgui.h>

#include <cctype>
#include <random>
#include <string>
#include <vector>

#include "platform/input_frames.hpp"
#include "platform/offscreen_context.hpp"
#include "platform/ui_context.hpp"

namespace splinelab {
namespace {

InputEvent keyEvent(Key key, KeyAction action, InputMods mods = {}) {
    InputEvent e;
    e.type = InputEvent::Type::Key;
    e.key = key;
    e.action = action;
    e.mods = mods;
    return e;
}
InputEvent charEvent(unsigned c) {
    InputEvent e;
    e.type = InputEvent::Type::Char;
    e.codepoint = c;
    return e;
}
InputEvent buttonEvent(MouseButton b, KeyAction action, glm::dvec2 at) {
    InputEvent e;
    e.type = InputEvent::Type::MouseButton;
    e.button = b;
    e.action = action;
    e.cursor = at;
    return e;
}

void tap(std::vector<InputEvent>& q, Key key, InputMods mods = {}) {
    q.push_back(keyEvent(key, KeyAction::Press, mods));
    q.push_back(keyEvent(key, KeyAction::Release, mods));
}

// What xdotool type sends for each character: Shift around capitals, the key, the character, the release.
void type(std::vector<InputEvent>& q, const std::string& text) {
    for (const char ch : text) {
        const bool upper = std::isupper(static_cast<unsigned char>(ch)) != 0;
        Key key = Key::Unknown;
        if (std::isalpha(static_cast<unsigned char>(ch)))
            key = static_cast<Key>(static_cast<int>(Key::A) + (std::tolower(static_cast<unsigned char>(ch)) - 'a'));
        else if (std::isdigit(static_cast<unsigned char>(ch)))
            key = static_cast<Key>(static_cast<int>(Key::Num0) + (ch - '0'));
        else if (ch == ' ') key = Key::Space;
        else if (ch == '.') key = Key::Period;
        else if (ch == '/') key = Key::Slash;
        const InputMods mods{upper, false, false, false};
        if (upper) q.push_back(keyEvent(Key::LeftShift, KeyAction::Press, mods));
        q.push_back(keyEvent(key, KeyAction::Press, mods));
        q.push_back(charEvent(static_cast<unsigned char>(ch)));
        q.push_back(keyEvent(key, KeyAction::Release, mods));
        if (upper) q.push_back(keyEvent(Key::LeftShift, KeyAction::Release, {}));
    }
}

std::vector<std::vector<InputEvent>> cutIntoFrames(std::vector<InputEvent> queue) {
    std::vector<std::vector<InputEvent>> frames;
    while (!queue.empty()) {
        const std::size_t n = eventsForOneFrame(queue);
        EXPECT_GE(n, 1u);
        frames.emplace_back(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(n));
        queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(n));
    }
    return frames;
}

// A text field in an offscreen Dear ImGui window, given the keyboard in the first frame; each element of frames
// is one frame's input; then a few idle frames. Returns the field's text.
std::string typeIntoField(const std::string& initial, const std::vector<std::vector<InputEvent>>& frames) {
    std::string error;
    const std::unique_ptr<OffscreenContext> gl = OffscreenContext::create(error);
    EXPECT_TRUE(gl) << error;
    if (!gl) return "";
    const std::unique_ptr<UiContext> ui = UiContext::offscreen({400, 200}, UiTheme::Light);
    char buffer[128] = {};
    initial.copy(buffer, sizeof buffer - 1);
    auto frame = [&](const std::vector<InputEvent>& events, bool focus) {
        ui->beginFrame(events);
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(400, 200));
        ImGui::Begin("field", nullptr, ImGuiWindowFlags_NoDecoration);
        if (focus) ImGui::SetKeyboardFocusHere();
        ImGui::InputText("##x", buffer, sizeof buffer);
        ImGui::End();
        ui->endFrame();
    };
    frame({}, true);
    frame({}, false);
    for (const std::vector<InputEvent>& f : frames) frame(f, false);
    for (int i = 0; i < 3; ++i) frame({}, false);
    return buffer;
}

// Two fields, the first given the keyboard; events cut into frames; returns both fields' texts joined by '|'.
std::string typeIntoTwoFields(const std::vector<InputEvent>& queue) {
    std::string error;
    const std::unique_ptr<OffscreenContext> gl = OffscreenContext::create(error);
    EXPECT_TRUE(gl) << error;
    if (!gl) return "";
    const std::unique_ptr<UiContext> ui = UiContext::offscreen({400, 200}, UiTheme::Light);
    char first[64] = "/tmp/a.csv", second[64] = "100";
    auto frame = [&](const std::vector<InputEvent>& events, bool focus) {
        ui->beginFrame(events);
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(400, 200));
        ImGui::Begin("fields", nullptr, ImGuiWindowFlags_NoDecoration);
        if (focus) ImGui::SetKeyboardFocusHere();
        ImGui::InputText("##first", first, sizeof first);
        ImGui::InputText("##second", second, sizeof second);
        ImGui::End();
        ui->endFrame();
    };
    frame({}, true);
    frame({}, false);
    for (const auto& f : cutIntoFrames(queue)) frame(f, false);
    for (int i = 0; i < 3; ++i) frame({}, false);
    return std::string(first) + "|" + second;
}

TEST(InputFrames, TypingRightAfterTabReachesTheNextField) {
    // Tab moves the keyboard a frame later, and a field ignores the characters of the frame it is activated in:
    // "37" typed at once after Tab went nowhere but its "7".
    std::vector<InputEvent> q;
    tap(q, Key::Tab);
    type(q, "37");
    EXPECT_EQ(typeIntoTwoFields(q), "/tmp/a.csv|37");
}

TEST(InputFrames, EveryKeyChangesAtMostOnceAFrameAndNothingIsLostOrReordered) {
    std::vector<InputEvent> q;
    tap(q, Key::End);
    for (int i = 0; i < 3; ++i) tap(q, Key::Backspace);
    type(q, "500");
    const std::vector<std::vector<InputEvent>> frames = cutIntoFrames(q);
    std::vector<InputEvent> joined;
    for (const auto& f : frames) {
        std::vector<Key> changed;
        for (const InputEvent& e : f) {
            joined.push_back(e);
            if (e.type != InputEvent::Type::Key) continue;
            for (Key k : changed) EXPECT_NE(k, e.key) << "a key changes twice in one frame";
            changed.push_back(e.key);
        }
    }
    ASSERT_EQ(joined.size(), q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
        EXPECT_EQ(joined[i].type, q[i].type) << i;
        EXPECT_EQ(joined[i].key, q[i].key) << i;
        EXPECT_EQ(joined[i].codepoint, q[i].codepoint) << i;
    }
}

TEST(InputFrames, QuickTapsInATextFieldGiveTheTypedNumber) {
    std::vector<InputEvent> q;
    tap(q, Key::End);
    for (int i = 0; i < 3; ++i) tap(q, Key::Backspace);
    type(q, "500");
    EXPECT_EQ(typeIntoField("1234", cutIntoFrames(q)), "1500");
    // What one frame-sampled frame made of it before (the bug: a tap within one frame is never seen down, and the
    // frame's characters go in before its keys), so the test above can fail.
    EXPECT_NE(typeIntoField("1234", {q}), "1500");
}

TEST(InputFrames, MixedCaseTextAtMachineSpeedKeepsTheModifiersConsistent) {
    // Shift pressed and released in the frames of the letters: an inconsistent io.KeyMods aborts in InputTextEx.
    std::vector<InputEvent> q;
    type(q, "Hello World/Path.JSON");
    EXPECT_EQ(typeIntoField("", cutIntoFrames(q)), "Hello World/Path.JSON");
}

TEST(InputFrames, CtrlASelectsAllThenTypingReplacesIt) {
    std::vector<InputEvent> q;
    const InputMods ctrl{false, true, false, false};
    q.push_back(keyEvent(Key::LeftControl, KeyAction::Press, ctrl));
    tap(q, Key::A, ctrl);
    q.push_back(keyEvent(Key::LeftControl, KeyAction::Release, {}));
    type(q, "7.25");
    EXPECT_EQ(typeIntoField("-31.5", cutIntoFrames(q)), "7.25");
}

TEST(InputFrames, RandomTypingEqualsTheTextEditedByHand) {
    // Random runs of characters, Backspaces, Home and End, against the same edits made to a std::string.
    std::mt19937 rng(20261222);
    for (int round = 0; round < 20; ++round) {
        std::string expected = "start";
        std::size_t caret = expected.size();
        std::vector<InputEvent> q;
        tap(q, Key::End);  // a field given the keyboard opens with its text selected: End leaves the caret there
        for (int step = 0; step < 30; ++step) {
            const int what = static_cast<int>(rng() % 6);
            if (what == 0) {
                tap(q, Key::Backspace);
                if (caret > 0) expected.erase(--caret, 1);
            } else if (what == 1) {
                tap(q, Key::Home);
                caret = 0;
            } else if (what == 2) {
                tap(q, Key::End);
                caret = expected.size();
            } else {
                const std::string alphabet = "aZ09.x Q";
                const std::string s(1, alphabet[rng() % alphabet.size()]);
                type(q, s);
                expected.insert(caret++, s);
            }
        }
        EXPECT_EQ(typeIntoField("start", cutIntoFrames(q)), expected) << "round " << round;
    }
}

TEST(InputFrames, AClickStartsAFrameOfItsOwnAndIsSeenWhereItHappened) {
    std::vector<InputEvent> q;
    type(q, "12");
    q.push_back(buttonEvent(MouseButton::Left, KeyAction::Press, {10, 20}));
    InputEvent move;
    move.type = InputEvent::Type::CursorMove;
    move.cursor = {50, 60};
    q.push_back(move);
    q.push_back(buttonEvent(MouseButton::Left, KeyAction::Release, {50, 60}));
    const auto frames = cutIntoFrames(q);
    // The press is the first event of its frame, and nothing after it in that frame moves the cursor.
    bool seen = false;
    for (const auto& f : frames)
        for (std::size_t i = 0; i < f.size(); ++i)
            if (f[i].type == InputEvent::Type::MouseButton && f[i].action == KeyAction::Press) {
                seen = true;
                EXPECT_EQ(i, 0u);
                EXPECT_EQ(f.size(), 1u);
            }
    EXPECT_TRUE(seen);
}

}  // namespace
}  // namespace splinelab
