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
#include <cmath>
#include <cstdio>
#include <vector>

#include "platform/window.hpp"

namespace splinelab {

namespace {

constexpr const char* kGlslVersion = "#version 330 core";

// Dear ImGui's GLFW backend sees each input callback first, then the window's own (which queues the event
// for the application). One chain per process, as there is one Dear ImGui context.
struct GlfwChain {
    GLFWmousebuttonfun mouseButton = nullptr;
    GLFWscrollfun scroll = nullptr;
    GLFWkeyfun key = nullptr;
    GLFWcharfun character = nullptr;
    GLFWwindowfocusfun focus = nullptr;
    GLFWcursorenterfun cursorEnter = nullptr;
    // Dear ImGui 1.86 reads key state once per frame: a key pressed and released within one frame would never
    // be seen down. Such releases reach ImGui only after the next NewFrame (see forwardDeferredReleases).
    std::vector<int> pressedThisFrame;
    struct Release {
        int key, scancode, mods;
    };
    std::vector<Release> deferredReleases;
};
GlfwChain chain;

void onMouseButton(GLFWwindow* w, int button, int action, int mods) {
    ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods);
    if (chain.mouseButton) chain.mouseButton(w, button, action, mods);
}
void onScroll(GLFWwindow* w, double dx, double dy) {
    ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
    if (chain.scroll) chain.scroll(w, dx, dy);
}
void onKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
    std::vector<int>& pressed = chain.pressedThisFrame;
    if (action == GLFW_PRESS) pressed.push_back(key);
    if (action == GLFW_RELEASE && std::find(pressed.begin(), pressed.end(), key) != pressed.end())
        chain.deferredReleases.push_back({key, scancode, mods});
    else
        ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
    if (chain.key) chain.key(w, key, scancode, action, mods);
}
void onChar(GLFWwindow* w, unsigned c) {
    ImGui_ImplGlfw_CharCallback(w, c);
    if (chain.character) chain.character(w, c);
}
void onFocus(GLFWwindow* w, int focused) {
    ImGui_ImplGlfw_WindowFocusCallback(w, focused);
    if (chain.focus) chain.focus(w, focused);
}
void onCursorEnter(GLFWwindow* w, int entered) {
    ImGui_ImplGlfw_CursorEnterCallback(w, entered);
    if (chain.cursorEnter) chain.cursorEnter(w, entered);
}

// After ImGui::NewFrame has seen this frame's presses.
void forwardDeferredReleases(GLFWwindow* w) {
    chain.pressedThisFrame.clear();
    std::vector<GlfwChain::Release> releases = std::move(chain.deferredReleases);
    chain.deferredReleases.clear();
    for (const GlfwChain::Release& r : releases) ImGui_ImplGlfw_KeyCallback(w, r.key, r.scancode, GLFW_RELEASE, r.mods);
}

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
    ImGui_ImplGlfw_InitForOpenGL(w, false);  // false: the callbacks are chained here, around the deferral
    ImGui_ImplOpenGL3_Init(kGlslVersion);
    chain = GlfwChain{};
    chain.mouseButton = glfwSetMouseButtonCallback(w, onMouseButton);
    chain.scroll = glfwSetScrollCallback(w, onScroll);
    chain.key = glfwSetKeyCallback(w, onKey);
    chain.character = glfwSetCharCallback(w, onChar);
    chain.focus = glfwSetWindowFocusCallback(w, onFocus);
    chain.cursorEnter = glfwSetCursorEnterCallback(w, onCursorEnter);
    std::unique_ptr<UiContext> ui(new UiContext);
    ui->window_ = &window;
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
        glfwSetMouseButtonCallback(w, chain.mouseButton);
        glfwSetScrollCallback(w, chain.scroll);
        glfwSetKeyCallback(w, chain.key);
        glfwSetCharCallback(w, chain.character);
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

void UiContext::beginFrame() {
    applyScale();  // between frames, never while one is drawn
    ImGui_ImplOpenGL3_NewFrame();
    if (window_) ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (window_) forwardDeferredReleases(window_->glfwHandle());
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
