// The editor's Dear ImGui panels: curves, kind switch, mu, layers, numbers, patch coefficients, Bernstein
// weights, files, tour, help, and the dialogs. Drawn by the window and, headless, by `render --show ui`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/edits/kind_choice.hpp"
#include "editor/files/desktop_chooser.hpp"
#include "editor/files/export_options.hpp"
#include "editor/files/file_browser.hpp"
#include "editor/files/remembered.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/files/recovery.hpp"
#include "editor/tools/gestures.hpp"
#include "editor/ui/layout.hpp"
#include "editor/ui/measure_panel.hpp"
#include "editor/ui/mu_panel.hpp"
#include "editor/ui/shortcuts.hpp"

namespace splinelab {

enum class EditorDialog { None, SaveAs, Open, Export, Unsaved, Recover };
enum class PendingAction { None, Quit, Open, OpenPath, New };  // what waits for the unsaved-changes answer

// What the panels show and ask, beside the editor's state.
struct EditorUi {
    EditorLayout layout;          // the sidebar's width and visibility (Tab)
    LayoutRects rects;            // this frame's layout (layoutEditorWindow), in screen coordinates
    double edgeGrab = 0;          // where on the sidebar's edge a drag took hold of it
    double uiScale = 1;           // UiContext::uiScale(), set by the window each frame: the layout's and panels' scale
    // The status bar's readout of the curve under the cursor (cursor_readout.hpp), made again only when the cursor,
    // the view or the document changed: it integrates the curve's length.
    std::optional<glm::dvec2> readoutPixel;
    ViewTransform readoutView;
    std::uint64_t readoutHistory = 0;
    std::string curveReadout;
    bool helpVisible = false;     // F1 or ?
    bool aboutVisible = false;    // Help > About
    Remembered remembered;        // the recent files (File > Open Recent), the browser's last folder, the font size
    std::filesystem::path rememberedPath;  // where they are kept (rememberedFile()); empty: not written (tests)
    bool headless = false;        // render --show ui: a picture, nothing is acted on
    EditorDialog dialog = EditorDialog::None;
    PendingAction pending = PendingAction::None;
    std::string pendingPath;      // for PendingAction::OpenPath (a dropped file)
    bool quitNow = false;         // set when the window may close
    std::string pathField;        // where the file dialog starts: a file's path or a folder
    FileBrowser browser;          // the Open, Save as and Export dialogs' folder, listing and name field
    // Open and Save as through the desktop's own chooser when there is one (desktop_chooser.hpp): while it runs, the
    // dialog is this process, not a popup. Export keeps the built-in dialog: it also chooses format and sampling.
    std::shared_ptr<ChooserProcess> chooser;
    ExportOptions exportOptions;  // the Export dialog's format and sampling, as the command line's options
    int newCurveKind = 2;         // index into kAllKinds (hermite): the kind Add curve makes
    // The kind panel's conversion target, chosen for curve convertFor while it is of kind convertFrom (otherwise the
    // counterpart kind is offered afresh).
    int convertFor = -1;
    CurveKind convertFrom = CurveKind::Bezier;
    CurveKind convertTarget = CurveKind::Bezier;
    // What the kind panel offers for that target, made again only when the document or the target changes: a
    // conversion of a long curve costs its length.
    std::optional<KindChoice> kindChoice;
    std::uint64_t kindChoiceHistory = 0;
    Curve kindChoiceSketch;  // the curve's kind, flags and end points then (another document has the same history ids)
    std::string renameField;
    int renameFieldCurve = -1;
    bool dialogJustOpened = false;
    std::vector<RecoveryOffer> recovery;  // EditorDialog::Recover: the copies a crash left, offered back
    int saveStop = -1;            // the Save as dialog saves this tour stop (from the unsaved-changes list)
    std::string folderField;      // the unsaved-changes list's "save all into" folder
    std::optional<JointRef> jointMenu;  // a right-click on a bezier-spline joint: its handle-mode menu opens
    JointRef jointMenuShown;            // the joint whose menu is open
    MuPanelUi mu;                       // the mu panel's knot drag
    MeasurePanelState measure;          // the Measure panel's rows of the selected curve
    MeasureWorker measuring;            // measures off the frame, for the Measure panel and the measure layers
};

// Between ImGui::NewFrame() and ImGui::Render(), before the input is applied: lays the window out for this
// frame (ui.rects) from the display size and the font. The canvas is then editorCanvas(ui, scale).
void layoutEditorWindow(EditorUi& ui);
PixelRect editorCanvas(const EditorUi& ui, glm::dvec2 framebufferScale);  // ui.rects.canvas in framebuffer pixels
// Between ImGui::NewFrame() and ImGui::Render(): the menu bar, the sidebar and its panels, the status bar, the
// help, the open dialog. A drag of the sidebar's edge or Tab changes ui.layout; ui.rects follows at once.
void drawEditorPanels(EditorState& s, EditorUi& ui);

// The requests that open the file dialogs (requestOpen, requestSave, ...) are in file_dialogs.hpp.
// What a key or a menu item does (shortcuts.cpp names them): one function, so the two cannot differ.
void runCommand(EditorState& s, EditorUi& ui, EditorCommand command);

}  // namespace splinelab
