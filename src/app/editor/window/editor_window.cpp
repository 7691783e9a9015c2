// The editor's main loop (`splinelab [DOC]`; the command line is commands/editor_command.cpp). Each frame takes
// the window's events, applies them to the EditorState (canvas_input.cpp), and draws the canvas (the same
// Renderer and ViewTransform as `render`, fitted into the rectangle the menu bar, sidebar and status bar leave)
// and the panels around it, so a drag is redrawn in the frame of its event. Idle, it sleeps in the window until an event comes or half a second has passed.
#include "editor/window/editor_window.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <memory>
#ifdef SPLINELAB_TEST_SEAMS
#include <cstdio>
#include <fstream>
#include <sstream>

#include "curves/patches.hpp"
#endif

#include "editor/window/canvas_input.hpp"
#include "editor/ui/editor_panels.hpp"
#include "editor/ui/file_dialogs.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/files/recovery.hpp"
#include "editor/files/remembered.hpp"
#include "platform/last_resort.hpp"
#include "platform/ui_context.hpp"
#include "platform/window.hpp"
#include "render/renderer.hpp"
#include "editor/model/view.hpp"

namespace splinelab {

namespace {

#ifdef SPLINELAB_TEST_SEAMS
// Test builds only (splinelab-test): with SPLINELAB_TEST_DROP=PATH set, SIGUSR1 drops PATH on the window as the
// window system would (xdotool cannot drag files), so tests/app/window_e2e_test.sh exercises the drop's path.
std::atomic<bool> testDropRequested{false};
void onTestDropSignal(int) { testDropRequested = true; }

// With SPLINELAB_TEST_REPORT=FILE, FILE holds (rewritten atomically whenever it changes) the window's layout
// and where the editor draws every point marker, in window (screen) coordinates, so the end-to-end tests can
// aim at the canvas and check that no marker lies under a panel (tests/app/layout_e2e_test.sh).
std::string layoutReport(const EditorState& s, const EditorUi& ui, glm::dvec2 scale) {
    std::ostringstream out;
    out.precision(17);
    auto rect = [&](const ScreenRect& r) {
        out << "[" << r.min.x << ", " << r.min.y << ", " << r.max.x << ", " << r.max.y << "]";
    };
    out << "{\"window\": [" << ui.rects.statusBar.max.x << ", " << ui.rects.statusBar.max.y << "], \"scale\": [" << scale.x
        << ", " << scale.y << "], \"uiScale\": " << ui.uiScale << ",\n \"canvas\": ";
    rect(ui.rects.canvas);
    out << ", \"menu\": ";
    rect(ui.rects.menuBar);
    out << ", \"sidebar\": ";
    rect(ui.rects.sidebar);
    out << ", \"status\": ";
    rect(ui.rects.statusBar);
    const Box2 fit = viewToFit(s);
    out << ",\n \"fit\": [" << fit.min.x << ", " << fit.min.y << ", " << fit.max.x << ", " << fit.max.y << "]";
    out << ",\n \"view\": {\"center\": [" << s.view.center.x << ", " << s.view.center.y << "], \"scale\": " << s.view.scale
        << "}, \"follows\": " << (s.viewFollowsDocument ? "true" : "false") << ", \"tourStop\": " << s.tourIndex << ", \"tourStops\": " << s.tour.size()
        << ", \"dialog\": " << static_cast<int>(ui.files.dialog) << ",\n \"markers\": [";
    bool first = true;
    auto marker = [&](int curve, const char* what, int index, const Point& world) {
        const glm::dvec2 p = s.view.worldToPixel(world) / scale;
        out << (first ? "" : ",\n  ") << "[" << curve << ", \"" << what << "\", " << index << ", " << p.x << ", " << p.y << ", "
            << world.x << ", " << world.y << "]";
        first = false;
    };
    for (size_t c = 0; c < s.doc.curves.size(); ++c) {
        const Curve& curve = s.doc.curves[c];
        if (curve.hidden) continue;
        if (s.style.layers.points)
            for (size_t i = 0; i < curve.points.size(); ++i) marker(int(c), "point", int(i), curve.points[i]);
        if (s.style.layers.tangents && curve.kind == CurveKind::Hermite && !curveProblem(curve)) {
            const std::vector<Point> handles = knotHandles(curve);
            for (size_t i = 0; i < handles.size(); ++i) marker(int(c), "handle", int(i), handles[i]);  // the diamonds
        }
    }
    out << "]}\n";
    return out.str();
}

void writeReport(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
    }
    std::rename(tmp.c_str(), path.c_str());
}
#endif

double now() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

UiTheme uiThemeOf(Theme theme) { return theme == Theme::Dark ? UiTheme::Dark : UiTheme::Light; }

}  // namespace

std::string runEditorWindow(EditorState s, glm::ivec2 windowSize, const std::string& docPath, bool acceptRecovery) {
    // A copy of unsaved changes that a crash left behind: offered back before anything else.
    RecoveryKeeper keeper(recoveryFolder());
    EditorUi ui;
    ui.rememberedPath = rememberedFile();  // the recent files, the browser's folder, the font size
    ui.remembered = readRemembered(ui.rememberedPath);
    if (std::error_code ec; !docPath.empty() && std::filesystem::is_regular_file(docPath, ec)) rememberFile(ui, docPath);
    RecoveryOffers recovery = findRecoveries(keeper.folder(), s, docPath);  // with the tour, one per edited stop
    if (!recovery.warning.empty()) setStatus(s, recovery.warning, true);
    // The offers' copies are this editor's from now: the dialog allows no edit before it is answered, and a refused
    // copy is removed, so the keeper writes over only what was offered.
    keeper.adopt(recovery.offers);
    // A library's failed assertion (Dear ImGui's are on in Debian's build) ends the program only after this.
    const LastResort lastResort([&keeper, &s] { keeper.flush(s); });
    if (!recovery.offers.empty() && acceptRecovery) {
        applyRecoveries(s, recovery.offers);
    } else if (!recovery.offers.empty()) {
        ui.files.recovery = std::move(recovery.offers);
        ui.files.dialog = EditorDialog::Recover;
        ui.files.dialogJustOpened = true;
    }

    std::string error;
    WindowOptions options;
    options.width = windowSize.x;
    options.height = windowSize.y;
    options.title = windowTitle(s);
    std::unique_ptr<Window> window = Window::create(options, error);
    if (!window) return "cannot open the editor's window: " + error;
    std::unique_ptr<Renderer> renderer = Renderer::create(error);
    if (!renderer) return "cannot start the renderer: " + error;
    Theme uiTheme = s.style.theme;
    std::unique_ptr<UiContext> imgui = UiContext::forWindow(*window, uiThemeOf(uiTheme), uiFontPixels(ui.remembered.fontSize));
#ifdef SPLINELAB_TEST_SEAMS
    const char* testDrop = std::getenv("SPLINELAB_TEST_DROP");
    if (testDrop && *testDrop) std::signal(SIGUSR1, onTestDropSignal);
    const char* testReport = std::getenv("SPLINELAB_TEST_REPORT");
    std::string lastReport;
#endif

    CanvasInput input;
    std::string title = windowTitle(s);
    window->setTitle(title);
    double last = now();
    int busyFrames = 2;  // frames to draw before sleeping: ImGui settles hover and layout in a frame or two

    while (!ui.files.quitNow) {
        // While measuring runs off the frame, come back soon for its end: the marks and the panel become exact.
        WindowFrame frame = window->beginFrame(busyFrames > 0 || s.playing || std::get_if<PointDrag>(&s.gesture) ? 0.0 : ui.measuring.busy() ? 0.02 : 0.5);
        ui.measuring.beginFrame(kMeasureBudget);
#ifdef SPLINELAB_TEST_SEAMS
        if (testDropRequested.exchange(false)) {
            InputEvent drop;
            drop.type = InputEvent::Type::Drop;
            drop.cursor = window->cursor();
            drop.paths = {testDrop};
            frame.events.push_back(std::move(drop));
        }
#endif
        if (frame.closeRequested) {
            if (ui.files.dialog == EditorDialog::None) requestQuit(s, ui);
            if (ui.files.quitNow) break;
        }
        const glm::ivec2 fb = frame.framebufferSize;
        if (fb.x <= 0 || fb.y <= 0) {  // minimised: nothing to draw into
            busyFrames = 0;
            keeper.update(s, now());
            continue;
        }
        if (!frame.events.empty()) busyFrames = 3;
        s.pick.radiusPx = kPickRadius * frame.scale.x;

        imgui->setFontPixels(uiFontPixels(ui.remembered.fontSize));  // View > Font size: from this frame
        imgui->beginFrame(frame.events);  // Dear ImGui sees this frame's events, as the canvas does
        ui.uiScale = imgui->uiScale();  // the monitor's, followed as the window moves
        layoutEditorWindow(ui);
        setCanvas(s, editorCanvas(ui, frame.scale));  // the input below lands in this frame's canvas
        const UiCapture capture{imgui->wantsMouse(), imgui->wantsText()};
        for (const InputEvent& e : frame.events) handleInputEvent(s, ui, input, e, frame.scale, capture, now());
        const double t = now();
        advanceAnimation(s, std::min(t - last, 0.1));
        ageStatus(s, t - last);  // the idle loop wakes at least every 0.5 s, so a stale message goes in time
        last = t;
        if (s.style.theme != uiTheme) imgui->setTheme(uiThemeOf(uiTheme = s.style.theme));
        drawEditorPanels(s, ui);
        setCanvas(s, editorCanvas(ui, frame.scale));  // the sidebar may have moved: draw what the next input sees
        imgui->endFrame();
#ifdef SPLINELAB_TEST_SEAMS
        if (testReport && *testReport) {
            if (std::string report = layoutReport(s, ui, frame.scale); report != lastReport) {
                writeReport(testReport, report);
                lastReport = std::move(report);
            }
        }
#endif
        keeper.update(s, t);  // after the panels: a save from a dialog removes the copy in the same frame

        const std::vector<CurveMarks> marks = measureLayerMarks(s, ui.measuring);  // never measured in the frame
        renderer->draw(s.doc.curves, s.view, s.style, s.focus, RenderTarget{0, fb.x, fb.y}, &s.edits, &marks);  // only what changed
        s.edits.clear();
        imgui->draw(0, fb);
        window->endFrame();
        if (const std::string now = windowTitle(s); now != title) window->setTitle(title = now);
        if (busyFrames > 0) --busyFrames;
    }

    keeper.discard();  // a clean quit: saved, or the user chose to discard the changes
    imgui.reset();
    renderer.reset();  // its GL objects go while the context is current
    return "";
}

}  // namespace splinelab
