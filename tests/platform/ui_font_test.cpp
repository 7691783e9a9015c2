// The UI's font: DejaVu Sans from fonts-dejavu-core when it is installed, at the size asked for, and a new size
// applied between frames by rebuilding the atlas.
#include <gtest/gtest.h>

#include <imgui.h>

#include <cstdio>
#include <string>

#include "platform/offscreen_context.hpp"
#include "platform/ui_context.hpp"

namespace splinelab {
namespace {

bool installed(const char* path) {
    std::FILE* f = std::fopen(path, "rb");
    if (f) std::fclose(f);
    return f != nullptr;
}

float frameFontSize(UiContext& ui) {
    ui.beginFrame();
    const float size = ImGui::GetFontSize();
    ui.endFrame();
    return size;
}

TEST(UiFont, DejaVuSansAtTheAskedSizeThenANewSizeBetweenFrames) {
    std::string error;
    const std::unique_ptr<OffscreenContext> gl = OffscreenContext::create(error);
    ASSERT_TRUE(gl) << error;
    const std::unique_ptr<UiContext> ui = UiContext::offscreen({320, 200}, UiTheme::Light, 20);
    EXPECT_EQ(frameFontSize(*ui), 20);
    EXPECT_EQ(ui->fontPixels(), 20);  // offscreen: a content scale of 1
    const ImFontAtlas& atlas = *ImGui::GetIO().Fonts;
    ASSERT_EQ(atlas.Fonts.Size, 1);
    const std::string name = atlas.ConfigData[0].Name;
    if (installed(kUiFontPath)) {
        EXPECT_TRUE(ui->fontIsTrueType());
        EXPECT_NE(name.find("DejaVuSans.ttf"), std::string::npos) << name;
    } else {
        EXPECT_FALSE(ui->fontIsTrueType());  // the fallback: Dear ImGui's own font, at the same size
    }
    ui->setFontPixels(13);
    EXPECT_EQ(frameFontSize(*ui), 13);
    ui->beginFrame();  // a line of text is as tall as the font
    EXPECT_EQ(ImGui::CalcTextSize("Hg").y, 13);
    ui->endFrame();
}

}  // namespace
}  // namespace splinelab
