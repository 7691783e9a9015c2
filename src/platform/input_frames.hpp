// How queued input is cut into frames so that Dear ImGui 1.86, which reads key and button state once a frame,
// sees every press and release, in order, however fast they came (synthesized input, remote desktops).
#pragma once

#include <cstddef>
#include <vector>

#include "platform/input.hpp"

namespace splinelab {

// How many events from the front of queue one frame takes (at least one when the queue is not empty): the longest
// run in which a frame-sampled reader still sees what happened in order. Within one frame
// - no key and no mouse button changes twice (a tap pressed and released in one frame would never be seen down);
// - no typed character follows the press of a key a text field acts on (Backspace, arrows, Enter, Ctrl+A, ...;
//   Dear ImGui applies a frame's characters before its keys), and no such press, nor a Ctrl, Alt or Super press
//   (which makes a text field ignore characters), follows a typed character;
// - keyboard and mouse buttons do not mix (a click that ends a text field's edit comes after the typing);
// - the cursor does not move after a button changed (a press is seen where it happened);
// - nothing follows the release of such a key (Tab moves the focus a frame later, and a text field drops the
//   characters of the frame that activates it).
// Key repeats, scrolls and drops never end a frame. The application gets the same frames, so what it sees and
// what Dear ImGui sees agree event for event.
std::size_t eventsForOneFrame(const std::vector<InputEvent>& queue);

bool isModifierKey(Key key);
// A key that a Dear ImGui text field or window acts on when pressed with these modifiers (its KeyMap: navigation,
// editing, Enter, Escape, Tab, Space; A, C, V, X, Y, Z only with Ctrl or Super).
bool isTextActionKey(Key key, const InputMods& mods);

}  // namespace splinelab
