// Golden images: every line of figures.txt rendered by the real CLI and compared with tests/golden/NAME.png,
// with a tolerance for anti-aliasing. Regenerate: scripts/update-goldens.sh (SPLINELAB_UPDATE_GOLDENS=1).
#include <gtest/gtest.h>

#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render_test_support.hpp"

namespace splinelab {
namespace {

// A pixel differs when a channel is off by more than this (anti-aliasing noise across Mesa versions is
// smaller); an image fails when more than this share of its pixels differ.
constexpr int kChannelThreshold = 40;
constexpr double kMaxDifferingShare = 0.002;

struct Figure {
    std::string name, document, flags;
};

std::vector<Figure> loadFigures() {
    std::vector<Figure> figures;
    std::ifstream in(test::sourcePath("tests/render/figures.txt"));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        Figure f;
        words >> f.name >> f.document;
        std::getline(words, f.flags);
        if (!f.name.empty()) figures.push_back(f);
    }
    return figures;
}

class Golden : public ::testing::TestWithParam<Figure> {};

TEST_P(Golden, MatchesTheStoredImage) {
    const Figure& f = GetParam();
    const std::string actualPath = test::buildPath("render-golden/actual/" + f.name + ".png");
    const std::string errPath = test::buildPath("render-golden/actual/" + f.name + ".stderr");
    const int rc = test::runSplinelab("render '" + test::sourcePath(f.document) + "' -o '" + actualPath + "' " + f.flags,
                                      errPath);
    ASSERT_EQ(rc, 0) << test::readText(errPath);
    const std::string goldenPath = test::sourcePath("tests/golden/" + f.name + ".png");
    if (std::getenv("SPLINELAB_UPDATE_GOLDENS")) {
        std::filesystem::copy_file(actualPath, goldenPath, std::filesystem::copy_options::overwrite_existing);
        GTEST_SKIP() << "updated " << goldenPath;
    }
    const PngReadResult golden = readPng(goldenPath), actual = readPng(actualPath);
    ASSERT_TRUE(actual.error.empty()) << actual.error;
    ASSERT_TRUE(golden.error.empty()) << golden.error << " (create it with scripts/update-goldens.sh)";
    const test::ImageDiff d = test::compareImages(golden.image, actual.image, kChannelThreshold);
    if (d.share > kMaxDifferingShare) {
        const std::string diffPath = test::buildPath("render-golden/diff/" + f.name + ".png");
        if (!d.diff.rgba.empty()) writePngAtomic(diffPath, d.diff.rgba, d.diff.width, d.diff.height);
        FAIL() << f.name << ": " << d.differing << " pixels (" << 100 * d.share << "%) differ by more than "
               << kChannelThreshold << " (largest difference " << d.maxChannelDiff << ")\n  expected: " << goldenPath
               << "\n  actual:   " << actualPath << "\n  diff:     " << diffPath
               << "\n  if the change is intended: scripts/update-goldens.sh";
    }
}

std::string testName(const ::testing::TestParamInfo<Figure>& info) {
    std::string s = info.param.name;
    for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return s;
}

INSTANTIATE_TEST_SUITE_P(Figures, Golden, ::testing::ValuesIn(loadFigures()), testName);

TEST(GoldenList, EveryBundledLectureDocumentHasAFigure) {
    const std::vector<Figure> figures = loadFigures();
    for (const std::string folder : {"assets/lecture/", "assets/beyond/"}) {  // the tour's stops, lecture and beyond
        for (const auto& entry : std::filesystem::directory_iterator(test::sourcePath(folder))) {
            const std::string rel = folder + entry.path().filename().string();
            EXPECT_TRUE(std::any_of(figures.begin(), figures.end(), [&](const Figure& f) { return f.document == rel; }))
                << rel << " is not in tests/render/figures.txt";
        }
    }
}

}  // namespace
}  // namespace splinelab
