// The editor's main loop (`splinelab [DOC]`; the command line is commands/editor_command.cpp). Each frame takes
// the window's events, applies them to the EditorState (canvas_input.cpp), and draws the canvas (the same
// Renderer and ViewTransform as `render`) with the panels over it, so a drag is redrawn in the frame of its
// event. Idle, it sleeps in the window until an event comes or half a second has passed.
#include "editor/editor_window.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <memory>

#include "editor/canvas_input.hpp"
#include "editor/editor_panels.hpp"
#include "editor/editor_state.hpp"
#include "editor/recovery.hpp"
#include "platform/ui_context.hpp"
#include "platform/window.hpp"
#include "render/renderer.hpp"

namespace splinelab {

namespace {

#ifdef SPLINELAB_TEST_SEAMS
// Test builds only (splinelab-test): with SPLINELAB_TEST_DROP=PATH set, SIGUSR1 drops PATH on the window as the
// window system would (xdotool cannot drag files), so tests/app/window_e2e_test.sh exercises the drop's path.
std::atomic<bool> testDropRequested{false};
void onTestDropSignal(int) { testDropRequested = true; }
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
    const RecoveryLookup recovery = findRecovery(keeper.folder(), docPath, s.doc);
    if (!recovery.warning.empty()) setStatus(s, recovery.warning, true);
    if (recovery.offer && acceptRecovery) {
        applyRecovery(s, recovery.offer->copy);
    } else if (recovery.offer) {
        ui.recovery = recovery.offer;
        ui.dialog = EditorDialog::Recover;
        ui.dialogJustOpened = true;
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
    std::unique_ptr<UiContext> imgui = UiContext::forWindow(*window, uiThemeOf(uiTheme));
#ifdef SPLINELAB_TEST_SEAMS
    const char* testDrop = std::getenv("SPLINELAB_TEST_DROP");
    if (testDrop && *testDrop) std::signal(SIGUSR1, onTestDropSignal);
#endif

    CanvasInput input;
    std::string title = windowTitle(s);
    window->setTitle(title);
    resizeView(s, window->framebufferSize());
    if (s.viewFollowsDocument) fitView(s);
    double last = now();
    int busyFrames = 2;  // frames to draw before sleeping: ImGui settles hover and layout in a frame or two

    while (!ui.quitNow) {
        WindowFrame frame = window->beginFrame(busyFrames > 0 || s.playing || s.drag ? 0.0 : 0.5);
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
            if (ui.dialog == EditorDialog::None) requestQuit(s, ui);
            if (ui.quitNow) break;
        }
        const glm::ivec2 fb = frame.framebufferSize;
        if (fb.x <= 0 || fb.y <= 0) {  // minimised: nothing to draw into
            busyFrames = 0;
            keeper.update(s, now());
            continue;
        }
        if (!frame.events.empty()) busyFrames = 3;
        resizeView(s, fb);
        s.pick.radiusPx = kPickRadius * frame.scale.x;

        imgui->beginFrame();
        const UiCapture capture{imgui->wantsMouse(), imgui->wantsText()};
        for (const InputEvent& e : frame.events) handleInputEvent(s, ui, input, e, frame.scale, capture, now());
        const double t = now();
        advanceAnimation(s, std::min(t - last, 0.1));
        last = t;
        if (s.style.theme != uiTheme) imgui->setTheme(uiThemeOf(uiTheme = s.style.theme));
        drawEditorPanels(s, ui);
        imgui->endFrame();
        keeper.update(s, t);  // after the panels: a save from a dialog removes the copy in the same frame

        renderer->draw(s.doc.curves, s.view, s.style, RenderTarget{0, fb.x, fb.y}, &s.edits);  // only what changed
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
