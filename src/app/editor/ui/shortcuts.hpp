// Every gesture and shortcut of the editor, in one table: the in-app help and the README's table are both
// made from it (a test compares the README with shortcutsMarkdown()), so they cannot drift apart.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace splinelab {

// What a menu item does that a key does too: the menu shows the key from this table (shortcutFor).
enum class EditorCommand {
    None, New, Open, Save, SaveAs, Export, Quit, Undo, Redo, SelectAll, Delete, Fit, ZoomIn, ZoomOut,
    ToggleSidebar, Play, Help,
};

struct Shortcut {
    std::string_view group;   // "Mouse", "Keys", ...: rows of a group are listed together, in table order
    std::string_view input;   // what the user does: "Ctrl+Z", "Double-click on a curve"
    std::string_view action;  // what happens
    EditorCommand command = EditorCommand::None;
};

std::span<const Shortcut> editorShortcuts();  // in the order the help lists them
std::string_view shortcutFor(EditorCommand command);  // its row's input ("Ctrl+Z"); empty when it has no key
std::string shortcutsHelpText();             // the help window's text: groups with aligned columns
std::string shortcutsMarkdown();             // the README's table: | gesture or key | what it does |

}  // namespace splinelab
