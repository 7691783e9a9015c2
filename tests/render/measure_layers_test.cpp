// The bounds, extrema and inflections layers draw what `splinelab measure` reports, where it reports it: the scene's
// marks at the measured points mapped by render's rule, and in the picture `render` writes, the marks' colours at
// the pixels the measure command's JSON puts them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "io/document.hpp"
#include "render/scene_geometry.hpp"
#include "render_test_support.hpp"

namespace splinelab {
namespace {

namespace fs = std::filesystem;

const char* kDoc = "tests/render/data/measure.json";
constexpr glm::ivec2 kSize{700, 400};

Document loadDoc() {
    LoadResult r = loadDocument(test::sourcePath(kDoc));
    EXPECT_TRUE(r.document) << r.error;
    return r.document ? *r.document : Document{};
}

// `splinelab measure --format json` of the document, parsed.
nlohmann::json measured(const fs::path& dir) {
    const std::string out = (dir / "measure.json").string();
    EXPECT_EQ(test::runSplinelab("measure '" + test::sourcePath(kDoc) + "' --format json -o '" + out + "'"), 0);
    return nlohmann::json::parse(test::readText(out));
}

RgbaImage rendered(const fs::path& dir, const std::string& show) {
    const std::string out = (dir / (show + ".png")).string();
    EXPECT_EQ(test::runSplinelab("render '" + test::sourcePath(kDoc) + "' -o '" + out + "' --size 700x400 --show " + show), 0);
    const PngReadResult png = readPng(out);
    EXPECT_TRUE(png.error.empty()) << png.error;
    return png.image;
}

fs::path freshDir(const std::string& name) {
    const fs::path dir = fs::path(test::buildPath("measure-layers/" + name + "/x")).parent_path();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

glm::dvec2 pointOf(const nlohmann::json& p) { return {p[0].get<double>(), p[1].get<double>()}; }

// The largest difference of a pixel's channels from a colour (0..255).
int colourDistance(const std::uint8_t* px, Rgba c) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(px[k]) - int(std::lround(c[k] * 255))));
    return d;
}

}  // namespace

using test::pixel;

TEST(MeasureLayers, TheSceneMarksTheMeasuredPlaces) {
    const Document doc = loadDoc();
    const ViewTransform view = ViewTransform::fit(effectiveView(doc), kSize);
    SceneStyle style;
    style.layers = Layers{};
    style.layers.curve = style.layers.points = style.layers.polygon = style.layers.tangents = style.layers.grid = false;
    style.layers.extrema = true;
    const SceneGeometry g = buildSceneGeometry(doc.curves, view, style, {});
    std::vector<glm::vec2> diamonds;
    for (const DrawItem& item : g.items)
        if (const auto* b = std::get_if<MarkerBatch>(&item))
            for (const Marker& m : b->markers) {
                EXPECT_EQ(m.shape, MarkerShape::Diamond);
                diamonds.push_back(m.centre);
            }
    std::vector<glm::vec2> expected;
    for (const Curve& c : doc.curves)
        for (const Extremum& e : curveExtrema(piecedCurve(c))) expected.push_back(glm::vec2(view.worldToPixel(e.point)));
    EXPECT_EQ(diamonds, expected);
    ASSERT_EQ(expected.size(), 5u) << "the wave's three and the S's two";
    // A selected curve: only its marks.
    SceneFocus curve1;
    curve1.selection.curve = 1;
    size_t marked = 0;
    for (const DrawItem& item : buildSceneGeometry(doc.curves, view, style, curve1).items)
        if (const auto* b = std::get_if<MarkerBatch>(&item)) marked += b->markers.size();
    EXPECT_EQ(marked, curveExtrema(piecedCurve(doc.curves[1])).size());
}

TEST(MeasureLayers, GivenMarksAreDrawnAndStaleOnesFaded) {
    // The editor hands the scene its worker's marks: curve 0's current, curve 1's stale (a drag measuring again).
    const Document doc = loadDoc();
    const ViewTransform view = ViewTransform::fit(effectiveView(doc), kSize);
    SceneStyle style;
    style.layers = Layers{};
    style.layers.curve = style.layers.points = style.layers.polygon = style.layers.tangents = style.layers.grid = false;
    style.layers.extrema = true;
    const Palette& pal = paletteFor(style.theme);
    std::vector<CurveMarks> given(doc.curves.size());
    given[0] = {std::make_shared<const MeasureMarks>(measureMarks(doc.curves[0])), false};
    given[1] = {std::make_shared<const MeasureMarks>(measureMarks(doc.curves[1])), true};
    std::vector<float> alphas;
    std::vector<glm::vec2> centres;
    for (const DrawItem& item : buildSceneGeometry(doc.curves, view, style, {}, nullptr, &given).items)
        if (const auto* b = std::get_if<MarkerBatch>(&item))
            for (const Marker& m : b->markers) {
                centres.push_back(m.centre);
                alphas.push_back(m.fill.a);
            }
    const size_t n0 = given[0].marks->extrema.size(), n1 = given[1].marks->extrema.size();
    ASSERT_EQ(centres.size(), n0 + n1);
    for (size_t k = 0; k < centres.size(); ++k) {
        const Point& e = k < n0 ? given[0].marks->extrema[k] : given[1].marks->extrema[k - n0];
        EXPECT_EQ(centres[k], glm::vec2(view.worldToPixel(e))) << k;
        EXPECT_FLOAT_EQ(alphas[k], k < n0 ? pal.extremum.a : pal.extremum.a * kStaleMarksAlpha) << k;
    }
    // A curve with no marks yet (never measured) has none drawn: the scene does not measure it in the frame.
    given[1].marks.reset();
    size_t drawn = 0;
    for (const DrawItem& item : buildSceneGeometry(doc.curves, view, style, {}, nullptr, &given).items)
        if (const auto* b = std::get_if<MarkerBatch>(&item)) drawn += b->markers.size();
    EXPECT_EQ(drawn, n0);
}

TEST(MeasureLayers, RenderDrawsTheMarksWhereMeasureReportsThem) {
    const fs::path dir = freshDir("marks");
    const nlohmann::json m = measured(dir);
    const Document doc = loadDoc();
    const ViewTransform view = ViewTransform::fit(effectiveView(doc), kSize);  // render's rule
    const Palette& pal = paletteFor(Theme::Light);
    const RgbaImage img = rendered(dir, "curve,extrema,inflections");
    ASSERT_EQ(img.width, kSize.x);

    std::vector<glm::dvec2> marks;  // every mark's centre, to keep the checks away from each other's marks
    for (const auto& c : m["curves"]) {
        for (const auto& e : c["extrema"]) marks.push_back(view.worldToPixel(pointOf(e["point"])));
        for (const auto& f : c["inflections"]) marks.push_back(view.worldToPixel(pointOf(f["point"])));
    }
    auto alone = [&](glm::dvec2 q) {
        int near = 0;
        for (const glm::dvec2& o : marks) near += glm::length(o - q) < 2.5 * kInflectionTickHalfPx;
        return near == 1;
    };
    int extrema = 0, inflections = 0;
    for (size_t i = 0; i < m["curves"].size(); ++i) {
        const auto& c = m["curves"][i];
        // An extremum: the diamond's fill at its centre, where the curve passes.
        for (const auto& e : c["extrema"]) {
            const glm::dvec2 q = view.worldToPixel(pointOf(e["point"]));
            if (!alone(q)) continue;
            const std::uint8_t* px = pixel(img, int(std::floor(q.x)), int(std::floor(q.y)));
            EXPECT_LE(colourDistance(px, pal.extremum), 24) << "extremum at t " << e["t"] << " of curve " << i;
            ++extrema;
        }
        // An inflection: the ink tick across the curve, along the normal on both sides, beyond the curve's stroke.
        for (const auto& f : c["inflections"]) {
            const glm::dvec2 q = view.worldToPixel(pointOf(f["point"]));
            if (!alone(q)) continue;
            const Point d = curveDeriv(doc.curves[i], f["t"].get<double>());
            const glm::dvec2 n = glm::normalize(glm::dvec2(d.y, d.x));  // the normal on screen (y down) of (d.x, -d.y)
            for (const double side : {-1.0, 1.0}) {
                const glm::dvec2 p = q + side * (kInflectionTickHalfPx - 2.5) * n;
                EXPECT_LE(colourDistance(pixel(img, int(std::floor(p.x)), int(std::floor(p.y))), pal.ink), 90)
                    << "inflection at t " << f["t"] << " of curve " << i;
            }
            ++inflections;
        }
    }
    EXPECT_EQ(extrema, 5);
    EXPECT_EQ(inflections, 5);
}

TEST(MeasureLayers, TheBoundsBoxIsTheMeasuredBoxDashed) {
    const fs::path dir = freshDir("bounds");
    const nlohmann::json m = measured(dir);
    const Document doc = loadDoc();
    const ViewTransform view = ViewTransform::fit(effectiveView(doc), kSize);
    const Palette& pal = paletteFor(Theme::Light);
    const RgbaImage img = rendered(dir, "bounds");
    auto inked = [&](int x, int y) { return colourDistance(pixel(img, x, y), pal.background) > 60; };
    for (size_t i = 0; i < m["curves"].size(); ++i) {
        const auto& b = m["curves"][i]["bounds"];
        const glm::dvec2 lo = view.worldToPixel(pointOf(b["min"])), hi = view.worldToPixel(pointOf(b["max"]));
        // Pixel rows and columns of the edges (y down: the box's max y is the top row).
        const int left = int(std::floor(lo.x)), right = int(std::floor(hi.x)), top = int(std::floor(hi.y)),
                  bottom = int(std::floor(lo.y));
        auto share = [&](bool horizontal, int at, int from, int to) {
            int on = 0;
            for (int k = from; k <= to; ++k) on += horizontal ? inked(k, at) : inked(at, k);
            return double(on) / double(to - from + 1);
        };
        // Dashed: 6 px on, 4 off, so about 60% of each edge, and nothing 3 px outside it.
        for (const auto& [horizontal, at, from, to, outside] :
             {std::tuple{true, top, left + 3, right - 3, top - 3}, std::tuple{true, bottom, left + 3, right - 3, bottom + 3},
              std::tuple{false, left, top + 3, bottom - 3, left - 3}, std::tuple{false, right, top + 3, bottom - 3, right + 3}}) {
            const double s = share(horizontal, at, from, to);
            EXPECT_GT(s, 0.4) << "curve " << i << (horizontal ? " row " : " column ") << at;
            EXPECT_LT(s, 0.9) << "dashed";
            EXPECT_EQ(share(horizontal, outside, from, to), 0.0) << "curve " << i << ": the box is where measure says";
        }
    }
}

}  // namespace splinelab
