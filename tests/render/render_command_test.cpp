// The contract of `splinelab render`: no display needed, default size, same inputs give the same bytes,
// bad input exits 2 with one line and writes nothing, and the output is replaced atomically.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "render_test_support.hpp"

namespace splinelab {
namespace {

namespace fs = std::filesystem;

std::string doc() { return '\'' + test::sourcePath("tests/render/data/every-kind.json") + "'"; }

fs::path freshDir(const std::string& name) {
    const fs::path dir = test::buildPath("render-cli/" + name + "/x");
    fs::remove_all(fs::path(dir).parent_path());
    fs::create_directories(fs::path(dir).parent_path());
    return fs::path(dir).parent_path();
}

TEST(RenderCommand, NeedsNoDisplayAndDefaultsTo1280x720) {
    const fs::path dir = freshDir("default");
    const std::string out = (dir / "out.png").string();
    ASSERT_EQ(test::runSplinelab("render " + doc() + " -o '" + out + "'", "/dev/null"), 0);
    // And again with no DISPLAY at all.
    ASSERT_EQ(std::system(("env -u DISPLAY -u WAYLAND_DISPLAY '" + std::string(SPLINELAB_EXE) + "' render " + doc() +
                           " -o '" + out + "'").c_str()), 0);
    const PngReadResult png = readPng(out);
    ASSERT_TRUE(png.error.empty()) << png.error;
    EXPECT_EQ(png.image.width, 1280);
    EXPECT_EQ(png.image.height, 720);
}

TEST(RenderCommand, SameInputsGiveTheSameBytes) {
    const fs::path dir = freshDir("same");
    const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string();
    const std::string flags = " --size 320x200 --mu 0.3 --theme dark --show curve,points,polygon,construction,grid,ui";
    ASSERT_EQ(test::runSplinelab("render " + doc() + " -o '" + a + "'" + flags), 0);
    ASSERT_EQ(test::runSplinelab("render " + doc() + " -o '" + b + "'" + flags), 0);
    EXPECT_EQ(test::readText(a), test::readText(b));
    EXPECT_FALSE(test::readText(a).empty());
}

TEST(RenderCommand, BadInputExitsTwoWithOneLineAndWritesNothing) {
    const fs::path dir = freshDir("bad");
    const std::string out = (dir / "out.png").string();
    const fs::path badDoc = dir / "bad.json";
    { std::ofstream(badDoc) << "{\"splinelab\": 1, \"curves\": [{\"kind\": \"bezier\", \"points\": [[0, 0]]}]}"; }
    const std::vector<std::string> cases = {
        doc() + " --size 0x10",          doc() + " --size 10",          doc() + " --size 20000x10",
        doc() + " --size -5x10",         doc() + " --mu 1.5",           doc() + " --mu -0.1",
        doc() + " --mu nan",             doc() + " --show curve,bogus", doc() + " --show ,curve",
        doc() + " --theme purple",       '\'' + (dir / "missing.json").string() + "'",
        '\'' + badDoc.string() + "'",
    };
    for (const std::string& args : cases) {
        const std::string err = (dir / "stderr.txt").string();
        EXPECT_EQ(test::runSplinelab("render " + args + " -o '" + out + "'", err), 2) << args;
        const std::string message = test::readText(err);
        EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << args << ": " << message;
        EXPECT_EQ(message.rfind("splinelab: ", 0), 0u) << message;
        EXPECT_FALSE(fs::exists(out)) << args;
    }
    EXPECT_EQ(test::runSplinelab("render " + doc() + " -o '" + (dir / "no/such/dir/out.png").string() + "'"), 2);
}

TEST(RenderCommand, ReplacesTheOutputWholeAndLeavesNoTemporaryFiles) {
    const fs::path dir = freshDir("atomic");
    const std::string out = (dir / "out.png").string();
    { std::ofstream(out) << "old"; }
    EXPECT_EQ(test::runSplinelab("render " + doc() + " -o '" + out + "' --mu 7"), 2);
    EXPECT_EQ(test::readText(out), "old");  // a failed render leaves the old file as it was
    ASSERT_EQ(test::runSplinelab("render " + doc() + " -o '" + out + "' --size 100x80"), 0);
    EXPECT_TRUE(readPng(out).error.empty());
    int files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 1);
}

TEST(RenderCommand, EveryBundledDocumentRenders) {
    const fs::path dir = freshDir("bundled");
    for (const auto& entry : fs::directory_iterator(test::sourcePath("assets"), fs::directory_options::none)) {
        if (!entry.is_directory()) continue;
        for (const auto& f : fs::recursive_directory_iterator(entry.path())) {
            if (f.path().extension() != ".json") continue;
            const std::string err = (dir / "stderr.txt").string();
            EXPECT_EQ(test::runSplinelab("render '" + f.path().string() + "' -o '" + (dir / "o.png").string() +
                                             "' --size 160x100",
                                         err),
                      0)
                << f.path() << ": " << test::readText(err);
        }
    }
}

}  // namespace
}  // namespace splinelab
