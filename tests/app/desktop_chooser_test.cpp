// The desktop's file chooser: which program is run with which arguments (or none: the built-in browser), and
// its answer read without blocking, with fake zenity / kdialog scripts on PATH standing in for the real ones.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/stat.h>

#include "editor/files/desktop_chooser.hpp"
#include "editor_test_support.hpp"

using namespace splinelab;

namespace {

using test::ScopedEnv;

class Chooser : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() / ("splinelab-chooser-" + std::to_string(::getpid()));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    // A program on the fake PATH that runs body (sh).
    void fake(const std::string& name, const std::string& body) {
        const std::filesystem::path p = dir_ / name;
        std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
        ::chmod(p.c_str(), 0755);
    }
    std::optional<ChooserResult> waitFor(ChooserProcess& c) {
        for (int i = 0; i < 500; ++i) {
            if (auto r = c.poll()) return r;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return std::nullopt;
    }
    std::filesystem::path dir_;
};

ChooserRequest openJson() {
    ChooserRequest r;
    r.title = "Open";
    r.start = "/data/";
    r.extensions = {".json"};
    return r;
}

TEST_F(Chooser, ZenityFirstWithTheDialogsTypesAndStart) {
    fake("zenity", "exit 0");
    fake("kdialog", "exit 0");
    ScopedEnv path("PATH", dir_.c_str()), display("DISPLAY", ":0"), choice("SPLINELAB_FILE_CHOOSER", nullptr);
    const auto open = desktopChooserCommand(openJson());
    ASSERT_TRUE(open);
    EXPECT_EQ(*open, (std::vector<std::string>{"zenity", "--file-selection", "--title=Open", "--filename=/data/", "--file-filter=*.json"}));
    ChooserRequest save = openJson();
    save.save = true;
    const auto saving = desktopChooserCommand(save);
    ASSERT_TRUE(saving);
    EXPECT_NE(std::find(saving->begin(), saving->end(), "--save"), saving->end());
    EXPECT_NE(std::find(saving->begin(), saving->end(), "--confirm-overwrite"), saving->end());
}

TEST_F(Chooser, KdialogWhenThereIsNoZenity) {
    fake("kdialog", "exit 0");
    ScopedEnv path("PATH", dir_.c_str()), display("DISPLAY", ":0"), choice("SPLINELAB_FILE_CHOOSER", nullptr);
    const auto open = desktopChooserCommand(openJson());
    ASSERT_TRUE(open);
    EXPECT_EQ(*open, (std::vector<std::string>{"kdialog", "--title", "Open", "--getopenfilename", "/data/", "*.json"}));
}

TEST_F(Chooser, TheBuiltInBrowserWithoutAChooserADisplayOrWhenAskedFor) {
    fake("zenity", "exit 0");
    {
        ScopedEnv path("PATH", (dir_ / "none").c_str()), display("DISPLAY", ":0"), choice("SPLINELAB_FILE_CHOOSER", nullptr);
        EXPECT_FALSE(desktopChooserCommand(openJson())) << "neither program installed";
    }
    {
        ScopedEnv path("PATH", dir_.c_str()), display("DISPLAY", nullptr), wayland("WAYLAND_DISPLAY", nullptr),
            choice("SPLINELAB_FILE_CHOOSER", nullptr);
        EXPECT_FALSE(desktopChooserCommand(openJson())) << "no display";
    }
    {
        ScopedEnv path("PATH", dir_.c_str()), display("DISPLAY", ":0"), choice("SPLINELAB_FILE_CHOOSER", "builtin");
        EXPECT_FALSE(desktopChooserCommand(openJson())) << "SPLINELAB_FILE_CHOOSER=builtin";
    }
}

TEST_F(Chooser, TheChosenPathIsReadWithoutBlocking) {
    fake("zenity", "sleep 0.3; echo '/home/u/my curves.json'");
    ScopedEnv path("PATH", (dir_.string() + ":/usr/bin:/bin").c_str());
    ChooserProcess c;
    std::string error;
    ASSERT_TRUE(c.start({"zenity", "--file-selection"}, error)) << error;
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(c.poll()) << "the chooser is still open";
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(100)) << "poll does not wait";
    const std::optional<ChooserResult> r = waitFor(c);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->outcome, ChooserResult::Outcome::Chosen);
    EXPECT_EQ(r->path, "/home/u/my curves.json");
    EXPECT_FALSE(c.running());
}

TEST_F(Chooser, CancelAndFailureAreTold) {
    fake("zenity", "exit 1");
    fake("broken", "exit 5");
    ScopedEnv path("PATH", (dir_.string() + ":/usr/bin:/bin").c_str());
    ChooserProcess c;
    std::string error;
    ASSERT_TRUE(c.start({"zenity"}, error));
    std::optional<ChooserResult> r = waitFor(c);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->outcome, ChooserResult::Outcome::Cancelled);
    ASSERT_TRUE(c.start({"broken"}, error));
    r = waitFor(c);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->outcome, ChooserResult::Outcome::Failed);
    EXPECT_EQ(r->error, "the file chooser ended with status 5");
    EXPECT_FALSE(c.start({"no-such-chooser-program"}, error));
    EXPECT_NE(error.find("cannot run no-such-chooser-program"), std::string::npos) << error;
}

}  // namespace
