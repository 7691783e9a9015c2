// The editor's input: pointer events on the canvas and the keyboard shortcuts, in platform/input.hpp's terms.
//
// [SECTION] Canvas input
// [SECTION] Shortcuts
// [SECTION] Dispatch
#include "editor/window/canvas_input.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "editor/ui/file_dialogs.hpp"
#include "editor/model/view.hpp"
#include "editor/tools/gestures.hpp"
#include "editor/edits/edits.hpp"
#include "editor/tour/tour.hpp"

namespace splinelab {

namespace {

constexpr double kDoubleClickSeconds = 0.4;
constexpr double kDoubleClickPx = 6;  // in screen coordinates (scaled by the DPI factor)

Modifiers toolModifiers(const InputMods& mods) { return Modifiers{mods.shift, mods.ctrl, mods.alt}; }

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Canvas input
// ---------------------------------------------------------------------------------------------------------

void handleCanvasEvent(EditorState& s, EditorUi& ui, CanvasInput& in, const InputEvent& e, glm::dvec2 scale,
                       UiCapture capture, double now) {
    const bool overUi = capture.mouse || ui.files.dialog != EditorDialog::None;
    const glm::dvec2 pixel = e.cursor * scale;  // framebuffer pixels, as the ViewTransform
    switch (e.type) {
        case InputEvent::Type::MouseButton: {
            const bool press = e.action == KeyAction::Press;
            if (e.button == MouseButton::Middle || (e.button == MouseButton::Left && in.spaceDown && press)) {
                if (press && !overUi) {
                    in.panning = true;
                    in.panLast = pixel;
                } else if (!press) {
                    in.panning = false;
                }
                return;
            }
            if (e.button == MouseButton::Right) {
                if (press && !overUi)
                    if (const auto joint = jointUnder(s, pixel)) ui.points.jointMenu = *joint;
                return;
            }
            if (e.button != MouseButton::Left) return;
            if (!press) {
                if (in.panning) in.panning = false;
                if (in.leftDown) pointerUp(s);
                in.leftDown = false;
                return;
            }
            if (overUi) return;
            in.leftDown = true;
            const bool isDouble = now - in.lastClickTime < kDoubleClickSeconds &&
                                  glm::length(pixel - in.lastClickPixel) <= kDoubleClickPx * scale.x;
            if (isDouble) {
                doubleClick(s, pixel);
                in.lastClickTime = -1;  // a third click starts anew
                in.leftDown = false;
            } else {
                pointerDown(s, pixel, toolModifiers(e.mods));
                in.lastClickTime = now;
                in.lastClickPixel = pixel;
            }
            return;
        }
        case InputEvent::Type::CursorMove:
            if (in.panning) {
                panBy(s, pixel - in.panLast);
                in.panLast = pixel;
                return;
            }
            if (gestureInProgress(s) || !overUi) {
                pointerMove(s, pixel, toolModifiers(e.mods));
            } else {
                s.focus.selection.hovered.reset();
                s.cursorPixel.reset();
            }
            return;
        case InputEvent::Type::Scroll:
            if (overUi || e.scroll.y == 0) return;
            zoomAt(s, pixel, std::pow(1.15, e.scroll.y));
            return;
        default: return;
    }
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Shortcuts
// ---------------------------------------------------------------------------------------------------------

void handleKey(EditorState& s, EditorUi& ui, CanvasInput& in, const InputEvent& e, glm::dvec2 scale, UiCapture capture) {
    if (e.type == InputEvent::Type::Char) {
        if (e.codepoint == '?' && !capture.text) runCommand(s, ui, EditorCommand::Help);
        return;
    }
    if (e.key == Key::Space) in.spaceDown = e.action != KeyAction::Release;
    if (e.action == KeyAction::Release) return;
    const bool ctrl = e.mods.ctrl, shift = e.mods.shift;
    if (capture.text || ui.files.dialog != EditorDialog::None) return;  // the text field has the keys
    const bool repeat = e.action == KeyAction::Repeat;
    if (ctrl) {
        switch (e.key) {
            case Key::Z: runCommand(s, ui, shift ? EditorCommand::Redo : EditorCommand::Undo); return;
            case Key::Y: runCommand(s, ui, EditorCommand::Redo); return;
            case Key::S:
                if (!repeat) runCommand(s, ui, shift ? EditorCommand::SaveAs : EditorCommand::Save);
                return;
            case Key::N:
                if (!repeat) runCommand(s, ui, EditorCommand::New);
                return;
            case Key::O:
                if (!repeat) runCommand(s, ui, EditorCommand::Open);
                return;
            case Key::E:
                if (!repeat) runCommand(s, ui, EditorCommand::Export);
                return;
            case Key::Q:
                if (!repeat) runCommand(s, ui, EditorCommand::Quit);
                return;
            case Key::A:
                if (!repeat) runCommand(s, ui, EditorCommand::SelectAll);
                return;
            default: return;
        }
    }
    const double step = (shift ? 10.0 : 1.0) * scale.x;
    if (shift && !repeat) {  // the handle modes of the selected bezier-spline joints
        switch (e.key) {
            case Key::C: setSelectedJointModes(s, JointMode::Corner); return;
            case Key::S: setSelectedJointModes(s, JointMode::Smooth); return;
            case Key::Y: setSelectedJointModes(s, JointMode::Symmetric); return;
            case Key::A: setSelectedJointModes(s, JointMode::Auto); return;
            default: break;
        }
    }
    switch (e.key) {
        case Key::Tab:
            if (!repeat) runCommand(s, ui, EditorCommand::ToggleSidebar);
            return;
        case Key::F1:
            if (!repeat) runCommand(s, ui, EditorCommand::Help);
            return;
        case Key::Delete:
        case Key::Backspace: runCommand(s, ui, EditorCommand::Delete); return;
        case Key::Equal:  // "+" on a US keyboard, with or without Shift
        case Key::KeypadAdd: runCommand(s, ui, EditorCommand::ZoomIn); return;
        case Key::Minus:
        case Key::KeypadSubtract: runCommand(s, ui, EditorCommand::ZoomOut); return;
        case Key::Left: nudgeSelection(s, {-step, 0}); return;
        case Key::Right: nudgeSelection(s, {step, 0}); return;
        case Key::Up: nudgeSelection(s, {0, -step}); return;
        case Key::Down: nudgeSelection(s, {0, step}); return;
        case Key::F:
        case Key::Home: runCommand(s, ui, EditorCommand::Fit); return;
        case Key::P: runCommand(s, ui, EditorCommand::Play); return;
        case Key::PageUp: goToTourStop(s, s.tourIndex - 1); return;
        case Key::PageDown: goToTourStop(s, s.tourIndex + 1); return;
        case Key::Escape:
            if (gestureInProgress(s)) {
                cancelDrag(s);
                in.leftDown = false;
            } else if (ui.helpVisible) {
                ui.helpVisible = false;
            } else {
                clearSelection(s);
            }
            return;
        default: return;
    }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Dispatch
// ---------------------------------------------------------------------------------------------------------

void handleInputEvent(EditorState& s, EditorUi& ui, CanvasInput& in, const InputEvent& e, glm::dvec2 scale,
                      UiCapture capture, double now) {
    switch (e.type) {
        case InputEvent::Type::Key:
        case InputEvent::Type::Char: handleKey(s, ui, in, e, scale, capture); return;
        case InputEvent::Type::Drop:
            if (!e.paths.empty()) requestOpen(s, ui, e.paths.front());
            return;
        default: handleCanvasEvent(s, ui, in, e, scale, capture, now); return;
    }
}

}  // namespace splinelab
