// Scene geometry without GL: flattening in pixel space meets the tolerance, handles sit at knot + gradient / 3,
// markers tell knots from control points, and the construction uses the patch holding mu * k.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include <glm/geometric.hpp>

#include "curves/curve.hpp"
#include "curves/hermite.hpp"
#include "curves/patches.hpp"
#include "render/scene_geometry.hpp"

namespace splinelab {
namespace {

Curve bezier(std::vector<Point> pts, CurveKind kind = CurveKind::Bezier) {
    Curve c;
    c.kind = kind;
    c.points = std::move(pts);
    return c;
}

// Independent de Casteljau, so the test does not trust the code it checks.
Point casteljau(std::vector<Point> p, double t) {
    for (size_t n = p.size(); n > 1; --n)
        for (size_t i = 0; i + 1 < n; ++i) p[i] = (1 - t) * p[i] + t * p[i + 1];
    return p[0];
}

double distanceToPolyline(glm::dvec2 q, const std::vector<glm::dvec2>& poly) {
    double best = 1e300;
    for (size_t i = 1; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i - 1], ab = poly[i] - a;
        const double len2 = glm::dot(ab, ab);
        const double h = len2 > 0 ? std::clamp(glm::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, glm::length(q - (a + h * ab)));
    }
    return best;
}

TEST(FlattenToPixels, WithinTheToleranceAtEveryZoom) {
    const Curve c = bezier({{0, 0, 0}, {1, 3, 0}, {4, -2, 0}, {5, 1, 0}});
    for (const double zoom : {0.01, 1.0, 100.0, 1e4}) {
        ViewTransform v = ViewTransform::fit({{0, -1}, {5, 2}}, {1000, 600});
        v = v.zoomedAbout({500, 300}, zoom);
        const PixelPolyline poly = flattenToPixels(c, v, 0.25);
        ASSERT_GE(poly.points.size(), 2u);
        for (int i = 0; i <= 400; ++i) {
            const glm::dvec2 truth = v.worldToPixel(casteljau(c.points, i / 400.0));
            EXPECT_LE(distanceToPolyline(truth, poly.points), 0.25 + 1e-6) << "zoom " << zoom << " at " << i;
        }
    }
}

TEST(FlattenToPixels, RecordsWhereEachPieceStarts) {
    const Curve c = bezier({{0, 0, 0}, {1, 1, 0}, {2, 1, 0}, {3, 0, 0}, {4, -1, 0}, {5, -1, 0}, {6, 0, 0}},
                           CurveKind::BezierSpline);
    const ViewTransform v = ViewTransform::fit({{0, -1}, {6, 1}}, {600, 200});
    const PixelPolyline poly = flattenToPixels(c, v, 0.25);
    ASSERT_EQ(poly.pieceStart.size(), 2u);
    EXPECT_EQ(poly.pieceStart[0], 0);
    const glm::dvec2 joint = v.worldToPixel(c.points[3]);
    EXPECT_NEAR(poly.points[poly.pieceStart[1]].x, joint.x, 1e-9);
    EXPECT_NEAR(poly.points[poly.pieceStart[1]].y, joint.y, 1e-9);
}

TEST(FlattenToPixels, InvalidCurveGivesNothing) {
    const Curve c = bezier({{0, 0, 0}, {1, 1, 0}}, CurveKind::BezierSpline);  // needs 3k+1 points
    EXPECT_TRUE(flattenToPixels(c, ViewTransform{}, 0.25).points.empty());
}

TEST(StrokeSegments, CarryRunningLengths) {
    const std::vector<glm::dvec2> poly{{0, 0}, {3, 4}, {3, 10}};
    const auto segs = strokeSegments(poly);
    ASSERT_EQ(segs.size(), 2u);
    EXPECT_FLOAT_EQ(segs[0].s0, 0);
    EXPECT_FLOAT_EQ(segs[1].s0, 5);
}

TEST(HermiteHandles, AtKnotPlusGradientOverThree) {
    Curve c;
    c.kind = CurveKind::Hermite;
    c.points = {{0, 0, 0}, {4, 2, 0}, {8, 0, 0}};
    c.tangents = {Point(3, 6, 0), std::nullopt, std::nullopt};
    const Point h0 = knotHandle(c, 0);
    EXPECT_DOUBLE_EQ(h0.x, 1);
    EXPECT_DOUBLE_EQ(h0.y, 2);
    const Point h1 = knotHandle(c, 1);  // central difference (8 - 0, 0 - 0) / 2 = (4, 0)
    EXPECT_DOUBLE_EQ(h1.x, 4 + 4.0 / 3);
    EXPECT_DOUBLE_EQ(h1.y, 2);
    const Point g = gradientFromHandle(c.points[0], h0);
    EXPECT_DOUBLE_EQ(g.x, 3);
    EXPECT_DOUBLE_EQ(g.y, 6);
    EXPECT_TRUE(knotHandles(bezier({{0, 0, 0}, {1, 1, 0}})).empty());
}

TEST(ConstructionPatch, ChainUsesThePatchHoldingMuTimesK) {
    const Curve s = bezier({{0, 0, 0}, {1, 1, 0}, {2, 1, 0}, {3, 0, 0}, {4, -1, 0}, {5, -1, 0}, {6, 0, 0}},
                           CurveKind::BezierSpline);
    const auto a = constructionPatch(s, 0.25);  // mu k = 0.5: patch 0 at 0.5
    ASSERT_TRUE(a);
    EXPECT_DOUBLE_EQ(a->localMu, 0.5);
    EXPECT_EQ(a->ctrl.front(), s.points[0]);
    const auto b = constructionPatch(s, 0.75);  // mu k = 1.5: patch 1 at 0.5
    ASSERT_TRUE(b);
    EXPECT_DOUBLE_EQ(b->localMu, 0.5);
    EXPECT_EQ(b->ctrl.front(), s.points[3]);
    const auto e = constructionPatch(s, 1.0);  // the end belongs to the last patch
    ASSERT_TRUE(e);
    EXPECT_DOUBLE_EQ(e->localMu, 1.0);
    EXPECT_EQ(e->ctrl.back(), s.points[6]);
    Curve h;
    h.kind = CurveKind::Hermite;
    h.points = {{0, 0, 0}, {1, 0, 0}};
    EXPECT_FALSE(constructionPatch(h, 0.5));
}

TEST(SceneGeometry, LayersSwitchItemsOff) {
    const std::vector<Curve> curves{bezier({{0, 0, 0}, {1, 1, 0}, {2, 0, 0}})};
    const ViewTransform v = ViewTransform::fit({{0, 0}, {2, 1}}, {200, 100});
    SceneStyle style;
    style.layers = Layers{false, false, false, false, false, false};
    EXPECT_TRUE(buildSceneGeometry(curves, v, style, {}).items.empty());
    style.layers.curve = true;
    const SceneGeometry g = buildSceneGeometry(curves, v, style, {});
    ASSERT_EQ(g.items.size(), 1u);
    EXPECT_TRUE(std::holds_alternative<CurveStrokeRef>(g.items[0]));
}

TEST(SceneGeometry, HiddenCurvesAreNotDrawn) {
    std::vector<Curve> curves{bezier({{0, 0, 0}, {1, 1, 0}, {2, 0, 0}})};
    curves[0].hidden = true;
    SceneStyle style;
    style.layers = Layers{true, true, true, true, true, false};
    EXPECT_TRUE(buildSceneGeometry(curves, ViewTransform::fit({{0, 0}, {2, 1}}, {200, 100}), style, {}).items.empty());
}

// A PointBatch made a piece at a time, of any size, is the same batch: the pieces end to end, and a polygon's
// running lengths carried across them.
TEST(PointPieces, AnyPieceSizeGivesTheSameBatch) {
    Curve h;
    h.kind = CurveKind::Hermite;
    for (int i = 0; i < 40; ++i) h.points.push_back(Point(i * 10.0, 50 + 20 * std::sin(i * 0.7), 0.0));
    Curve s = bezier({}, CurveKind::BezierSpline);
    for (int i = 0; i <= 3 * 12; ++i) s.points.push_back(Point(i * 11.0, 80 + 30 * std::cos(i * 1.3), 0.0));
    const std::vector<Curve> curves{h, s};
    const ViewTransform v = ViewTransform::fit({{0, 0}, {400, 120}}, {400, 200});
    // Polygon spans as chunks cut them, the last reaching the curve's end point (a lone-point span: a dot).
    const std::vector<PointSpan> polygonSpans{{1, 0, 9}, {1, 9, 21}, {1, 27, 37}, {1, 36, 37}};
    const std::vector<PointSpan> knotSpans{{0, 0, 17}, {0, 20, 40}, {1, 3, 30}};
    for (PointPart part : {PointPart::Polygon, PointPart::GradientLines, PointPart::GradientEnds, PointPart::Points}) {
        PointBatch batch;
        batch.part = part;
        batch.spans = part == PointPart::Polygon ? polygonSpans : part == PointPart::Points ? knotSpans
                                                                                            : std::vector<PointSpan>(knotSpans.begin(), knotSpans.begin() + 2);
        PointPieces whole(batch, curves, v);
        std::vector<StrokeSegment> oneGo;
        std::vector<Marker> oneGoMarkers;
        if (batch.strokes()) EXPECT_EQ(whole.next(oneGo, 1u << 20), whole.size());
        else EXPECT_EQ(whole.next(oneGoMarkers, 1u << 20), whole.size());
        EXPECT_EQ(oneGo.size() + oneGoMarkers.size(), whole.size());
        for (std::size_t piece : {1, 3, 7, 64}) {
            PointPieces pieces(batch, curves, v);
            for (int round = 0; round < 2; ++round) {  // and again after a restart, as the second stroke pass
                pieces.restart();
                std::vector<StrokeSegment> segs;
                std::vector<Marker> marks;
                for (;;) {
                    const std::size_t before = segs.size() + marks.size();
                    const std::size_t n = batch.strokes() ? pieces.next(segs, piece) : pieces.next(marks, piece);
                    if (n == 0) break;
                    EXPECT_LE(n, piece);
                    EXPECT_EQ(segs.size() + marks.size(), before + n);
                }
                ASSERT_EQ(segs.size(), oneGo.size());
                for (std::size_t k = 0; k < segs.size(); ++k) {
                    EXPECT_EQ(segs[k].a, oneGo[k].a);
                    EXPECT_EQ(segs[k].b, oneGo[k].b);
                    EXPECT_EQ(segs[k].s0, oneGo[k].s0);
                }
                ASSERT_EQ(marks.size(), oneGoMarkers.size());
                for (std::size_t k = 0; k < marks.size(); ++k) EXPECT_EQ(marks[k].centre, oneGoMarkers[k].centre);
            }
        }
        if (part == PointPart::Polygon) {
            // Each span is the polyline through its points and the next chunk's first: strokeSegments of it.
            std::vector<StrokeSegment> expected;
            for (const PointSpan& sp : polygonSpans) {
                std::vector<glm::dvec2> poly;
                for (int k = sp.first; k <= std::min(sp.last, 36); ++k) poly.push_back(v.worldToPixel(s.points[static_cast<size_t>(k)]));
                for (const StrokeSegment& seg : strokeSegments(poly)) expected.push_back(seg);
            }
            ASSERT_EQ(oneGo.size(), expected.size());
            for (std::size_t k = 0; k < expected.size(); ++k) {
                EXPECT_EQ(oneGo[k].a, expected[k].a);
                EXPECT_EQ(oneGo[k].b, expected[k].b);
                EXPECT_EQ(oneGo[k].s0, expected[k].s0) << k;
            }
            EXPECT_EQ(oneGo.back().a, oneGo.back().b);  // the lone point {36}
        }
        if (part == PointPart::GradientEnds)  // at knot + gradient / 3
            for (int k = 0; k < 17; ++k) {
                const glm::dvec2 want = v.worldToPixel(knotHandle(h, static_cast<size_t>(k)));
                EXPECT_NEAR(oneGoMarkers[static_cast<size_t>(k)].centre.x, want.x, 1e-3);
                EXPECT_NEAR(oneGoMarkers[static_cast<size_t>(k)].centre.y, want.y, 1e-3);
            }
        if (part == PointPart::Points) {  // knots of the spline are discs, its control points squares
            for (std::size_t k = 37; k < oneGoMarkers.size(); ++k)
                EXPECT_EQ(oneGoMarkers[k].shape, (k - 37 + 3) % 3 == 0 ? MarkerShape::Disc : MarkerShape::Square) << k;
        }
    }
}

// A fitted view of many points draws one marker per pixel cell: exactly one for each cell that holds a point's
// centre (counted here from the points themselves), each the first point of its cell, and none outside the image.
TEST(PointPieces, ManyMarkersDrawOnePerPixelCell) {
    Curve h;
    h.kind = CurveKind::Hermite;
    const int n = 60000;
    for (int i = 0; i < n; ++i) {
        const double x = 1000.0 * i / (n - 1);
        h.points.push_back(Point(x, 300 + 250 * std::sin(x * 0.05), 0.0));
    }
    const std::vector<Curve> curves{h};
    const ViewTransform v = ViewTransform::fit({{0, 0}, {500, 600}}, {320, 200});  // half the wave is off the image
    PointBatch batch;
    batch.part = PointPart::Points;
    batch.spans = {{0, 0, n}};
    PointPieces pieces(batch, curves, v);
    ASSERT_TRUE(pieces.thinned());
    std::vector<Marker> marks;
    while (pieces.next(marks, 997) > 0) {}
    // The cells, and the first point of each, from the points' own pixel positions.
    const int margin = static_cast<int>(std::ceil(batch.pointRadiusPx)) + 1;
    std::vector<int> firstOfCell;
    std::set<std::pair<long, long>> seen;
    for (int i = 0; i < n; ++i) {
        const glm::dvec2 q = v.worldToPixel(h.points[static_cast<size_t>(i)]);
        const long cx = static_cast<long>(std::floor(q.x)), cy = static_cast<long>(std::floor(q.y));
        if (cx < -margin || cy < -margin || cx >= v.size.x + margin || cy >= v.size.y + margin) continue;
        if (!seen.insert({cx, cy}).second) continue;
        firstOfCell.push_back(i);
    }
    ASSERT_EQ(marks.size(), firstOfCell.size());
    EXPECT_LT(marks.size(), static_cast<size_t>(n) / 10);
    for (size_t k = 0; k < marks.size(); ++k) {
        const glm::vec2 want(v.worldToPixel(h.points[static_cast<size_t>(firstOfCell[k])]));
        EXPECT_EQ(marks[k].centre, want) << k;
    }
    // After a restart the same markers come again.
    pieces.restart();
    std::vector<Marker> again;
    while (pieces.next(again, 5000) > 0) {}
    EXPECT_EQ(again.size(), marks.size());
    // At or below the limit, every marker is drawn, on top of each other or not.
    batch.spans = {{0, 0, static_cast<int>(kMarkerDetailLimit)}};
    PointPieces all(batch, curves, v);
    EXPECT_FALSE(all.thinned());
    std::vector<Marker> every;
    while (all.next(every, 4096) > 0) {}
    EXPECT_EQ(every.size(), kMarkerDetailLimit);
}

TEST(Palette, ThemesDifferAndCurvesAreDistinct) {
    const Palette& light = paletteFor(Theme::Light);
    const Palette& dark = paletteFor(Theme::Dark);
    EXPECT_NE(light.background, dark.background);
    for (size_t i = 0; i < light.curves.size(); ++i)
        for (size_t j = i + 1; j < light.curves.size(); ++j) EXPECT_NE(light.curves[i], light.curves[j]);
}

}  // namespace
}  // namespace splinelab
