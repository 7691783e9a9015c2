// The editor's gestures and shortcuts, and the two texts made from them (in-app help, README table).
#include "editor/ui/shortcuts.hpp"

#include <algorithm>

namespace splinelab {

namespace {

const Shortcut kShortcuts[] = {
    {"Mouse", "Left-drag a knot, control point or gradient handle", "move it (the selection moves together)"},
    {"Mouse", "Left-drag a bezier-spline joint or handle", "a joint carries its handles; a handle follows its joint's mode (smooth: the other stays collinear, its length kept; symmetric: mirrored; an auto joint becomes smooth)"},
    {"Mouse", "Left-drag a curve away from its points", "drag the curve itself: a bezier, bezier-spline (the patch's handles) or bspline by the least change of its control points; other kinds move the nearest knot"},
    {"Mouse", "Alt+drag a bspline control point up or down", "scale its weight (NURBS) by e for every 120 px up, 1/e down: the curve leans toward a heavier point; one drag, one undo step (the points table types it)"},
    {"Mouse", "Right-click a bezier-spline joint or handle", "choose the joint's handle mode: corner, smooth, symmetric, auto"},
    {"Mouse", "Click", "select a point, or a curve by its line"},
    {"Mouse", "Shift+click", "add a point to the selection (again: remove)"},
    {"Mouse", "Ctrl while dragging", "snap to the grid"},
    {"Mouse", "Drag on empty canvas (Shift: add)", "select the points in the box"},
    {"Mouse", "Double-click on a curve", "insert a point there (splines split exactly; the status says if the shape moved)"},
    {"Mouse", "Double-click on empty canvas", "append a point to the selected curve"},
    {"Mouse", "Wheel", "zoom about the cursor"},
    {"Mouse", "Middle-drag, or Space+left-drag", "pan"},
    {"Mouse", "Drop a file on the window", "open it"},
    {"Mouse", "Click a row of the Measure panel", "centre the view on that extremum, inflection, joint or largest curvature; mu moves to its t"},
    {"Keys", "Delete / Backspace", "delete the selected points (a selected handle: default gradient; a bezier-spline joint: its two patches become the cubic that fits them best)", EditorCommand::Delete},
    {"Keys", "Arrows (Shift: x10)", "nudge the selection by a pixel"},
    {"Keys", "Ctrl+A", "select every point of every visible curve", EditorCommand::SelectAll},
    {"Keys", "Shift+C / Shift+S / Shift+Y / Shift+A", "make the selected bezier-spline joints corner / smooth / symmetric / auto"},
    {"Keys", "Escape", "cancel a drag or a box, clear the selection"},
    {"Keys", "F or Home", "fit the view to the document", EditorCommand::Fit},
    {"Keys", "+", "zoom in about the canvas's centre", EditorCommand::ZoomIn},
    {"Keys", "-", "zoom out about the canvas's centre", EditorCommand::ZoomOut},
    {"Keys", "Tab", "hide or show the sidebar (the canvas takes its place)", EditorCommand::ToggleSidebar},
    {"Keys", "P", "play or pause mu", EditorCommand::Play},
    {"Keys", "PageUp / PageDown", "previous / next stop of the lecture tour"},
    {"Keys", "Ctrl+Z", "undo", EditorCommand::Undo},
    {"Keys", "Ctrl+Shift+Z, Ctrl+Y", "redo", EditorCommand::Redo},
    {"Keys", "Ctrl+N", "new document", EditorCommand::New},
    {"Keys", "Ctrl+S", "save (atomically)", EditorCommand::Save},
    {"Keys", "Ctrl+Shift+S", "save as", EditorCommand::SaveAs},
    {"Keys", "Ctrl+O", "open", EditorCommand::Open},
    {"Keys", "Ctrl+E", "export (CSV, JSON, SVG, OBJ)", EditorCommand::Export},
    {"Keys", "Ctrl+Q", "quit (asks about unsaved changes)", EditorCommand::Quit},
    {"Keys", "F1 or ?", "this help", EditorCommand::Help},
};

}  // namespace

std::span<const Shortcut> editorShortcuts() { return kShortcuts; }

std::string_view shortcutFor(EditorCommand command) {
    for (const Shortcut& s : kShortcuts)
        if (s.command == command && command != EditorCommand::None) return s.input;
    return {};
}

std::string shortcutsHelpText() {
    std::string out;
    std::string_view group;
    size_t width = 0;
    for (const Shortcut& s : kShortcuts) width = std::max(width, s.input.size());
    for (const Shortcut& s : kShortcuts) {
        if (s.group != group) {
            if (!group.empty()) out += "\n";
            group = s.group;
            out.append(group).append("\n");
        }
        out.append("  ").append(s.input).append(width + 3 - s.input.size(), ' ').append(s.action).append("\n");
    }
    out += "  Closing the window with unsaved changes asks first.\n";
    return out;
}

std::string shortcutsMarkdown() {
    std::string out = "| gesture or key | what it does |\n|---|---|\n";
    for (const Shortcut& s : kShortcuts) {
        out += "| ";
        for (char ch : s.input) {  // a literal bar would end the cell
            if (ch == '|') out += "\\|";
            else out += ch;
        }
        out.append(" | ").append(s.action).append(" |\n");
    }
    return out;
}

}  // namespace splinelab
