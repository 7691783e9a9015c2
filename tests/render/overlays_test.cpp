// The overlay layers against what the mathematics fixes: point names beside (never on) their markers, comb teeth
// scale x curvature long on curves of known curvature, continuity badges on designed joints, and de Boor's
// construction at mu ending on the curve's point.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "curves/curve.hpp"
#include "render/scene_geometry.hpp"
#include "render/stroke_font.hpp"

namespace splinelab {
namespace {

Curve curve(CurveKind kind, std::vector<Point> pts) {
    Curve c;
    c.kind = kind;
    c.points = std::move(pts);
    return c;
}

// Distance from q to the axis-aligned box [o, o + size].
double distanceToBox(glm::dvec2 q, glm::dvec2 o, glm::dvec2 size) {
    const glm::dvec2 nearest = glm::clamp(q, o, o + size);
    return glm::length(q - nearest);
}

// The designed joints: P3 with equal handles (C1), P6 with collinear handles of lengths sqrt 2 and 2 sqrt 2 (G1
// only), P9 a corner (C0).
Curve designedJoints() {
    return curve(CurveKind::BezierSpline, {{0, 0, 0}, {1, 2, 0}, {2, 2, 0}, {3, 1, 0}, {4, 0, 0}, {5, 0, 0}, {6, 1, 0},
                                           {8, 3, 0}, {9, 3, 0}, {10, 2, 0}, {10, 0, 0}, {11, -1, 0}, {12, 0, 0}});
}

// ---------------------------------------------------------------------------------------------------------
// Labels

TEST(PointLabels, EveryPointInTheImageIsNamedAsThePointsTableNamesIt) {
    std::vector<Curve> curves{designedJoints(), curve(CurveKind::Hermite, {{0, -3, 0}, {4, -1, 0}, {8, -3, 0}}),
                              curve(CurveKind::Bezier, {{0, 3, 0}, {30, 3, 0}})};  // its end is outside the image
    curves.push_back(curves[1]);
    curves.back().hidden = true;
    const ViewTransform view = ViewTransform::fit({{-1, -4}, {13, 4}}, {700, 400});
    SceneStyle style;
    const std::vector<TextLabel> labels = pointLabels(curves, view, style);
    ASSERT_EQ(labels.size(), 13u + 3u + 1u);
    for (size_t k = 0; k < 13; ++k) {
        EXPECT_EQ(labels[k].curve, 0);
        EXPECT_EQ(labels[k].text, 'P' + std::to_string(k));
    }
    EXPECT_EQ(labels[13].text, "P0");
    EXPECT_EQ(labels[15].text, "P2");
    EXPECT_EQ(labels[16].curve, 2);
    for (const TextLabel& l : labels) {
        EXPECT_EQ(l.size.y, kOverlayTextPx);
        EXPECT_EQ(l.anchor, view.worldToPixel(curves[static_cast<size_t>(l.curve)].points[static_cast<size_t>(l.index)]));
        // Clear of the marker and of the selection ring (radius r + 4, 2 px wide) around it.
        EXPECT_GE(distanceToBox(l.anchor, l.origin, l.size), style.pointRadiusPx + 5 + 1) << l.text;
    }
}

TEST(PointLabels, EqualPointsShareOneLabel) {
    // A NURBS circle's last control point is its first: one label "P0 = P8", not two names written over each other.
    // Equal points of different curves keep a label each.
    Curve circle = curve(CurveKind::BSpline, {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}, {-1, 0, 0}, {-1, -1, 0},
                                              {0, -1, 0}, {1, -1, 0}, {1, 0, 0}});
    circle.degree = 2;
    circle.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    const double h = std::sqrt(0.5);
    circle.weights = {1, h, 1, h, 1, h, 1, h, 1};
    const Curve other = curve(CurveKind::Bezier, {{1, 0, 0}, {2, 1, 0}});
    const ViewTransform view = ViewTransform::fit({{-2, -2}, {3, 2}}, {500, 400});
    SceneStyle style;
    const std::vector<TextLabel> labels = pointLabels(std::vector<Curve>{circle, other}, view, style);
    ASSERT_EQ(labels.size(), 8u + 2u);
    EXPECT_EQ(labels[0].text, "P0 = P8");
    EXPECT_EQ(labels[0].index, 0);
    EXPECT_EQ(labels[0].size.x, strokeTextWidth("P0 = P8", kOverlayTextPx));
    EXPECT_GE(distanceToBox(labels[0].anchor, labels[0].origin, labels[0].size), style.pointRadiusPx + 5 + 1);
    // Away from both its neighbours, P1 above and P7 below, so to the side (on a vertical line, the right), not
    // below P0 as P0's own neighbour alone would put it, over the curve.
    EXPECT_GT(labels[0].origin.x, labels[0].anchor.x);
    EXPECT_LT(labels[0].origin.y, labels[0].anchor.y);
    EXPECT_GT(labels[0].origin.y + labels[0].size.y, labels[0].anchor.y);
    for (size_t k = 1; k < 8; ++k) EXPECT_EQ(labels[k].text, 'P' + std::to_string(k));
    EXPECT_EQ(labels[8].text, "P0");
    EXPECT_EQ(labels[8].curve, 1);
    EXPECT_EQ(labels[8].anchor, labels[0].anchor);
}

TEST(PointLabels, GoOutsideTheAngleOfTheNeighbours) {
    // A right angle at P1 opening down-left on screen: the label goes up-right, along the outer bisector.
    const Curve c = curve(CurveKind::Bezier, {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}});
    const ViewTransform view = ViewTransform::fit({{-1, -1}, {3, 2}}, {400, 300});
    const glm::dvec2 d = labelDirection(c, 1, view);
    EXPECT_NEAR(d.x, 0, 1e-12);
    EXPECT_NEAR(d.y, -1, 1e-12);  // screen y is down: up
    // In line: to the upper side.
    const Curve line = curve(CurveKind::Bezier, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    const glm::dvec2 u = labelDirection(line, 1, view);
    EXPECT_NEAR(u.x, 0, 1e-12);
    EXPECT_NEAR(u.y, -1, 1e-12);
}

TEST(PlaceBeside, TheBoxKeepsItsClearanceAlongTheDirection) {
    for (double a = 0; a < 6.28; a += 0.1) {
        const glm::dvec2 dir{std::cos(a), std::sin(a)}, q{50, 40}, size{22, 10};
        const glm::dvec2 o = placeBeside(q, dir, size, 7);
        for (const glm::dvec2 corner : {o, o + glm::dvec2(size.x, 0), o + glm::dvec2(0, size.y), o + size})
            EXPECT_GE(glm::dot(corner - q, dir), 7 - 1e-9);
        const glm::dvec2 centre = o + size * 0.5;
        EXPECT_NEAR(glm::length(centre - q - dir * glm::dot(centre - q, dir)), 0, 1e-9);
    }
}

// ---------------------------------------------------------------------------------------------------------
// The curvature comb

TEST(CurvatureComb, TeethOfAParabolaAreScaleTimesItsCurvature) {
    // y = x^2 through (-1, 1), (0, 0), (1, 1): curvature 2 / (1 + 4 x^2)^(3/2), centre of curvature above.
    const Curve c = curve(CurveKind::Parabola, {{-1, 1, 0}, {0, 0, 0}, {1, 1, 0}});
    const ViewTransform view = ViewTransform::fit({{-2, -1}, {2, 2}}, {800, 600});
    const double scale = 0.3;
    const std::vector<CombTooth> teeth = curvatureComb(c, view, scale);
    ASSERT_GE(teeth.size(), 32u);
    bool vertex = false;
    for (const CombTooth& tooth : teeth) {
        const double x = view.pixelToWorld(tooth.base).x;
        EXPECT_NEAR(view.pixelToWorld(tooth.base).y, x * x, 1e-9);
        const double kappa = 2 / std::pow(1 + 4 * x * x, 1.5);
        const glm::dvec2 d = tooth.tip - tooth.base;
        EXPECT_NEAR(glm::length(d), view.worldToPixels(scale * kappa), 1e-6) << "x = " << x;
        // Along the normal: perpendicular to the tangent (1, 2x), on screen (1, -2x); outwards, i.e. down on screen.
        EXPECT_NEAR(glm::dot(d, glm::normalize(glm::dvec2(1, -2 * x))), 0, 1e-6);
        EXPECT_GT(d.y, 0);
        if (std::abs(x) < 1e-12) vertex = true;
    }
    EXPECT_TRUE(vertex) << "a tooth at the vertex, where the pieces meet";
}

TEST(CurvatureComb, ANurbsCircleHasEqualTeethPointingAwayFromItsCentre) {
    // The exact circle of radius R: nine control points, weights 1 and sqrt(2)/2, Bezier knots.
    const double R = 3, w = std::sqrt(0.5);
    Curve c = curve(CurveKind::BSpline, {{R, 0, 0}, {R, R, 0}, {0, R, 0}, {-R, R, 0}, {-R, 0, 0}, {-R, -R, 0},
                                         {0, -R, 0}, {R, -R, 0}, {R, 0, 0}});
    c.degree = 2;
    c.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    c.weights = {1, w, 1, w, 1, w, 1, w, 1};
    ASSERT_FALSE(curveProblem(c)) << *curveProblem(c);
    const ViewTransform view = ViewTransform::fit({{-5, -5}, {5, 5}}, {500, 500});
    const double scale = 2.0;
    const std::vector<CombTooth> teeth = curvatureComb(c, view, scale);
    ASSERT_GE(teeth.size(), 32u);
    const glm::dvec2 centre = view.worldToPixel(glm::dvec2(0, 0));
    for (const CombTooth& tooth : teeth) {
        EXPECT_NEAR(glm::length(tooth.base - centre), view.worldToPixels(R), 1e-6);
        EXPECT_NEAR(glm::length(tooth.tip - centre), view.worldToPixels(R + scale / R), 1e-6);
    }
}

TEST(CurvatureComb, TheDefaultScaleMakesTheTypicalToothATenthOfTheView) {
    // Every sample of a circle of radius R has curvature 1 / R: a tooth of side / 10 needs the scale side R / 10.
    const double R = 3, w = std::sqrt(0.5);
    Curve c = curve(CurveKind::BSpline, {{R, 0, 0}, {R, R, 0}, {0, R, 0}, {-R, R, 0}, {-R, 0, 0}, {-R, -R, 0},
                                         {0, -R, 0}, {R, -R, 0}, {R, 0, 0}});
    c.degree = 2;
    c.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    c.weights = {1, w, 1, w, 1, w, 1, w, 1};
    std::vector<Curve> curves{c};
    const Box2 view{{-5, -4}, {5, 4}};
    EXPECT_NEAR(defaultCombScale(curves, view), 8 * R / 10, 1e-12);
    // A straight line beside it, with as many samples of curvature 0: the 90th percentile is still the circle's.
    curves.push_back(curve(CurveKind::BezierSpline, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}));
    EXPECT_NEAR(defaultCombScale(curves, view), 8 * R / 10, 1e-12);
    // Only straight curves: (side / 8)^2.
    EXPECT_DOUBLE_EQ(defaultCombScale(std::span<const Curve>(curves).subspan(1), view), 1.0);
}

TEST(CurvatureComb, AStraightCurveHasTeethOfNoLengthAndAnSCurveFlipsSides) {
    const ViewTransform view = ViewTransform::fit({{-1, -1}, {4, 4}}, {500, 500});
    for (const CombTooth& t : curvatureComb(curve(CurveKind::Bezier, {{0, 0, 0}, {1, 1, 0}, {3, 3, 0}}), view, 5))
        EXPECT_LT(glm::length(t.tip - t.base), 1e-6);
    // An S (point-symmetric about its middle): the first tooth and the last point to opposite sides of the chord.
    const Curve s = curve(CurveKind::Bezier, {{0, 0, 0}, {3, 0, 0}, {0, 3, 0}, {3, 3, 0}});
    const std::vector<CombTooth> teeth = curvatureComb(s, view, 1);
    ASSERT_GE(teeth.size(), 2u);
    const glm::dvec2 a = teeth.front().tip - teeth.front().base, b = teeth.back().tip - teeth.back().base;
    EXPECT_NEAR(a.x, -b.x, 1e-6);
    EXPECT_NEAR(a.y, -b.y, 1e-6);
    EXPECT_GT(glm::length(a), 1);
}

// ---------------------------------------------------------------------------------------------------------
// Continuity badges

TEST(ContinuityBadges, DesignedJointsReadAsTheirClasses) {
    Curve natural = curve(CurveKind::NaturalCubic, {{0, -3, 0}, {3, -1.5, 0}, {6, -2.5, 0}, {9, -1.5, 0}, {12, -3, 0}});
    const std::vector<Curve> curves{designedJoints(), natural};
    const ViewTransform view = ViewTransform::fit({{-1, -3.5}, {13, 4}}, {700, 400});
    SceneStyle style;
    const std::vector<TextLabel> badges = continuityBadges(curves, view, style);
    ASSERT_EQ(badges.size(), 3u + 3u);
    EXPECT_EQ(badges[0].text, "C1");     // equal handles at P3
    EXPECT_EQ(badges[1].text, "C0 G1");  // collinear, unequal at P6
    EXPECT_EQ(badges[2].text, "C0");     // the corner at P9
    for (size_t k = 3; k < 6; ++k) EXPECT_EQ(badges[k].text, "C2");  // the natural cubic spline
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(badges[static_cast<size_t>(k)].anchor, view.worldToPixel(curves[0].points[static_cast<size_t>(3 * k + 3)]));
    }
    // Clear of the marker, and on the other side of the joint from the point's label.
    const std::vector<TextLabel> labels = pointLabels(curves, view, style);
    for (const TextLabel& b : badges) {
        EXPECT_GE(distanceToBox(b.anchor, b.origin, b.size), style.pointRadiusPx + 6) << b.text;
        for (const TextLabel& l : labels)
            if (l.curve == b.curve && l.anchor == b.anchor) {
                const glm::dvec2 lc = l.origin + l.size * 0.5, bc = b.origin + b.size * 0.5;
                EXPECT_LT(glm::dot(lc - l.anchor, bc - b.anchor), 0) << b.text << " " << l.text;
            }
    }
}

TEST(ContinuityBadges, TextNamesTheGeometricClassOnlyWhenItDiffers) {
    EXPECT_EQ(continuityBadgeText({0, Point(0.0), 2, 2}), "C2");
    EXPECT_EQ(continuityBadgeText({0, Point(0.0), 1, 2}), "C1 G2");
    EXPECT_EQ(continuityBadgeText({0, Point(0.0), 1, 0}), "C1 G0");
    EXPECT_EQ(continuityBadgeText({0, Point(0.0), -1, -1}), "C-1");
}

// ---------------------------------------------------------------------------------------------------------
// de Boor's construction

// The Cox-de Boor basis, written out here so that the test does not trust the code it checks.
double basis(const std::vector<double>& u, size_t i, int p, double t) {
    if (p == 0) return u[i] <= t && t < u[i + 1] ? 1.0 : 0.0;
    double v = 0;
    if (u[i + static_cast<size_t>(p)] > u[i]) v += (t - u[i]) / (u[i + static_cast<size_t>(p)] - u[i]) * basis(u, i, p - 1, t);
    if (u[i + static_cast<size_t>(p) + 1] > u[i + 1])
        v += (u[i + static_cast<size_t>(p) + 1] - t) / (u[i + static_cast<size_t>(p) + 1] - u[i + 1]) * basis(u, i + 1, p - 1, t);
    return v;
}

TEST(DeBoorConstruction, ShowsTheActivePointsEveryLevelAndThePointAtMu) {
    Curve c = curve(CurveKind::BSpline, {{1, 1, 0}, {2, 7, 0}, {6, 9, 0}, {8, 3, 0}, {11, 2, 0}, {13, 8, 0}, {15, 9, 0}});
    c.degree = 3;  // default knots 0 0 0 0 1 2 3 4 4 4 4: domain [0, 4]
    const std::vector<double> u{0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4};
    const ViewTransform view = ViewTransform::fit({{0, 0}, {16, 10}}, {800, 500});
    SceneStyle style;
    style.layers = Layers{false, false, false, true, false, false, false, false, false};
    for (const double mu : {0.1, 0.4, 0.7}) {
        SceneFocus focus;
        focus.mu = mu;
        const double t = 4 * mu;
        // The point at t, and the span s with u_s <= t < u_(s+1): active points P_(s-3)..P_s.
        Point truth(0.0);
        for (size_t i = 0; i < c.points.size(); ++i) truth += basis(u, i, 3, t) * c.points[i];
        size_t s = 3;
        while (u[s + 1] <= t) ++s;
        const SceneGeometry g = buildSceneGeometry(std::span<const Curve>(&c, 1), view, style, focus);
        std::vector<Marker> markers;
        int polylines = 0;
        for (const DrawItem& item : g.items) {
            if (const auto* m = std::get_if<MarkerBatch>(&item)) markers.insert(markers.end(), m->markers.begin(), m->markers.end());
            if (std::holds_alternative<StrokeBatch>(item)) ++polylines;
        }
        EXPECT_EQ(polylines, 3) << "levels 0, 1, 2 as polylines (level 3 is the point)";
        int active = 0, levelPoints = 0, atMu = 0;
        for (const Marker& m : markers) {
            if (m.shape == MarkerShape::Square) {
                ++active;
                bool found = false;
                for (size_t i = s - 3; i <= s; ++i)
                    found = found || glm::length(glm::dvec2(m.centre) - view.worldToPixel(c.points[i])) < 1e-3;
                EXPECT_TRUE(found) << "mu " << mu;
            } else if (m.radiusPx > style.pointRadiusPx) {
                ++atMu;
                EXPECT_LT(glm::length(glm::dvec2(m.centre) - view.worldToPixel(truth)), 1e-3) << "mu " << mu;
            } else {
                ++levelPoints;
            }
        }
        EXPECT_EQ(active, 4);
        EXPECT_EQ(levelPoints, 3 + 2);
        EXPECT_EQ(atMu, 1);
    }
}

}  // namespace
}  // namespace splinelab
