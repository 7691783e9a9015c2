// The editor's Dear ImGui frame: the menu bar, the sidebar's panels (one file and one state struct each), the
// status bar, help and the dialogs. Drawn by the window and, headless, by `render --show ui`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "editor/files/remembered.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/ui/curves_panel.hpp"
#include "editor/ui/file_dialog_state.hpp"
#include "editor/ui/kind_panel.hpp"
#include "editor/ui/layout.hpp"
#include "editor/ui/measure_panel.hpp"
#include "editor/ui/mu_panel.hpp"
#include "editor/ui/points_panel.hpp"
#include "editor/ui/shortcuts.hpp"
#include "editor/ui/tour_panel.hpp"
#include "editor/ui/view_panel.hpp"

namespace splinelab {

// The status bar's readout of the curve under the cursor (cursor_readout.hpp), made again only when the cursor, the
// view or the document changed: it integrates the curve's length.
struct StatusBar {
    std::optional<glm::dvec2> readoutPixel;
    ViewTransform readoutView;
    std::uint64_t readoutHistory = 0;
    std::string curveReadout;
};

// What the window's panels show and ask, beside the editor's state: the layout, and each panel's own state.
struct EditorUi {
    EditorLayout layout;          // the sidebar's width and visibility (Tab)
    LayoutRects rects;            // this frame's layout (layoutEditorWindow), in screen coordinates
    double edgeGrab = 0;          // where on the sidebar's edge a drag took hold of it
    double uiScale = 1;           // UiContext::uiScale(), set by the window each frame: the layout's and panels' scale
    bool helpVisible = false;     // F1 or ?
    bool aboutVisible = false;    // Help > About
    Remembered remembered;        // the recent files (File > Open Recent), the browser's last folder, the font size
    std::filesystem::path rememberedPath;  // where they are kept (rememberedFile()); empty: not written (tests)
    bool headless = false;        // render --show ui: a picture, nothing is acted on
    FileDialogs files;            // Open, Save as, Export, unsaved changes, recovery (file_dialogs.hpp)
    StatusBar statusBar;
    TourPanel tour;
    CurvesPanel curves;
    KindPanel kind;
    PointsPanel points;
    MuPanelUi mu;                 // the mu panel's knot drag
    MeasurePanelState measure;    // the Measure panel's rows of the selected curve
    MeasureWorker measuring;      // measures off the frame, for the Measure panel and the measure layers
    ViewPanel view;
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
