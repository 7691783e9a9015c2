// A real consumer of our files: the SVG that `export` writes, rasterised by librsvg (rsvg-convert) at the
// same size, lands on the same pixels as `render --show curve` (ink masks compared with a 2 px tolerance).
#include <gtest/gtest.h>

#include <cstdlib>

#include "render_test_support.hpp"

namespace splinelab {
namespace {

// Curves only, dark enough to be ink; both pictures are white elsewhere.
std::vector<bool> inkMask(const RgbaImage& img) {
    std::vector<bool> mask(static_cast<size_t>(img.width) * img.height);
    for (int r = 0; r < img.height; ++r)
        for (int c = 0; c < img.width; ++c) {
            const std::uint8_t* p = test::pixel(img, c, r);
            mask[static_cast<size_t>(r) * img.width + c] = std::min({p[0], p[1], p[2]}) < 150;
        }
    return mask;
}

// The share of a's ink pixels with no ink of b within radius pixels (Chebyshev distance).
double unmatchedShare(const std::vector<bool>& a, const std::vector<bool>& b, int w, int h, int radius) {
    int ink = 0, unmatched = 0;
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < w; ++c) {
            if (!a[static_cast<size_t>(r) * w + c]) continue;
            ++ink;
            bool found = false;
            for (int dr = -radius; dr <= radius && !found; ++dr)
                for (int dc = -radius; dc <= radius && !found; ++dc) {
                    const int rr = r + dr, cc = c + dc;
                    found = rr >= 0 && rr < h && cc >= 0 && cc < w && b[static_cast<size_t>(rr) * w + cc];
                }
            unmatched += !found;
        }
    return ink ? double(unmatched) / ink : 1.0;
}

TEST(SvgCrossCheck, RsvgRasterOfTheExportMatchesTheRender) {
    if (std::system("command -v rsvg-convert >/dev/null 2>&1") != 0) GTEST_SKIP() << "rsvg-convert not installed";
    // The view is 16 x 10, so export's 1000 px long side gives a 1000 x 625 picture of the same aspect.
    const std::string doc = test::sourcePath("tests/render/data/crosscheck.json");
    const std::string svg = test::buildPath("render-crosscheck/export.svg");
    const std::string svgPng = test::buildPath("render-crosscheck/rsvg.png");
    const std::string ours = test::buildPath("render-crosscheck/render.png");
    ASSERT_EQ(test::runSplinelab("export '" + doc + "' --format svg -o '" + svg + "'"), 0);
    ASSERT_EQ(std::system(("rsvg-convert -w 1000 -h 625 -b white -o '" + svgPng + "' '" + svg + "'").c_str()), 0);
    ASSERT_EQ(test::runSplinelab("render '" + doc + "' -o '" + ours + "' --size 1000x625 --show curve"), 0);
    const PngReadResult a = readPng(svgPng), b = readPng(ours);
    ASSERT_TRUE(a.error.empty()) << a.error;
    ASSERT_TRUE(b.error.empty()) << b.error;
    ASSERT_EQ(a.image.width, b.image.width);
    ASSERT_EQ(a.image.height, b.image.height);
    const std::vector<bool> ma = inkMask(a.image), mb = inkMask(b.image);
    const int w = a.image.width, h = a.image.height;
    EXPECT_GT(std::count(ma.begin(), ma.end(), true), 5000);
    EXPECT_LT(unmatchedShare(ma, mb, w, h, 2), 0.002) << "rsvg ink missing from the render: " << svgPng << " vs " << ours;
    EXPECT_LT(unmatchedShare(mb, ma, w, h, 2), 0.002) << "render ink missing from rsvg: " << ours << " vs " << svgPng;
}

}  // namespace
}  // namespace splinelab
