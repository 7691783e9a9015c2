// The influence layer against the mathematics: its highlighter runs along the curve exactly over the t-range where the
// curve depends on the selected point (the Cox-de Boor support [u_i, u_(i+p+1)] written here from the knots), in the
// scene and in the picture `render --select` writes; its readout counts the spans; --select refuses bad values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "curves/curve.hpp"
#include "io/document.hpp"
#include "render/scene_geometry.hpp"
#include "render_test_support.hpp"

namespace splinelab {
namespace {

namespace fs = std::filesystem;

const char* kDoc = "tests/render/data/influence.json";  // one clamped cubic bspline of 12 points: 9 spans on [0, 9]
constexpr glm::ivec2 kSize{900, 600};

Document loadDoc() {
    LoadResult r = loadDocument(test::sourcePath(kDoc));
    EXPECT_TRUE(r.document) << r.error;
    return r.document ? *r.document : Document{};
}

SceneStyle influenceShown() {
    SceneStyle style;
    style.layers.influence = true;
    return style;
}

SceneFocus selecting(int curve, int point) {
    SceneFocus focus;
    focus.selection.curve = curve;
    focus.selection.points = {PointRef{curve, point, false}};
    return focus;
}

// The clamped uniform knots [0 x4, 1, ..., m-4, (m-3) x4], and P_i's basis function lives on [u_i, u_(i+4)].
Domain cubicSupport(size_t m, size_t i) {
    auto u = [&](size_t k) { return std::clamp(static_cast<double>(k) - 3.0, 0.0, static_cast<double>(m) - 3.0); };
    return {u(i), u(i + 4)};
}

// The curve mapped to pixels at n + 1 even parameters of [a, b].
std::vector<glm::dvec2> mappedCurve(const Curve& c, const ViewTransform& view, double a, double b, int n = 2000) {
    std::vector<glm::dvec2> out;
    for (int k = 0; k <= n; ++k) out.push_back(view.worldToPixel(curveEval(c, a + (b - a) * k / n)));
    return out;
}

double distanceToPolyline(glm::dvec2 q, const std::vector<glm::dvec2>& poly) {
    double best = INFINITY;
    for (size_t k = 0; k + 1 < poly.size(); ++k) {
        const glm::dvec2 ab = poly[k + 1] - poly[k];
        const double l2 = glm::dot(ab, ab);
        const double s = l2 > 0 ? std::clamp(glm::dot(q - poly[k], ab) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, glm::length(q - (poly[k] + s * ab)));
    }
    return best;
}

const StrokeBatch* batchOfColour(const SceneGeometry& g, Rgba colour) {
    for (const DrawItem& item : g.items)
        if (const auto* b = std::get_if<StrokeBatch>(&item); b && b->style.colour == colour) return b;
    return nullptr;
}

TEST(InfluenceLayer, IsALayerByName) {
    Layers layers;
    EXPECT_FALSE(layers.influence);
    EXPECT_TRUE(setLayerByName(layers, "influence", true));
    EXPECT_TRUE(layers.influence);
}

TEST(InfluenceLayer, TheHighlighterRunsOverTheSupportOfTheBasisFunction) {
    const Document doc = loadDoc();
    const Curve& c = doc.curves.at(0);
    const ViewTransform view = ViewTransform::fit(effectiveView(doc), kSize);
    const Palette& pal = paletteFor(Theme::Light);
    for (size_t i = 0; i < c.points.size(); ++i) {
        const SceneStyle style = influenceShown();
        const SceneFocus focus = selecting(0, static_cast<int>(i));
        const SceneGeometry g = buildSceneGeometry(doc.curves, view, style, focus);
        const StrokeBatch* halo = batchOfColour(g, pal.influence);
        ASSERT_TRUE(halo) << "P" << i;
        EXPECT_EQ(halo->style.widthPx, style.lineWidthPx + kInfluenceHaloPx);
        const Domain s = cubicSupport(c.points.size(), i);
        const std::vector<glm::dvec2> inside = mappedCurve(c, view, s.t0, s.t1);
        // Every vertex is on the curve inside the support (within the flattening tolerance), it starts and ends at the
        // support's ends, and it is as long as that part of the curve.
        double length = 0;
        for (const StrokeSegment& seg : halo->segments) {
            EXPECT_LE(distanceToPolyline(glm::dvec2(seg.a), inside), style.tolerancePx + 0.01) << "P" << i;
            length += glm::length(glm::dvec2(seg.b - seg.a));
        }
        EXPECT_LE(glm::length(glm::dvec2(halo->segments.front().a) - inside.front()), 0.01) << "P" << i;
        EXPECT_LE(glm::length(glm::dvec2(halo->segments.back().b) - inside.back()), 0.01) << "P" << i;
        double truth = 0;
        for (size_t k = 0; k + 1 < inside.size(); ++k) truth += glm::length(inside[k + 1] - inside[k]);
        EXPECT_NEAR(length, truth, 0.01 * truth) << "P" << i;
        // A tick across the curve at each end of the support inside the domain.
        const StrokeBatch* ticks = batchOfColour(g, pal.ink);
        const int inner = (s.t0 > 0 ? 1 : 0) + (s.t1 < 9 ? 1 : 0);
        ASSERT_EQ(ticks ? static_cast<int>(ticks->segments.size()) : 0, inner) << "P" << i;
    }
}

TEST(InfluenceLayer, AClosedCurvesRangeWrapsAndTheReadoutCountsTheSpans) {
    Curve closed;
    closed.kind = CurveKind::BSpline;
    closed.closed = true;
    for (int k = 0; k < 7; ++k) closed.points.push_back(Point(std::cos(k * 0.9), std::sin(k * 0.9) * 0.7, 0));
    const std::vector<Curve> curves{closed};
    const ViewTransform view = ViewTransform::fit({{-2, -2}, {2, 2}}, {600, 600});
    const std::optional<PointInfluence> in = pointInfluence(curves, selecting(0, 1).selection);
    ASSERT_TRUE(in);
    // Periodic knots u_k = k - 3: P1 is on N_1 ([-2, 2]) and N_8 ([5, 9]), cut to [0, 7].
    EXPECT_EQ(in->readout, "P1 moves t in [0, 2] and [5, 7]: 4 of 7 spans");
    const SceneGeometry g = buildSceneGeometry(curves, view, influenceShown(), selecting(0, 1));
    const StrokeBatch* halo = batchOfColour(g, paletteFor(Theme::Light).influence);
    ASSERT_TRUE(halo);
    const std::vector<glm::dvec2> a = mappedCurve(closed, view, 0, 2), b = mappedCurve(closed, view, 5, 7);
    for (const StrokeSegment& seg : halo->segments)
        EXPECT_LE(std::min(distanceToPolyline(glm::dvec2(seg.a), a), distanceToPolyline(glm::dvec2(seg.a), b)), 0.26);
    const StrokeBatch* ticks = batchOfColour(g, paletteFor(Theme::Light).ink);
    ASSERT_TRUE(ticks);
    EXPECT_EQ(ticks->segments.size(), 2u);  // at t = 2 and t = 5; t = 0 = 7 is inside the highlighted run
}

TEST(InfluenceLayer, ReadoutsOfOtherKindsAndNoSubject) {
    const Document doc = loadDoc();
    EXPECT_EQ(pointInfluence(doc.curves, selecting(0, 6).selection)->readout, "P6 moves t in [3, 7]: 4 of 9 spans");
    Curve bezier;
    bezier.points = {{0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 0}};
    Curve natural = bezier;
    natural.kind = CurveKind::NaturalCubic;
    Curve hermite = bezier;
    hermite.kind = CurveKind::Hermite;
    Curve idle;  // u_2 = u_3 = 2 starts the domain: N_0 has no room in it
    idle.kind = CurveKind::BSpline;
    idle.degree = 2;
    idle.points = bezier.points;
    idle.knots = {0, 1, 2, 2, 3, 4, 5};
    const std::vector<Curve> curves{bezier, natural, hermite, idle};
    EXPECT_EQ(pointInfluence(curves, selecting(0, 2).selection)->readout, "P2 moves t in [0, 1]: the whole curve");
    EXPECT_EQ(pointInfluence(curves, selecting(1, 0).selection)->readout, "P0 moves t in [0, 3]: all 3 pieces");
    EXPECT_EQ(pointInfluence(curves, selecting(2, 0).selection)->readout, "P0 moves t in [0, 2]: 2 of 3 patches");
    EXPECT_EQ(pointInfluence(curves, selecting(3, 0).selection)->readout, "P0 does not move the curve");
    // No point selected, a handle, a hidden curve: no subject, nothing drawn.
    EXPECT_FALSE(pointInfluence(curves, Selection{}));
    Selection handle;
    handle.points = {PointRef{2, 1, true}};
    EXPECT_FALSE(pointInfluence(curves, handle));
    std::vector<Curve> hidden = curves;
    hidden[0].hidden = true;
    EXPECT_FALSE(pointInfluence(hidden, selecting(0, 1).selection));
    // What the scene says is shown and valid is taken as it is.
    EXPECT_FALSE(pointInfluence(curves, selecting(0, 2).selection, std::vector<char>{0, 1, 1, 1}));
    EXPECT_TRUE(pointInfluence(hidden, selecting(0, 2).selection, std::vector<char>{1, 1, 1, 1}));
    const ViewTransform view = ViewTransform::fit({{-1, -1}, {5, 3}}, {600, 400});
    EXPECT_FALSE(batchOfColour(buildSceneGeometry(hidden, view, influenceShown(), selecting(0, 1)), paletteFor(Theme::Light).influence));
}

TEST(InfluenceLayer, TheReadoutKeepsClearOfTheSelectedPoint) {
    const Document doc = loadDoc();
    for (const glm::ivec2 size : {glm::ivec2(900, 600), glm::ivec2(360, 240)}) {
        const ViewTransform view = ViewTransform::fit(effectiveView(doc), size);
        const SceneStyle style = influenceShown();
        for (size_t i = 0; i < doc.curves[0].points.size(); ++i) {
            const std::optional<PointInfluence> in = pointInfluence(doc.curves, selecting(0, static_cast<int>(i)).selection);
            ASSERT_TRUE(in);
            const TextLabel t = influenceReadout(*in, doc.curves, view, style);
            EXPECT_GE(t.origin.x, kInfluenceInsetPx - 1e-9);
            EXPECT_LE(t.origin.x + t.size.x, size.x - kInfluenceInsetPx + 1e-9);
            const glm::dvec2 p = view.worldToPixel(doc.curves[0].points[i]);
            const glm::dvec2 nearest = glm::clamp(p, t.origin, t.origin + t.size);
            EXPECT_GT(glm::length(p - nearest), style.pointRadiusPx + 6) << "P" << i << " at " << size.x;
        }
    }
}

// The picture: the highlighter's yellow lies beside the curve exactly where t is in the support.
TEST(InfluenceLayer, RenderSelectDrawsTheHighlighterOverTheSupport) {
    const fs::path dir = fs::path(test::buildPath("influence-layer/x")).parent_path();
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string out = (dir / "p6.png").string();
    ASSERT_EQ(test::runSplinelab("render '" + test::sourcePath(kDoc) + "' -o '" + out +
                                 "' --size 900x600 --show curve,influence --select 0:6"),
              0);
    const PngReadResult png = readPng(out);
    ASSERT_TRUE(png.error.empty()) << png.error;
    const Document doc = loadDoc();
    const Curve& c = doc.curves[0];
    const ViewTransform view = ViewTransform::fit(effectiveView(doc), kSize);
    const SceneStyle style = influenceShown();
    const Rgba h = paletteFor(Theme::Light).influence;  // over white
    auto highlighted = [&](glm::dvec2 q) {
        const std::uint8_t* px = test::pixel(png.image, static_cast<int>(q.x), static_cast<int>(q.y));
        int d = 0;
        for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(px[k]) - int(std::lround((h[k] * h.a + (1 - h.a)) * 255))));
        return d <= 40;
    };
    // Beside the curve's stroke, inside the highlighter's half width, on both sides.
    const double off = (style.lineWidthPx + 1.5) / 2 + 2.5;
    const Domain s = cubicSupport(c.points.size(), 6);
    int inside = 0, outside = 0;
    for (int k = 0; k <= 900; ++k) {
        const double t = 9.0 * k / 900;
        if (std::abs(t - s.t0) < 0.15 || std::abs(t - s.t1) < 0.15) continue;  // the ticks and the round caps
        const Point d = curveDeriv(c, t);
        glm::dvec2 n{-d.y, -d.x};  // the normal on screen (y down)
        if (!(glm::length(n) > 0)) continue;
        n /= glm::length(n);
        const glm::dvec2 q = view.worldToPixel(curveEval(c, t));
        const bool in = t > s.t0 && t < s.t1;
        for (const double side : {-1.0, 1.0}) {
            const glm::dvec2 probe = q + side * off * n;
            if (in) {
                ++inside;
                EXPECT_TRUE(highlighted(probe)) << "t = " << t;
            } else if (distanceToPolyline(probe, mappedCurve(c, view, s.t0, s.t1, 400)) > 12) {
                ++outside;
                EXPECT_FALSE(highlighted(probe)) << "t = " << t;
            }
        }
    }
    EXPECT_GT(inside, 500);
    EXPECT_GT(outside, 800);
}

TEST(InfluenceLayer, AWholeCurvesHighlighterIsItsKeptStroke) {
    // A natural cubic depends on every knot everywhere: the highlighter is the curve's own stroke (kept by the
    // renderer), drawn wider, not the curve flattened again each frame; in the picture it runs along all of it.
    Curve natural;
    natural.kind = CurveKind::NaturalCubic;
    for (int i = 0; i < 9; ++i) natural.points.push_back(Point(i, i % 2 ? 3.0 : 1.0, 0));
    const std::vector<Curve> curves{natural};
    const ViewTransform view = ViewTransform::fit({{-1, -1}, {9, 5}}, kSize);
    const SceneStyle style = influenceShown();
    const SceneFocus focus = selecting(0, 3);
    const Rgba h = paletteFor(Theme::Light).influence;
    const SceneGeometry g = buildSceneGeometry(curves, view, style, focus);
    EXPECT_FALSE(batchOfColour(g, h)) << "no flattened copy";
    int refs = 0;
    for (const DrawItem& item : g.items)
        if (const auto* r = std::get_if<CurveStrokeRef>(&item); r && r->style.colour == h) {
            ++refs;
            EXPECT_EQ(r->curve, 0);
            EXPECT_EQ(r->style.widthPx, style.lineWidthPx + kInfluenceHaloPx);
        }
    EXPECT_EQ(refs, 1);
    EXPECT_EQ(pointInfluence(curves, focus.selection)->readout, "P3 moves t in [0, 8]: all 8 pieces");

    const fs::path dir = fs::path(test::buildPath("influence-whole/x")).parent_path();
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string in = (dir / "natural.json").string(), out = (dir / "natural.png").string();
    {
        std::ofstream f(in);
        f << R"({"splinelab": 1, "view": {"min": [-1, -1], "max": [9, 5]}, "curves": [{"kind": "natural-cubic", "points": [)";
        for (size_t i = 0; i < natural.points.size(); ++i)
            f << (i ? ", " : "") << "[" << natural.points[i].x << ", " << natural.points[i].y << "]";
        f << "]}]}";
    }
    ASSERT_EQ(test::runSplinelab("render '" + in + "' -o '" + out + "' --size 900x600 --show curve,influence --select 0:3"), 0);
    const PngReadResult png = readPng(out);
    ASSERT_TRUE(png.error.empty()) << png.error;
    auto highlighted = [&](glm::dvec2 q) {
        const std::uint8_t* px = test::pixel(png.image, static_cast<int>(q.x), static_cast<int>(q.y));
        int d = 0;
        for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(px[k]) - int(std::lround((h[k] * h.a + (1 - h.a)) * 255))));
        return d <= 40;
    };
    const double off = (style.lineWidthPx + 1.5) / 2 + 2.5;
    int probes = 0;
    for (int k = 5; k <= 795; ++k) {
        const double t = 8.0 * k / 800;
        const Point d = curveDeriv(natural, t);
        glm::dvec2 n{-d.y, -d.x};
        n /= glm::length(n);
        const glm::dvec2 q = view.worldToPixel(curveEval(natural, t));
        for (const double side : {-1.0, 1.0}) {
            ++probes;
            EXPECT_TRUE(highlighted(q + side * off * n)) << "t = " << t;
        }
    }
    EXPECT_GT(probes, 1500);
}

TEST(InfluenceLayer, SelectRefusesBadValuesWithOneLocatedLine) {
    const fs::path dir = fs::path(test::buildPath("influence-layer-bad/x")).parent_path();
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string out = (dir / "out.png").string(), err = (dir / "stderr.txt").string();
    const std::string doc = '\'' + test::sourcePath(kDoc) + "'";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--select 6", "--select: expected CURVE:POINT"},
        {"--select 0:", "--select: expected CURVE:POINT"},
        {"--select :6", "--select: expected CURVE:POINT"},
        {"--select 0:-1", "--select: expected CURVE:POINT"},
        {"--select 0:x", "--select: expected CURVE:POINT"},
        {"--select 1:0", "--select 1:0: no curve has the name '1', and it is not an index from 0 to 0"},
        {"--select nope:0", "--select nope:0: no curve has the name 'nope', and it is not an index from 0 to 0"},
        {"--select 0:12", "--select 0:12: curve 0 ('twelve') has 12 points: 12 is not an index from 0 to 11"},
        {"--select twelve:99999999999999999999999", "is not an index from 0 to 11"},
    };
    for (const auto& [args, expected] : cases) {
        EXPECT_EQ(test::runSplinelab("render " + doc + " -o '" + out + "' " + args, err), 2) << args;
        const std::string message = test::readText(err);
        EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << args << ": " << message;
        EXPECT_NE(message.find(expected), std::string::npos) << args << ": " << message;
        EXPECT_FALSE(fs::exists(out)) << args;
    }
    // By name, as well as by index.
    EXPECT_EQ(test::runSplinelab("render " + doc + " -o '" + out + "' --select twelve:11 --size 64x64", err), 0)
        << test::readText(err);
}

}  // namespace
}  // namespace splinelab
