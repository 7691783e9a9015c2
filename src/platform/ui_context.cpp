// Dear ImGui's context and backends, set up once for both uses: the window (GLFW + OpenGL3 backends, its
// input callbacks chained in front of the window's own) and offscreen pictures (OpenGL3 backend only).
#include "platform/ui_context.hpp"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

#include "platform/window.hpp"

namespace splinelab {

namespace {

constexpr const char* kGlslVersion = "#version 330 core";

// Dear ImGui's GLFW backend gets focus and cursor-enter from GLFW's callbacks, chained in front of the window's own.
// Keys, characters, buttons and the wheel reach Dear ImGui from the window's frames instead (feedEvents), so that it
// sees exactly the events the application sees in that frame, all before NewFrame: the modifiers it is given always
// agree with the keys (a Shift changed in mid-frame fails an assertion in InputTextEx), and a tap pressed and
// released within one frame is never lost (the window gives each change a frame of its own: input_frames.hpp).
struct GlfwChain {
    GLFWwindowfocusfun focus = nullptr;
    GLFWcursorenterfun cursorEnter = nullptr;
};
GlfwChain chain;

void onFocus(GLFWwindow* w, int focused) {
    ImGui_ImplGlfw_WindowFocusCallback(w, focused);
    if (chain.focus) chain.focus(w, focused);
}
void onCursorEnter(GLFWwindow* w, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(w, entered);
    if (chain.cursorEnter) chain.cursorEnter(w, entered);
}

int imguiButton(MouseButton b) {
    switch (b) {
        case MouseButton::Left: return ImGuiMouseButton_Left;
        case MouseButton::Right: return ImGuiMouseButton_Right;
        case MouseButton::Middle: return ImGuiMouseButton_Middle;
        case MouseButton::Other: return -1;
    }
    return -1;
}

// Dear ImGui reads keys through io.KeyMap into io.KeysDown; indexed here by the platform's own Key codes.
void mapKeys(ImGuiIO& io) {
    auto map = [&io](ImGuiKey_ k, Key key) { io.KeyMap[k] = static_cast<int>(key); };
    map(ImGuiKey_Tab, Key::Tab);
    map(ImGuiKey_LeftArrow, Key::Left);
    map(ImGuiKey_RightArrow, Key::Right);
    map(ImGuiKey_UpArrow, Key::Up);
    map(ImGuiKey_DownArrow, Key::Down);
    map(ImGuiKey_PageUp, Key::PageUp);
    map(ImGuiKey_PageDown, Key::PageDown);
    map(ImGuiKey_Home, Key::Home);
    map(ImGuiKey_End, Key::End);
    map(ImGuiKey_Insert, Key::Insert);
    map(ImGuiKey_Delete, Key::Delete);
    map(ImGuiKey_Backspace, Key::Backspace);
    map(ImGuiKey_Space, Key::Space);
    map(ImGuiKey_Enter, Key::Enter);
    map(ImGuiKey_Escape, Key::Escape);
    map(ImGuiKey_KeyPadEnter, Key::KeypadEnter);
    map(ImGuiKey_A, Key::A);
    map(ImGuiKey_C, Key::C);
    map(ImGuiKey_V, Key::V);
    map(ImGuiKey_X, Key::X);
    map(ImGuiKey_Y, Key::Y);
    map(ImGuiKey_Z, Key::Z);
}
static_assert(static_cast<int>(Key::Menu) < 512, "io.KeysDown has 512 entries");

bool fileExists(const char* path) {
    std::FILE* f = std::fopen(path, "rb");
    if (f) std::fclose(f);
    return f != nullptr;
}

void createContext() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the user's folder
    io.LogFilename = nullptr;
}

}  // namespace

void buildUiStyle(ImGuiStyle& out, UiTheme theme, float scale) {
    ImGuiStyle style;  // Dear ImGui's defaults: ScaleAllSizes multiplies what it is given, so it is given these
    if (theme == UiTheme::Dark) ImGui::StyleColorsDark(&style);
    else ImGui::StyleColorsLight(&style);
    style.FrameBorderSize = 1;
    style.ScaleAllSizes(scale);
    out = style;
}

std::unique_ptr<UiContext> UiContext::forWindow(Window& window, UiTheme theme, float fontPixels) {
    createContext();
    GLFWwindow* w = window.glfwHandle();
    ImGui_ImplGlfw_InitForOpenGL(w, false);  // false: input comes from the window's frames (feedEvents)
    ImGui_ImplOpenGL3_Init(kGlslVersion);
    mapKeys(ImGui::GetIO());
    chain = GlfwChain{};
    chain.focus = glfwSetWindowFocusCallback(w, onFocus);
    chain.cursorEnter = glfwSetCursorEnterCallback(w, onCursorEnter);
    std::unique_ptr<UiContext> ui(new UiContext);
    ui->window_ = &window;
    ui->cursor_ = window.cursor();
    ui->theme_ = theme;
    ui->wantedPixels_ = fontPixels;
    ui->applyScale();
    return ui;
}

std::unique_ptr<UiContext> UiContext::offscreen(glm::ivec2 displaySize, UiTheme theme, float fontPixels, float contentScale) {
    createContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(displaySize.x), static_cast<float>(displaySize.y));
    io.DeltaTime = 1.0f / 60.0f;
    ImGui_ImplOpenGL3_Init(kGlslVersion);
    mapKeys(io);
    std::unique_ptr<UiContext> ui(new UiContext);
    ui->theme_ = theme;
    ui->wantedPixels_ = fontPixels;
    if (std::isfinite(contentScale) && contentScale > 0) ui->contentScale_ = std::clamp(contentScale, 0.5f, 4.0f);
    ui->applyScale();
    return ui;
}

UiContext::~UiContext() {
    ImGui_ImplOpenGL3_Shutdown();
    if (window_) {
        GLFWwindow* w = window_->glfwHandle();
        glfwSetWindowFocusCallback(w, chain.focus);
        glfwSetCursorEnterCallback(w, chain.cursorEnter);
        chain = GlfwChain{};
        ImGui_ImplGlfw_Shutdown();
    }
    ImGui::DestroyContext();
}

void UiContext::setTheme(UiTheme theme) { theme_ = theme; }

void UiContext::setFontPixels(float pixels) { wantedPixels_ = pixels; }

void UiContext::applyScale() {
    if (window_) {
        float sx = 1, sy = 1;
        glfwGetWindowContentScale(window_->glfwHandle(), &sx, &sy);
        if (std::isfinite(sy) && sy > 0) contentScale_ = std::clamp(sy, 0.5f, 4.0f);
        const double fb = window_->framebufferScale().y;  // 1 while minimised
        if (std::isfinite(fb) && fb > 0) framebufferScale_ = std::clamp(static_cast<float>(fb), 1.0f, 4.0f);
    }
    uiScale_ = std::clamp(contentScale_ / framebufferScale_, 0.5f, 4.0f);
    if (uiScale_ != styledScale_ || theme_ != styledTheme_) {
        buildUiStyle(ImGui::GetStyle(), theme_, uiScale_);
        styledScale_ = uiScale_;
        styledTheme_ = theme_;
    }
    ImGuiIO& io = ImGui::GetIO();
    // The atlas has a pixel per framebuffer pixel; drawn at 1 / framebufferScale_ per screen coordinate.
    io.FontGlobalScale = 1 / framebufferScale_;
    const float pixels = std::round(wantedPixels_ * contentScale_);
    if (pixels == appliedPixels_) return;
    io.Fonts->Clear();
    static bool reportedMissing = false;
    trueType_ = fileExists(kUiFontPath);
    if (trueType_) {
        ImFontConfig config;
        config.OversampleH = 2;  // the atlas stays small; subpixel placement keeps the text even
        trueType_ = io.Fonts->AddFontFromFileTTF(kUiFontPath, pixels, &config) != nullptr;
    }
    if (!trueType_) {
        if (!reportedMissing)
            std::fprintf(stderr, "splinelab: no %s (Debian: fonts-dejavu-core); the UI uses Dear ImGui's built-in font\n", kUiFontPath);
        reportedMissing = true;
        ImFontConfig config;
        config.SizePixels = pixels;
        io.Fonts->AddFontDefault(&config);
    }
    if (appliedPixels_ != 0) {  // the first atlas goes up with the backend's device objects, in the first frame
        ImGui_ImplOpenGL3_DestroyFontsTexture();
        ImGui_ImplOpenGL3_CreateFontsTexture();
    }
    appliedPixels_ = pixels;
}

void UiContext::beginFrame(const std::vector<InputEvent>& events) {
    applyScale();  // between frames, never while one is drawn
    ImGui_ImplOpenGL3_NewFrame();
    if (window_) ImGui_ImplGlfw_NewFrame();  // display size, time, cursor shape; its polled mouse is replaced below
    feedEvents(events);
    ImGui::NewFrame();
}

void UiContext::feedEvents(const std::vector<InputEvent>& events) {
    ImGuiIO& io = ImGui::GetIO();
    for (const InputEvent& e : events) {
        switch (e.type) {
            case InputEvent::Type::Key:
                if (e.action != KeyAction::Repeat && e.key != Key::Unknown)
                    keysDown_[static_cast<std::size_t>(e.key)] = e.action == KeyAction::Press;
                break;
            case InputEvent::Type::Char:
                if (e.codepoint > 0) io.AddInputCharacter(e.codepoint);
                break;
            case InputEvent::Type::MouseButton:
                if (const int b = imguiButton(e.button); b >= 0) buttonsDown_[static_cast<std::size_t>(b)] = e.action == KeyAction::Press;
                cursor_ = e.cursor;
                break;
            case InputEvent::Type::CursorMove:
                cursor_ = e.cursor;
                break;
            case InputEvent::Type::Scroll:
                io.MouseWheelH += static_cast<float>(e.scroll.x);
                io.MouseWheel += static_cast<float>(e.scroll.y);
                break;
            case InputEvent::Type::Drop:
                break;
        }
    }
    for (std::size_t k = 0; k < keysDown_.size(); ++k) io.KeysDown[k] = keysDown_[k];
    auto held = [this](Key left, Key right) {
        return keysDown_[static_cast<std::size_t>(left)] || keysDown_[static_cast<std::size_t>(right)];
    };
    io.KeyCtrl = held(Key::LeftControl, Key::RightControl);
    io.KeyShift = held(Key::LeftShift, Key::RightShift);
    io.KeyAlt = held(Key::LeftAlt, Key::RightAlt);
    io.KeySuper = held(Key::LeftSuper, Key::RightSuper);
    for (std::size_t b = 0; b < buttonsDown_.size(); ++b) io.MouseDown[b] = buttonsDown_[b];
    // The backend leaves the position unknown while the cursor is outside an unfocused window; otherwise the
    // position is where this frame's events left it, not where the cursor is by now.
    if (!window_ || io.MousePos.x != -FLT_MAX) io.MousePos = ImVec2(static_cast<float>(cursor_.x), static_cast<float>(cursor_.y));
}

void UiContext::endFrame() { ImGui::Render(); }
bool UiContext::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool UiContext::wantsText() const { return ImGui::GetIO().WantTextInput; }

void UiContext::draw(unsigned framebuffer, glm::ivec2 size) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, size.x, size.y);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace splinelab
