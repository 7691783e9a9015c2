// Cutting queued input into frames a frame-sampled reader (Dear ImGui 1.86) sees in order: see input_frames.hpp.
#include "platform/input_frames.hpp"

#include <algorithm>

namespace splinelab {

bool isModifierKey(Key key) {
    switch (key) {
        case Key::LeftShift: case Key::RightShift: case Key::LeftControl: case Key::RightControl:
        case Key::LeftAlt: case Key::RightAlt: case Key::LeftSuper: case Key::RightSuper:
            return true;
        default:
            return false;
    }
}

bool isTextActionKey(Key key, const InputMods& mods) {
    switch (key) {
        case Key::Tab: case Key::Left: case Key::Right: case Key::Up: case Key::Down: case Key::PageUp:
        case Key::PageDown: case Key::Home: case Key::End: case Key::Insert: case Key::Delete: case Key::Backspace:
        case Key::Space: case Key::Enter: case Key::Escape: case Key::KeypadEnter:
            return true;
        case Key::A: case Key::C: case Key::V: case Key::X: case Key::Y: case Key::Z:
            return mods.ctrl || mods.super;
        default:
            return false;
    }
}

namespace {
// A Ctrl, Alt or Super key: held, it makes a text field drop typed characters (Shift does not).
bool silencesCharacters(Key key) { return isModifierKey(key) && key != Key::LeftShift && key != Key::RightShift; }
}  // namespace

std::size_t eventsForOneFrame(const std::vector<InputEvent>& queue) {
    std::vector<Key> keysChanged;
    std::vector<MouseButton> buttonsChanged;
    bool typed = false;           // a character was taken
    bool actionPressed = false;   // a key a text field acts on was pressed
    bool keyboard = false;        // a key changed or a character was taken
    std::size_t n = 0;
    for (; n < queue.size(); ++n) {
        const InputEvent& e = queue[n];
        bool fits = true;
        switch (e.type) {
            case InputEvent::Type::Key: {
                if (e.action == KeyAction::Repeat) break;
                const bool press = e.action == KeyAction::Press;
                const bool action = press && isTextActionKey(e.key, e.mods);
                if (!buttonsChanged.empty()) fits = false;
                else if (std::find(keysChanged.begin(), keysChanged.end(), e.key) != keysChanged.end()) fits = false;
                else if (typed && (action || (press && silencesCharacters(e.key)))) fits = false;
                if (!fits) break;
                keysChanged.push_back(e.key);
                actionPressed = actionPressed || action;
                keyboard = true;
                // What a key press did (Tab moved the focus, Enter ended an edit) takes effect in the next frame,
                // and a text field ignores the characters of the frame it is activated in: its release ends the
                // frame, so that the characters after it reach the field it led to.
                if (!press && isTextActionKey(e.key, e.mods)) return n + 1;
                break;
            }
            case InputEvent::Type::Char:
                if (!buttonsChanged.empty() || actionPressed) fits = false;
                else typed = keyboard = true;
                break;
            case InputEvent::Type::MouseButton:
                if (keyboard || std::find(buttonsChanged.begin(), buttonsChanged.end(), e.button) != buttonsChanged.end())
                    fits = false;
                else buttonsChanged.push_back(e.button);
                break;
            case InputEvent::Type::CursorMove:
                if (!buttonsChanged.empty()) fits = false;
                break;
            case InputEvent::Type::Scroll:
            case InputEvent::Type::Drop:
                break;
        }
        if (!fits) break;
    }
    return std::max<std::size_t>(n, queue.empty() ? 0 : 1);
}

}  // namespace splinelab
