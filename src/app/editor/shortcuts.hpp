// Every gesture and shortcut of the editor, in one table: the in-app help and the README's table are both
// made from it (a test compares the README with shortcutsMarkdown()), so they cannot drift apart.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace splinelab {

struct Shortcut {
    std::string_view group;   // "Mouse", "Keys", ...: rows of a group are listed together, in table order
    std::string_view input;   // what the user does: "Ctrl+Z", "Double-click on a curve"
    std::string_view action;  // what happens
};

std::span<const Shortcut> editorShortcuts();  // in the order the help lists them
std::string shortcutsHelpText();             // the help window's text: groups with aligned columns
std::string shortcutsMarkdown();             // the README's table: | gesture or key | what it does |

}  // namespace splinelab
