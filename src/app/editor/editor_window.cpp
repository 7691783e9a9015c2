// The editor in a GLFW window (`splinelab [DOC]`; the command line is commands/editor_command.cpp). Each frame polls events, applies them to the
// EditorState, and draws the canvas (the same Renderer and ViewTransform as `render`) with the panels over it,
// so a drag is redrawn in the frame of its event. Idle, it sleeps in glfwWaitEventsTimeout.
//
// [SECTION] Input events (queued by GLFW callbacks, so that a press and release within one frame both count)
// [SECTION] Canvas input
// [SECTION] Shortcuts
// [SECTION] The main loop

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <glm/geometric.hpp>

#include "editor/editor_window.hpp"
#include "editor/bundled.hpp"
#include "editor/editor_state.hpp"
#include "editor/recovery.hpp"
#include "editor/editor_panels.hpp"
#include "platform/window.hpp"
#include "render/renderer.hpp"

namespace splinelab {


namespace {

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Input events
// ---------------------------------------------------------------------------------------------------------

struct InputEvent {
    enum Type { Button, Move, Scroll, Key, Char, Drop } type;
    int button = 0, action = 0, mods = 0, key = 0;
    unsigned codepoint = 0;
    glm::dvec2 pos{0, 0};  // window coordinates (cursor), or the scroll offsets
    std::vector<std::string> paths;
};

struct EventQueue {
    std::vector<InputEvent> events;
    // The cursor as the last motion event left it. glfwGetCursorPos asks the X server for the position now,
    // which, when a press, a move and a release arrive in one frame, is already past the press.
    glm::dvec2 cursor{0, 0};
    // Dear ImGui 1.86 reads key state once per frame: a key pressed and released within one frame would never
    // be seen down. Such releases reach ImGui only after the next NewFrame (see forwardDeferredReleases).
    std::vector<int> pressedThisFrame;
    struct Release {
        int key, scancode, mods;
    };
    std::vector<Release> deferredReleases;
};

EventQueue& queueOf(GLFWwindow* w) { return *static_cast<EventQueue*>(glfwGetWindowUserPointer(w)); }

glm::dvec2 cursorOf(GLFWwindow* w) {
    glm::dvec2 p;
    glfwGetCursorPos(w, &p.x, &p.y);
    return p;
}

void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
    ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
    InputEvent e{InputEvent::Button};
    e.button = button, e.action = action, e.mods = mods, e.pos = queueOf(w).cursor;
    queueOf(w).events.push_back(std::move(e));
}
void onCursor(GLFWwindow* w, double x, double y) {
    InputEvent e{InputEvent::Move};
    e.pos = {x, y};
    queueOf(w).cursor = e.pos;
    queueOf(w).events.push_back(std::move(e));
}
void onScroll(GLFWwindow* w, double dx, double dy) {
    ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
    InputEvent e{InputEvent::Scroll};
    e.pos = {dx, dy};
    queueOf(w).events.push_back(std::move(e));
}
void onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
    EventQueue& q = queueOf(w);
    if (action == GLFW_PRESS) q.pressedThisFrame.push_back(key);
    if (action == GLFW_RELEASE && std::find(q.pressedThisFrame.begin(), q.pressedThisFrame.end(), key) != q.pressedThisFrame.end())
        q.deferredReleases.push_back({key, scancode, mods});
    else
        ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
    InputEvent e{InputEvent::Key};
    e.key = key, e.action = action, e.mods = mods;
    queueOf(w).events.push_back(std::move(e));
}
void onChar(GLFWwindow* w, unsigned c) {
    ImGui_ImplGlfw_CharCallback(w, c);
    InputEvent e{InputEvent::Char};
    e.codepoint = c;
    queueOf(w).events.push_back(std::move(e));
}
void onDrop(GLFWwindow* w, int count, const char** paths) {
    InputEvent e{InputEvent::Drop};
    for (int i = 0; i < count; ++i)
        if (paths[i]) e.paths.emplace_back(paths[i]);
    queueOf(w).events.push_back(std::move(e));
}
// After ImGui::NewFrame has seen this frame's presses.
void forwardDeferredReleases(GLFWwindow* w, EventQueue& q) {
    q.pressedThisFrame.clear();
    std::vector<EventQueue::Release> releases = std::move(q.deferredReleases);
    q.deferredReleases.clear();
    for (const EventQueue::Release& r : releases) ImGui_ImplGlfw_KeyCallback(w, r.key, r.scancode, GLFW_RELEASE, r.mods);
}

// Test-only: with SPLINELAB_TEST_DROP=PATH set, SIGUSR1 drops PATH on the window as the window system would
// (xdotool cannot drag files), so tests/app/window_e2e_test.sh exercises the drop callback's path.
std::atomic<bool> testDropRequested{false};
void onTestDropSignal(int) { testDropRequested = true; }

void onFocus(GLFWwindow* w, int focused) { ImGui_ImplGlfw_WindowFocusCallback(w, focused); }
void onCursorEnter(GLFWwindow* w, int entered) { ImGui_ImplGlfw_CursorEnterCallback(w, entered); }

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Canvas input
// ---------------------------------------------------------------------------------------------------------

struct CanvasInput {
    double lastClickTime = -1;
    glm::dvec2 lastClickPixel{0, 0};
    bool leftDown = false;         // a left press that went to the canvas
    bool panning = false;
    glm::dvec2 panLast{0, 0};
    bool spaceDown = false;
};

constexpr double kDoubleClickSeconds = 0.4;
constexpr double kDoubleClickPx = 6;   // in screen coordinates (scaled by the DPI factor)
constexpr double kPickRadius = 8;      // in screen coordinates

double now() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

void handleCanvasEvent(EditorState& s, EditorUi& ui, CanvasInput& in, const InputEvent& e, glm::dvec2 scale,
                       GLFWwindow* w, glm::dvec2 cursor) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool overUi = io.WantCaptureMouse || ui.dialog != EditorDialog::None;
    const glm::dvec2 pixel = e.pos * scale;  // framebuffer pixels, as the ViewTransform
    const bool ctrl = glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    switch (e.type) {
        case InputEvent::Button: {
            const bool press = e.action == GLFW_PRESS;
            if (e.button == GLFW_MOUSE_BUTTON_MIDDLE || (e.button == GLFW_MOUSE_BUTTON_LEFT && in.spaceDown && press)) {
                if (press && !overUi) {
                    in.panning = true;
                    in.panLast = pixel;
                } else if (!press) {
                    in.panning = false;
                }
                return;
            }
            if (e.button != GLFW_MOUSE_BUTTON_LEFT) return;
            if (!press) {
                if (in.panning) in.panning = false;
                if (in.leftDown) pointerUp(s);
                in.leftDown = false;
                return;
            }
            if (overUi) return;
            in.leftDown = true;
            const double t = now();
            const bool isDouble = t - in.lastClickTime < kDoubleClickSeconds &&
                                  glm::length(pixel - in.lastClickPixel) <= kDoubleClickPx * scale.x;
            if (isDouble) {
                doubleClick(s, pixel);
                in.lastClickTime = -1;  // a third click starts anew
                in.leftDown = false;
            } else {
                pointerDown(s, pixel, Modifiers{(e.mods & GLFW_MOD_SHIFT) != 0, (e.mods & GLFW_MOD_CONTROL) != 0});
                in.lastClickTime = t;
                in.lastClickPixel = pixel;
            }
            return;
        }
        case InputEvent::Move:
            if (in.panning) {
                panBy(s, pixel - in.panLast);
                in.panLast = pixel;
                return;
            }
            if (s.drag || !overUi) pointerMove(s, pixel, Modifiers{shift, ctrl});
            else s.style.selection.hovered.reset();
            return;
        case InputEvent::Scroll:
            if (overUi || e.pos.y == 0) return;
            zoomAt(s, cursor * scale, std::pow(1.15, e.pos.y));
            return;
        default: return;
    }
}

// ---------------------------------------------------------------------------------------------------------
// [SECTION] Shortcuts
// ---------------------------------------------------------------------------------------------------------

void handleKey(EditorState& s, EditorUi& ui, CanvasInput& in, const InputEvent& e, glm::dvec2 scale) {
    if (e.type == InputEvent::Char) {
        if (e.codepoint == '?' && !ImGui::GetIO().WantTextInput) ui.helpVisible = !ui.helpVisible;
        return;
    }
    if (e.key == GLFW_KEY_SPACE) in.spaceDown = e.action != GLFW_RELEASE;
    if (e.action == GLFW_RELEASE) return;
    const bool ctrl = (e.mods & GLFW_MOD_CONTROL) != 0, shift = (e.mods & GLFW_MOD_SHIFT) != 0;
    if (ImGui::GetIO().WantTextInput || ui.dialog != EditorDialog::None) return;  // the text field has the keys
    const bool repeat = e.action == GLFW_REPEAT;
    if (ctrl) {
        switch (e.key) {
            case GLFW_KEY_Z:
                if (shift) redo(s);
                else undo(s);
                return;
            case GLFW_KEY_Y: redo(s); return;
            case GLFW_KEY_S:
                if (repeat) return;
                if (shift) requestSaveAs(s, ui);
                else requestSave(s, ui);
                return;
            case GLFW_KEY_O:
                if (!repeat) requestOpen(s, ui, "");
                return;
            case GLFW_KEY_E:
                if (!repeat) requestExport(s, ui);
                return;
            default: return;
        }
    }
    const double step = (shift ? 10.0 : 1.0) * scale.x;
    switch (e.key) {
        case GLFW_KEY_TAB:
            if (!repeat) ui.panelsVisible = !ui.panelsVisible;
            return;
        case GLFW_KEY_F1:
            if (!repeat) ui.helpVisible = !ui.helpVisible;
            return;
        case GLFW_KEY_DELETE:
        case GLFW_KEY_BACKSPACE: deleteSelection(s); return;
        case GLFW_KEY_LEFT: nudgeSelection(s, {-step, 0}); return;
        case GLFW_KEY_RIGHT: nudgeSelection(s, {step, 0}); return;
        case GLFW_KEY_UP: nudgeSelection(s, {0, -step}); return;
        case GLFW_KEY_DOWN: nudgeSelection(s, {0, step}); return;
        case GLFW_KEY_F:
        case GLFW_KEY_HOME: fitView(s); return;
        case GLFW_KEY_P:
            s.playing = !s.playing;
            if (s.playing) s.style.layers.construction = true;
            return;
        case GLFW_KEY_PAGE_UP: goToTourStop(s, s.tourIndex - 1); return;
        case GLFW_KEY_PAGE_DOWN: goToTourStop(s, s.tourIndex + 1); return;
        case GLFW_KEY_ESCAPE:
            if (s.drag) {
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

void applyTheme(Theme theme) {
    if (theme == Theme::Dark) ImGui::StyleColorsDark();
    else ImGui::StyleColorsLight();
}


}  // namespace

// ---------------------------------------------------------------------------------------------------------
// [SECTION] The main loop
// ---------------------------------------------------------------------------------------------------------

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
    GLFWwindow* w = window->handle();

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
    Theme uiTheme = s.style.theme;
    applyTheme(uiTheme);
    ImGui_ImplGlfw_InitForOpenGL(w, false);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    EventQueue queue;
    glfwSetWindowUserPointer(w, &queue);
    glfwSetMouseButtonCallback(w, onMouseButton);
    glfwSetCursorPosCallback(w, onCursor);
    glfwSetScrollCallback(w, onScroll);
    glfwSetKeyCallback(w, onKey);
    glfwSetCharCallback(w, onChar);
    glfwSetDropCallback(w, onDrop);
    glfwSetWindowFocusCallback(w, onFocus);
    glfwSetCursorEnterCallback(w, onCursorEnter);
    queue.cursor = cursorOf(w);
    glm::dvec2 cursor = queue.cursor;  // where the events processed so far left the cursor
    const char* testDrop = std::getenv("SPLINELAB_TEST_DROP");
    if (testDrop && *testDrop) std::signal(SIGUSR1, onTestDropSignal);

    CanvasInput input;
    std::string title = windowTitle(s);
    window->setTitle(title);
    resizeView(s, window->framebufferSize());
    if (s.viewFollowsDocument) fitView(s);
    double last = now();
    int busyFrames = 2;  // frames to draw before sleeping: ImGui settles hover and layout in a frame or two

    while (!ui.quitNow) {
        if (busyFrames > 0 || s.playing || s.drag) Window::pollEvents();
        else Window::waitEvents(0.5);
        if (testDropRequested.exchange(false)) {
            const char* paths[] = {testDrop};
            onDrop(w, 1, paths);
        }
        if (window->shouldClose()) {
            window->setShouldClose(false);
            if (ui.dialog == EditorDialog::None) requestQuit(s, ui);
            if (ui.quitNow) break;
        }
        const glm::ivec2 fb = window->framebufferSize();
        if (fb.x <= 0 || fb.y <= 0) {  // minimised: nothing to draw into
            queue.events.clear();
            busyFrames = 0;
            keeper.update(s, now());
            continue;
        }
        if (!queue.events.empty()) busyFrames = 3;
        resizeView(s, fb);
        const glm::dvec2 scale = window->framebufferScale();
        s.pick.radiusPx = kPickRadius * scale.x;

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        forwardDeferredReleases(w, queue);
        std::vector<InputEvent> events = std::move(queue.events);
        queue.events.clear();
        for (const InputEvent& e : events) {
            if (e.type == InputEvent::Key || e.type == InputEvent::Char) handleKey(s, ui, input, e, scale);
            else if (e.type == InputEvent::Drop) {
                if (!e.paths.empty()) requestOpen(s, ui, e.paths.front());
            } else {
                if (e.type == InputEvent::Move) cursor = e.pos;
                handleCanvasEvent(s, ui, input, e, scale, w, cursor);
            }
        }
        const double t = now();
        advanceAnimation(s, std::min(t - last, 0.1));
        last = t;
        if (s.style.theme != uiTheme) applyTheme(uiTheme = s.style.theme);
        drawEditorPanels(s, ui);
        ImGui::Render();
        keeper.update(s, t);  // after the panels: a save from a dialog removes the copy in the same frame

        renderer->draw(s.doc.curves, s.view, s.style, RenderTarget{0, fb.x, fb.y}, &s.edits);  // only what changed
        s.edits.clear();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        window->swapBuffers();
        if (const std::string now = windowTitle(s); now != title) window->setTitle(title = now);
        if (busyFrames > 0) --busyFrames;
    }

    keeper.discard();  // a clean quit: saved, or the user chose to discard the changes
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    renderer.reset();  // its GL objects go while the context is current
    return "";
}

}  // namespace splinelab
