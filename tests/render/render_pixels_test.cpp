// Pixels drawn headless (OSMesa) against closed forms: a straight line and a circle land where the view
// formula puts them, de Casteljau's points sit where the algorithm puts them, joins have no gaps or spikes.
// Expected pixel positions use the formula written out: col = (x - x0) / (x1 - x0) * W,
// row = (y1 - y) / (y1 - y0) * H (views here have the image's aspect).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "render/renderer.hpp"
#include "render_test_support.hpp"

namespace splinelab {
namespace {

using test::pixel;

class RenderPixels : public ::testing::Test {
protected:
    void SetUp() override {
        std::string error;
        ASSERT_TRUE(test::ensureHeadlessContext(error)) << error;
        renderer_ = Renderer::create(error);
        ASSERT_TRUE(renderer_) << error;
    }

    RgbaImage render(const std::vector<Curve>& curves, const Box2& view, const SceneStyle& style, int w, int h,
                     const SceneFocus& focus = {}) {
        ImageTarget image(w, h);
        renderer_->draw(curves, ViewTransform::fit(view, {w, h}), style, focus, image.target());
        return {w, h, readPixelsRgba(image.target())};
    }

    std::unique_ptr<Renderer> renderer_;
};

Curve curveOf(CurveKind kind, std::vector<Point> pts) {
    Curve c;
    c.kind = kind;
    c.points = std::move(pts);
    return c;
}

Layers only(bool Layers::*layer) {
    Layers l{false, false, false, false, false, false};
    l.*layer = true;
    return l;
}

bool isBackground(const std::uint8_t* p, const Rgba& bg) {
    return std::abs(p[0] - bg.r * 255) < 3 && std::abs(p[1] - bg.g * 255) < 3 && std::abs(p[2] - bg.b * 255) < 3;
}
double colourDistance(const std::uint8_t* p, const Rgba& c) {
    return std::max({std::abs(p[0] - c.r * 255), std::abs(p[1] - c.g * 255), std::abs(p[2] - c.b * 255)});
}

glm::dvec2 expectedPixel(glm::dvec2 w, const Box2& v, int W, int H) {
    return {(w.x - v.min.x) / (v.max.x - v.min.x) * W, (v.max.y - w.y) / (v.max.y - v.min.y) * H};
}

double distanceToSegment(glm::dvec2 q, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 ab = b - a;
    const double h = std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(q - (a + h * ab));
}

TEST_F(RenderPixels, StraightLineLandsWhereTheViewFormulaPutsIt) {
    const Box2 view{{0, 0}, {100, 50}};
    const int W = 800, H = 400;
    const std::vector<Curve> curves{curveOf(CurveKind::Bezier, {{10, 10, 0}, {90, 40, 0}})};
    SceneStyle style;
    style.layers = only(&Layers::curve);
    const RgbaImage img = render(curves, view, style, W, H);
    const glm::dvec2 a = expectedPixel({10, 10}, view, W, H), b = expectedPixel({90, 40}, view, W, H);
    const Palette& pal = paletteFor(Theme::Light);
    int drawn = 0;
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c)
            if (!isBackground(pixel(img, c, r), pal.background)) {
                ++drawn;
                ASSERT_LE(distanceToSegment({c + 0.5, r + 0.5}, a, b), style.lineWidthPx / 2 + 1.0)
                    << "stray pixel at " << c << "," << r;
            }
    EXPECT_GT(drawn, 600);
    for (int i = 0; i <= 100; ++i) {  // every point of the true line is covered by the stroke's colour
        const glm::dvec2 p = a + (b - a) * (i / 100.0);
        EXPECT_LT(colourDistance(pixel(img, int(p.x), int(p.y)), pal.curveColour(0)), 60) << "gap at " << i;
    }
}

TEST_F(RenderPixels, CircleOfBezierPatchesStaysOnTheCircle) {
    // Four cubic patches with the classic k = 4/3 (sqrt 2 - 1): within 0.03% of the radius of a true circle.
    const double R = 20, cx = 50, cy = 25, k = 4.0 / 3 * (std::sqrt(2.0) - 1) * R;
    const std::vector<Curve> curves{curveOf(CurveKind::BezierSpline,
                                            {{cx + R, cy, 0}, {cx + R, cy + k, 0}, {cx + k, cy + R, 0}, {cx, cy + R, 0},
                                             {cx - k, cy + R, 0}, {cx - R, cy + k, 0}, {cx - R, cy, 0},
                                             {cx - R, cy - k, 0}, {cx - k, cy - R, 0}, {cx, cy - R, 0},
                                             {cx + k, cy - R, 0}, {cx + R, cy - k, 0}, {cx + R, cy, 0}})};
    const Box2 view{{0, 0}, {100, 50}};
    const int W = 1000, H = 500;  // 10 px per unit: radius 200 px
    SceneStyle style;
    style.layers = only(&Layers::curve);
    const RgbaImage img = render(curves, view, style, W, H);
    const glm::dvec2 centre = expectedPixel({cx, cy}, view, W, H);
    const double Rpx = R * 10;
    const Palette& pal = paletteFor(Theme::Light);
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c) {
            if (!isBackground(pixel(img, c, r), pal.background)) {
                ASSERT_LE(std::abs(glm::length(glm::dvec2(c + 0.5, r + 0.5) - centre) - Rpx), style.lineWidthPx / 2 + 1.0)
                    << c << "," << r;
            }
        }
    for (int i = 0; i < 720; ++i) {
        const double a = i * std::numbers::pi / 360;
        const glm::dvec2 p = centre + Rpx * glm::dvec2(std::cos(a), std::sin(a));
        EXPECT_LT(colourDistance(pixel(img, int(p.x), int(p.y)), pal.curveColour(0)), 60) << "gap at " << i;
    }
}

TEST_F(RenderPixels, DeCasteljauPointsSitWhereTheAlgorithmPutsThem) {
    const std::vector<Point> P{{1, 1, 0}, {3, 9, 0}, {12, 8, 0}, {15, 2, 0}};
    const double mu = 0.25;
    const Box2 view{{0, 0}, {16, 10}};
    const int W = 800, H = 500;
    SceneStyle style;
    style.layers = only(&Layers::construction);
    SceneFocus focus;
    focus.mu = mu;
    const RgbaImage img = render({curveOf(CurveKind::Bezier, P)}, view, style, W, H, focus);
    // The construction by hand: each level interpolates the previous one at mu.
    std::vector<std::vector<glm::dvec2>> levels{{}};
    for (const Point& p : P) levels[0].push_back({p.x, p.y});
    while (levels.back().size() > 1) {
        std::vector<glm::dvec2> next;
        for (size_t i = 0; i + 1 < levels.back().size(); ++i)
            next.push_back((1 - mu) * levels.back()[i] + mu * levels.back()[i + 1]);
        levels.push_back(next);
    }
    const Palette& pal = paletteFor(Theme::Light);
    for (int l = 1; l <= 2; ++l)
        for (const glm::dvec2& w : levels[l]) {
            const glm::dvec2 p = expectedPixel(w, view, W, H);
            EXPECT_LT(colourDistance(pixel(img, int(p.x), int(p.y)), pal.constructionLevel(l, 3)), 8)
                << "level " << l << " point at " << p.x << "," << p.y;
        }
    // P(mu): the centroid of its colour around the expected place.
    const glm::dvec2 expected = expectedPixel(levels[3][0], view, W, H);
    glm::dvec2 sum{0, 0};
    int n = 0;
    for (int r = int(expected.y) - 12; r <= int(expected.y) + 12; ++r)
        for (int c = int(expected.x) - 12; c <= int(expected.x) + 12; ++c)
            if (colourDistance(pixel(img, c, r), pal.pointOfMu) < 10) {
                sum += glm::dvec2(c + 0.5, r + 0.5);
                ++n;
            }
    ASSERT_GT(n, 30);
    EXPECT_NEAR(sum.x / n, expected.x, 0.35);
    EXPECT_NEAR(sum.y / n, expected.y, 0.35);
}

TEST_F(RenderPixels, SharpJoinHasNoGapNoSpikeAndNoDoubleBlending) {
    // Two straight patches meeting at a right angle; wide line so the join is many pixels.
    const std::vector<Point> P{{10, 10, 0}, {20, 10, 0}, {30, 10, 0}, {40, 10, 0},
                               {40, 20, 0}, {40, 30, 0}, {40, 40, 0}};
    const Box2 view{{0, 0}, {50, 50}};
    const int W = 500, H = 500;
    SceneStyle style;
    style.layers = only(&Layers::curve);
    style.lineWidthPx = 12;
    const RgbaImage img = render({curveOf(CurveKind::BezierSpline, P)}, view, style, W, H);
    const Palette& pal = paletteFor(Theme::Light);
    const Rgba colour = pal.curveColour(0);
    const glm::dvec2 a = expectedPixel({10, 10}, view, W, H), b = expectedPixel({40, 10}, view, W, H),
                     c = expectedPixel({40, 40}, view, W, H);
    for (int r = 0; r < H; ++r)
        for (int col = 0; col < W; ++col) {
            const glm::dvec2 q{col + 0.5, r + 0.5};
            const double d = std::min(distanceToSegment(q, a, b), distanceToSegment(q, b, c));
            const std::uint8_t* p = pixel(img, col, r);
            if (d <= 5.4) {
                ASSERT_LT(colourDistance(p, colour), 3) << "gap at " << col << "," << r;
            }
            if (d >= 7.1) {
                ASSERT_TRUE(isBackground(p, pal.background)) << "spike at " << col << "," << r;
            }
            // Blended exactly once with the union's coverage clamp(w/2 + 0.5 - d, 0, 1): where the two
            // capsules overlap, a second blend would darken the fringe.
            const double cov = std::clamp(style.lineWidthPx / 2 + 0.5 - d, 0.0, 1.0);
            for (int ch = 0; ch < 3; ++ch)
                ASSERT_NEAR(p[ch], 255 * (1 - cov) + 255 * colour[ch] * cov, 3.0) << col << "," << r << " ch " << ch;
        }
}

TEST_F(RenderPixels, ThinLinesFadeInsteadOfVanishing) {
    const Box2 view{{0, 0}, {100, 50}};
    SceneStyle style;
    style.layers = only(&Layers::curve);
    style.lineWidthPx = 0.5f;
    const RgbaImage img = render({curveOf(CurveKind::Bezier, {{0, 25.05, 0}, {100, 25.05, 0}})}, view, style, 200, 100);
    const std::uint8_t* p = pixel(img, 100, 49);  // row 49 holds y = 25.05 at (50 - 25.05) * 2 = 49.9
    EXPECT_LT(p[0], 230);
    EXPECT_GT(p[0], 100);
}

TEST_F(RenderPixels, ThemesSetTheBackground) {
    SceneStyle style;
    style.theme = Theme::Dark;
    style.layers = only(&Layers::curve);
    const RgbaImage img = render({}, {{0, 0}, {1, 1}}, style, 64, 64);
    const Rgba bg = paletteFor(Theme::Dark).background;
    EXPECT_TRUE(isBackground(pixel(img, 0, 0), bg));
    EXPECT_EQ(pixel(img, 63, 63)[3], 255);
}

TEST_F(RenderPixels, SameSceneGivesSamePixels) {
    const std::vector<Curve> curves{curveOf(CurveKind::Bezier, {{1, 1, 0}, {5, 9, 0}, {9, 1, 0}})};
    SceneStyle style;
    style.layers.construction = true;
    SceneFocus focus;
    focus.mu = 0.3;
    const Box2 view{{0, 0}, {10, 10}};
    EXPECT_EQ(render(curves, view, style, 300, 300, focus).rgba, render(curves, view, style, 300, 300, focus).rgba);
}

TEST_F(RenderPixels, CurveStrokesAreCachedPerCurve) {
    std::vector<Curve> curves{curveOf(CurveKind::Bezier, {{1, 1, 0}, {5, 9, 0}, {9, 1, 0}}),
                              curveOf(CurveKind::Bezier, {{1, 2, 0}, {5, 5, 0}, {9, 2, 0}})};
    SceneStyle style;
    ImageTarget image(200, 200);
    ViewTransform view = ViewTransform::fit({{0, 0}, {10, 10}}, {200, 200});
    renderer_->draw(curves, view, style, {}, image.target());
    EXPECT_EQ(renderer_->lastStats().curveUploads, 2);
    renderer_->draw(curves, view, style, {}, image.target());
    EXPECT_EQ(renderer_->lastStats().curveUploads, 0);
    curves[1].points[1].y = 6;
    renderer_->draw(curves, view, style, {}, image.target());
    EXPECT_EQ(renderer_->lastStats().curveUploads, 1);
    view = view.zoomedAbout({100, 100}, 2);
    renderer_->draw(curves, view, style, {}, image.target());
    EXPECT_EQ(renderer_->lastStats().curveUploads, 2);
}

}  // namespace
}  // namespace splinelab
