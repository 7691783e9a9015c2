// The UI's style at a content scale: Dear ImGui's sizes (padding, spacing, scrollbar, grabs) times the scale, built
// from Dear ImGui's defaults each time, so that a theme or scale applied again never scales twice.
#include <gtest/gtest.h>

#include <imgui.h>

#include <cmath>
#include <cstring>
#include <string>

#include "platform/offscreen_context.hpp"
#include "platform/ui_context.hpp"

namespace splinelab {
namespace {

// The sizes ScaleAllSizes scales, each as Dear ImGui's default times k, rounded down to a whole pixel as Dear ImGui
// documents; and the outline of frames, 1 at any scale.
void expectSizesScaledBy(const ImGuiStyle& s, float k) {
    const ImGuiStyle d;
    auto v = [k](ImVec2 a) { return ImVec2(std::floor(a.x * k), std::floor(a.y * k)); };
    auto eq = [](ImVec2 a, ImVec2 b) { return a.x == b.x && a.y == b.y; };
    EXPECT_TRUE(eq(s.WindowPadding, v(d.WindowPadding))) << s.WindowPadding.x << " at " << k;
    EXPECT_TRUE(eq(s.FramePadding, v(d.FramePadding))) << s.FramePadding.x << " at " << k;
    EXPECT_TRUE(eq(s.ItemSpacing, v(d.ItemSpacing))) << s.ItemSpacing.x << " at " << k;
    EXPECT_TRUE(eq(s.ItemInnerSpacing, v(d.ItemInnerSpacing)));
    EXPECT_TRUE(eq(s.CellPadding, v(d.CellPadding)));
    EXPECT_TRUE(eq(s.WindowMinSize, v(d.WindowMinSize)));
    EXPECT_EQ(s.IndentSpacing, std::floor(d.IndentSpacing * k));
    EXPECT_EQ(s.ScrollbarSize, std::floor(d.ScrollbarSize * k)) << "at " << k;
    EXPECT_EQ(s.GrabMinSize, std::floor(d.GrabMinSize * k));
    EXPECT_EQ(s.ScrollbarRounding, std::floor(d.ScrollbarRounding * k));
    EXPECT_EQ(s.FrameBorderSize, 1);
}

bool sameColours(const ImGuiStyle& a, const ImGuiStyle& b) { return std::memcmp(a.Colors, b.Colors, sizeof(a.Colors)) == 0; }

TEST(UiStyle, TheThemesColoursAndDearImGuisSizesTimesTheScale) {
    ImGuiStyle light, dark;
    ImGui::StyleColorsLight(&light);
    ImGui::StyleColorsDark(&dark);
    for (const float k : {1.0f, 1.5f, 2.0f, 3.0f}) {
        ImGuiStyle s;
        buildUiStyle(s, UiTheme::Light, k);
        expectSizesScaledBy(s, k);
        EXPECT_TRUE(sameColours(s, light));
        buildUiStyle(s, UiTheme::Dark, k);
        expectSizesScaledBy(s, k);
        EXPECT_TRUE(sameColours(s, dark));
    }
}

TEST(UiStyle, BuiltOverAScaledStyleItIsScaledOnce) {
    ImGuiStyle s;
    buildUiStyle(s, UiTheme::Light, 2);
    buildUiStyle(s, UiTheme::Light, 2);  // over a style already at scale 2: still 2, not 4
    expectSizesScaledBy(s, 2);
    buildUiStyle(s, UiTheme::Dark, 2);
    expectSizesScaledBy(s, 2);
    buildUiStyle(s, UiTheme::Light, 1);  // and back to 1 exactly
    expectSizesScaledBy(s, 1);
}

void frame(UiContext& ui) {
    ui.beginFrame();
    ui.endFrame();
}

// A UI at content scale 2 (as a window on a monitor of Xft.dpi 192): the font's atlas and the style's sizes are
// twice scale 1's, and stay so through theme changes and further frames.
TEST(UiStyle, AContextAtScaleTwoScalesItsFontAndStyleOnceThroughThemeChanges) {
    std::string error;
    const std::unique_ptr<OffscreenContext> gl = OffscreenContext::create(error);
    ASSERT_TRUE(gl) << error;
    const std::unique_ptr<UiContext> ui = UiContext::offscreen({640, 400}, UiTheme::Light, 16, 2);
    EXPECT_EQ(ui->uiScale(), 2);
    frame(*ui);
    EXPECT_EQ(ui->fontPixels(), 32);
    expectSizesScaledBy(ImGui::GetStyle(), 2);
    ui->setTheme(UiTheme::Dark);
    frame(*ui);
    frame(*ui);
    expectSizesScaledBy(ImGui::GetStyle(), 2);
    ImGuiStyle dark;
    ImGui::StyleColorsDark(&dark);
    EXPECT_TRUE(sameColours(ImGui::GetStyle(), dark));
    ui->setTheme(UiTheme::Light);
    frame(*ui);
    expectSizesScaledBy(ImGui::GetStyle(), 2);
    ui->beginFrame();  // the menu bar's height follows: a frame is the font plus twice the scaled padding
    EXPECT_EQ(ImGui::GetFrameHeight(), 32 + 2 * std::floor(ImGuiStyle().FramePadding.y * 2));
    ui->endFrame();
}

TEST(UiStyle, AContextAtScaleOneHasDearImGuisSizes) {
    std::string error;
    const std::unique_ptr<OffscreenContext> gl = OffscreenContext::create(error);
    ASSERT_TRUE(gl) << error;
    const std::unique_ptr<UiContext> ui = UiContext::offscreen({640, 400}, UiTheme::Dark, 16);
    EXPECT_EQ(ui->uiScale(), 1);
    frame(*ui);
    EXPECT_EQ(ui->fontPixels(), 16);
    expectSizesScaledBy(ImGui::GetStyle(), 1);
}

}  // namespace
}  // namespace splinelab
