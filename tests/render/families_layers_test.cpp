// What the render layers draw for the spline families: the weights layer beside NURBS control points whose weight
// is not 1 (clear of the marker, past the point's name), and a closed bspline's closed control polygon.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "curves/curve.hpp"
#include "render/scene_geometry.hpp"

namespace splinelab {
namespace {

// Distance from q to the axis-aligned box [o, o + size].
double distanceToBox(glm::dvec2 q, glm::dvec2 o, glm::dvec2 size) {
    const glm::dvec2 nearest = glm::clamp(q, o, o + size);
    return glm::length(q - nearest);
}

bool boxesOverlap(const TextLabel& a, const TextLabel& b) {
    return a.origin.x < b.origin.x + b.size.x && b.origin.x < a.origin.x + a.size.x && a.origin.y < b.origin.y + b.size.y &&
           b.origin.y < a.origin.y + a.size.y;
}

Curve nurbsCircle() {
    Curve c;
    c.kind = CurveKind::BSpline;
    c.degree = 2;
    c.points = {{2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {-2, 2, 0}, {-2, 0, 0}, {-2, -2, 0}, {0, -2, 0}, {2, -2, 0}, {2, 0, 0}};
    c.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    const double s = std::sqrt(2.0) / 2;
    c.weights = {1, s, 1, s, 1, s, 1, s, 1};
    return c;
}

TEST(WeightsLayer, LabelsOnlyTheWeightsThatAreNotOne) {
    const std::vector<Curve> curves{nurbsCircle()};
    const ViewTransform view = ViewTransform::fit({{-4, -3}, {4, 3}}, {800, 600});
    SceneStyle style;
    const std::vector<TextLabel> w = weightLabels(curves, view, style);
    ASSERT_EQ(w.size(), 4u);  // the four corners
    for (size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(w[k].index, static_cast<int>(2 * k + 1));
        EXPECT_EQ(w[k].text, "w 0.7071");
        EXPECT_EQ(w[k].anchor, view.worldToPixel(curves[0].points[2 * k + 1]));
        EXPECT_GE(distanceToBox(w[k].anchor, w[k].origin, w[k].size), style.pointRadiusPx + 5 + 1);
    }
    EXPECT_EQ(weightLabelText(2.5), "w 2.5");
    EXPECT_EQ(weightLabelText(1.0 / 3), "w 0.3333");
    // Without weights, or not a bspline, or hidden: nothing.
    Curve plain = nurbsCircle();
    plain.weights.clear();
    Curve hidden = nurbsCircle();
    hidden.hidden = true;
    EXPECT_TRUE(weightLabels(std::vector<Curve>{plain, hidden}, view, style).empty());
}

TEST(WeightsLayer, WithTheNamesAWeightIsTheNamesSecondLineAwayFromThePoint) {
    const std::vector<Curve> curves{nurbsCircle()};
    const ViewTransform view = ViewTransform::fit({{-4, -3}, {4, 3}}, {800, 600});
    SceneStyle style;
    style.layers.labels = true;
    const std::vector<TextLabel> names = pointLabels(curves, view, style), weights = weightLabels(curves, view, style);
    ASSERT_EQ(weights.size(), 4u);
    for (const TextLabel& w : weights) {
        const TextLabel& name = names.at(static_cast<size_t>(w.index));
        EXPECT_FALSE(boxesOverlap(w, name)) << w.index;
        EXPECT_GE(distanceToBox(w.anchor, w.origin, w.size), style.pointRadiusPx + 5 + 1);
        // A line above or below the name, 2 px from it, and farther from the point vertically.
        const bool above = w.origin.y < name.origin.y;
        EXPECT_DOUBLE_EQ(above ? name.origin.y - (w.origin.y + w.size.y) : w.origin.y - (name.origin.y + name.size.y), 2.0);
        EXPECT_EQ(above, name.origin.y < name.anchor.y) << w.index;
        // The corners' names are diagonal: the weight is flush with the name's outer side.
        const glm::dvec2 dir = labelDirection(curves[0], w.index, view);
        EXPECT_DOUBLE_EQ(dir.x < 0 ? w.origin.x + w.size.x : w.origin.x, dir.x < 0 ? name.origin.x + name.size.x : name.origin.x);
    }
}

TEST(WeightsLayer, IsALayerByNameAndDrawsStrokes) {
    Layers l;
    EXPECT_FALSE(l.weights);  // off in render's default; the editor turns it on with the labels
    ASSERT_TRUE(setLayerByName(l, "weights", true));
    EXPECT_TRUE(l.weights);
    const std::vector<Curve> curves{nurbsCircle()};
    const ViewTransform view = ViewTransform::fit({{-4, -3}, {4, 3}}, {800, 600});
    SceneStyle style;
    style.layers = Layers{false, false, false, false, false, false};
    EXPECT_TRUE(buildSceneGeometry(curves, view, style, {}).items.empty());
    style.layers.weights = true;
    const SceneGeometry g = buildSceneGeometry(curves, view, style, {});
    ASSERT_EQ(g.items.size(), 1u);
    ASSERT_TRUE(std::holds_alternative<StrokeBatch>(g.items[0]));
    EXPECT_FALSE(std::get<StrokeBatch>(g.items[0]).segments.empty());
}

// The control polygon's segments, as the renderer receives them.
std::vector<StrokeSegment> polygonOf(const std::vector<Curve>& curves, const ViewTransform& view) {
    SceneStyle style;
    style.layers = Layers{false, false, true, false, false, false};
    const SceneGeometry g = buildSceneGeometry(curves, view, style, {});
    std::vector<StrokeSegment> out;
    for (const DrawItem& item : g.items)
        if (const auto* b = std::get_if<PointBatch>(&item)) {
            PointPieces pieces(*b, curves, view);
            while (pieces.next(out, 3) > 0) {
            }
        }
    return out;
}

TEST(ClosedPolygon, AClosedBSplinesPolygonJoinsItsLastPointToItsFirst) {
    Curve c;
    c.kind = CurveKind::BSpline;
    c.points = {{0, 0, 0}, {4, 0, 0}, {4, 3, 0}, {2, 5, 0}, {0, 3, 0}};
    const ViewTransform view = ViewTransform::fit({{-1, -1}, {5, 6}}, {600, 700});
    const std::vector<StrokeSegment> open = polygonOf({c}, view);
    ASSERT_EQ(open.size(), 4u);
    c.closed = true;
    const std::vector<StrokeSegment> closed = polygonOf({c}, view);
    ASSERT_EQ(closed.size(), 5u);
    double s = 0;
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(closed[i].a, glm::vec2(view.worldToPixel(c.points[i])));
        EXPECT_EQ(closed[i].b, glm::vec2(view.worldToPixel(c.points[(i + 1) % 5])));
        EXPECT_NEAR(closed[i].s0, s, 1e-3);  // the dashes run on round the corner
        s += glm::length(glm::dvec2(closed[i].b - closed[i].a));
    }
    // A bezier (never closed) keeps its open polygon.
    c.kind = CurveKind::Bezier;
    c.closed = false;
    EXPECT_EQ(polygonOf({c}, view).size(), 4u);
}

}  // namespace
}  // namespace splinelab
