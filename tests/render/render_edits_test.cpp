// The renderer following edits (headless GL): after drags, zooms and pans told through SceneEdits, a long
// curve's picture is the picture a fresh renderer draws of the same document, pixel for pixel, while each drag
// flattens only the patches it changes and uploads a few hundred bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render/renderer.hpp"
#include "render_test_support.hpp"

namespace splinelab {
namespace {

class RenderEdits : public ::testing::Test {
protected:
    void SetUp() override {
        std::string error;
        ASSERT_TRUE(test::ensureHeadlessContext(error)) << error;
        renderer_ = Renderer::create(error);
        ASSERT_TRUE(renderer_) << error;
    }
    std::vector<std::uint8_t> freshPicture(const std::vector<Curve>& curves, const ViewTransform& view,
                                           const SceneStyle& style) {
        std::string error;
        auto fresh = Renderer::create(error);
        ImageTarget image(view.size.x, view.size.y);
        fresh->draw(curves, view, style, {}, image.target());
        return readPixelsRgba(image.target());
    }
    std::unique_ptr<Renderer> renderer_;
};

TEST_F(RenderEdits, FollowedEditsDrawWhatAFreshRendererDraws) {
    std::mt19937_64 gen(8);
    std::uniform_real_distribution<double> u(-1, 1);
    Curve h;
    h.kind = CurveKind::Hermite;
    for (int i = 0; i < 3000; ++i) h.points.push_back(Point(i / 3.0, 200 + 120 * std::sin(i * 0.05), 0.0));
    Curve s;
    s.kind = CurveKind::BezierSpline;
    for (int i = 0; i <= 3 * 800; ++i) s.points.push_back(Point(i / 2.4, 250 + 100 * u(gen), 0.0));
    std::vector<Curve> curves{h, s};
    SceneStyle style;
    style.layers.grid = false;
    ViewTransform view = ViewTransform::fit(Box2{{0, 0}, {1000, 400}}, {320, 160}).zoomedAbout({160, 80}, 3);
    ImageTarget image(320, 160);
    SceneEdits edits;
    edits.all();
    for (int step = 0; step < 24; ++step) {
        if (step % 6 == 5) {
            view = view.panned({u(gen) * 120, u(gen) * 40});
        } else {
            const int ci = step % 2;
            Curve& c = curves[static_cast<size_t>(ci)];
            // A point near the middle of the view, so the change shows.
            const glm::dvec2 centre = view.pixelToWorld({160, 80});
            int i = 0;
            for (int k = 0; k < static_cast<int>(c.points.size()); ++k)
                if (std::abs(c.points[static_cast<size_t>(k)].x - centre.x) < std::abs(c.points[static_cast<size_t>(i)].x - centre.x)) i = k;
            c.points[static_cast<size_t>(i)] += Point(u(gen) * 40, u(gen) * 40, 0.0);
            edits.points(ci, i, i);
        }
        renderer_->draw(curves, view, style, {}, image.target(), &edits);
        const bool dragged = step % 6 != 5 && step > 0;
        edits.clear();
        if (dragged) {
            EXPECT_LE(renderer_->lastStats().patchesFlattened, 4) << "step " << step;
            EXPECT_LE(renderer_->lastStats().curveUploads, 1) << "step " << step;
        }
        const std::vector<std::uint8_t> got = readPixelsRgba(image.target());
        ASSERT_EQ(got, freshPicture(curves, view, style)) << "step " << step;
    }
}

TEST_F(RenderEdits, CurvesAddedAndRemovedFreeTheirBuffers) {
    Curve a;
    a.kind = CurveKind::Bezier;
    a.points = {Point(0, 0, 0), Point(5, 9, 0), Point(10, 0, 0)};
    std::vector<Curve> curves{a, a};
    curves[1].points[1].y = 3;
    const ViewTransform view = ViewTransform::fit(Box2{{0, 0}, {10, 10}}, {100, 100});
    ImageTarget image(100, 100);
    SceneEdits edits;
    edits.all();
    SceneStyle style;
    renderer_->draw(curves, view, style, {}, image.target(), &edits);
    edits.clear();
    curves.erase(curves.begin());
    edits.removed(0);
    renderer_->draw(curves, view, style, {}, image.target(), &edits);
    EXPECT_EQ(renderer_->lastStats().curveUploads, 0);  // the remaining curve kept its strokes
    EXPECT_EQ(readPixelsRgba(image.target()), freshPicture(curves, view, style));
}

// A one-off render (no kept strokes, everything streamed) and draws in pieces of any size give the picture of
// the editor's renderer drawing each batch in one go, pixel for pixel: every layer, several chunks in view.
TEST(RenderPieces, StreamedAndPiecewiseDrawWhatOneGoDraws) {
    std::string error;
    ASSERT_TRUE(test::ensureHeadlessContext(error)) << error;
    std::mt19937_64 gen(5);
    std::uniform_real_distribution<double> u(-1, 1);
    Curve h;
    h.kind = CurveKind::Hermite;
    for (int i = 0; i < 2000; ++i) h.points.push_back(Point(i / 2.0, 200 + 120 * std::sin(i * 0.05) + 8 * u(gen), 0.0));
    Curve s;
    s.kind = CurveKind::BezierSpline;
    for (int i = 0; i <= 3 * 700; ++i) s.points.push_back(Point(i / 2.1, 250 + 100 * u(gen), 0.0));
    Curve b;
    b.kind = CurveKind::Bezier;
    b.points = {Point(0, 0, 0), Point(300, 400, 0), Point(700, -50, 0), Point(1000, 380, 0)};
    const std::vector<Curve> curves{h, s, b};
    SceneStyle style;
    style.layers = Layers{true, true, true, true, true, true};
    SceneFocus focus;
    focus.mu = 0.3;
    focus.selection.curve = 1;
    focus.selection.points = {{0, 500, false}, {0, 700, true}, {1, 30, false}};
    for (const ViewTransform& view : {ViewTransform::fit(Box2{{0, 0}, {1000, 400}}, {400, 200}),
                                      ViewTransform::fit(Box2{{0, 0}, {1000, 400}}, {400, 200}).zoomedAbout({150, 90}, 4)}) {
        auto picture = [&](const RendererOptions& options) {
            std::string err;
            auto renderer = Renderer::create(err, options);
            EXPECT_TRUE(renderer) << err;
            ImageTarget image(400, 200);
            SceneEdits all;
            all.all();
            renderer->draw(curves, view, style, focus, image.target(), &all);
            return std::make_pair(readPixelsRgba(image.target()), renderer->lastStats());
        };
        RendererOptions oneGo;
        oneGo.pieceInstances = std::size_t(1) << 30;
        const auto [expected, expectedStats] = picture(oneGo);
        ASSERT_GT(expectedStats.markers, 1000);  // several pieces of 7 and of 1000
        for (const bool keep : {true, false})
            for (const std::size_t piece : {std::size_t(7), std::size_t(1000), std::size_t(4096)}) {
                RendererOptions options;
                options.keepStrokes = keep;
                options.pieceInstances = piece;
                const auto [got, stats] = picture(options);
                EXPECT_EQ(stats.markers, expectedStats.markers);
                EXPECT_EQ(got == expected, true) << (keep ? "kept" : "streamed") << ", pieces of " << piece;
            }
    }
}

}  // namespace
}  // namespace splinelab
