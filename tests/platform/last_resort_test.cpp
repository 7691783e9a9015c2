// A failed assertion inside Dear ImGui (Debian's libimgui.a, built with asserts on) ends the program only after the
// registered saveWork has run, with one line that says what failed (platform/last_resort.hpp).
#include <gtest/gtest.h>

#include <imgui.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "platform/last_resort.hpp"

namespace splinelab {
namespace {

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeMarker(const std::string& path) {
    if (std::FILE* f = std::fopen(path.c_str(), "w")) {
        std::fputs("saved", f);
        std::fclose(f);
    }
}

TEST(LastResortDeathTest, ALibraryAssertionSavesTheWorkThenEnds) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const std::string marker = testing::TempDir() + "splinelab_last_resort_marker";
    std::remove(marker.c_str());
    EXPECT_DEATH(
        {
            const LastResort guard([&marker] { writeMarker(marker); });
            ImGui::CreateContext();
            ImGui::End();  // no window to end: IM_ASSERT(g.CurrentWindowStack.Size > 0) inside libimgui.a
        },
        "splinelab: internal error: .*CurrentWindowStack.*\n.*writing the recovery copy");
    EXPECT_EQ(readFile(marker), "saved");
    std::remove(marker.c_str());
}

TEST(LastResortDeathTest, AnUncaughtExceptionSavesTheWorkThenEnds) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const std::string marker = testing::TempDir() + "splinelab_last_resort_marker2";
    std::remove(marker.c_str());
    EXPECT_DEATH(
        {
            const LastResort guard([&marker] { writeMarker(marker); });
            std::terminate();
        },
        "splinelab: internal error: ");
    EXPECT_EQ(readFile(marker), "saved");
    std::remove(marker.c_str());
}

TEST(LastResort, NothingRunsWhileNothingFails) {
    int calls = 0;
    { const LastResort guard([&calls] { ++calls; }); }
    EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace splinelab
