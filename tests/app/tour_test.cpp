// The bundled tour: every stop's document is embedded and loads; the tour description is checked; the stops beyond
// the lecture show what their texts claim (an exact circle, local control, C2 against C1, a loop that centripetal
// parameters remove), checked against the mathematics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include "curves/bspline.hpp"
#include "editor/files/document_files.hpp"
#include "editor/tour/bundled.hpp"
#include "editor/tour/tour.hpp"

namespace splinelab {
namespace {

TEST(BundledTour, EveryLectureFigureIsAStopAndLoads) {
    const TourResult t = bundledTour();
    ASSERT_TRUE(t.error.empty()) << t.error;
    size_t figures = 0;  // the lecture's, then those beyond it
    for (const char* folder : {"assets/lecture", "assets/beyond"})
        for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(SPLINELAB_SOURCE_DIR) / folder))
            if (e.path().extension() == ".json") ++figures;
    EXPECT_EQ(t.stops.size(), figures);
    for (const TourStop& s : t.stops) {
        EXPECT_FALSE(s.title.empty());
        EXPECT_FALSE(s.text.empty()) << s.sourceName;
        EXPECT_FALSE(s.document.curves.empty()) << s.sourceName;
        for (const Curve& c : s.document.curves) EXPECT_FALSE(curveProblem(c)) << s.sourceName;
    }
}

TEST(BundledTour, BadDescriptionsAreNamed) {
    auto none = [](std::string_view) -> std::optional<std::string_view> { return std::nullopt; };
    EXPECT_NE(parseTour("[]", none).error.find("not a JSON object"), std::string::npos);
    EXPECT_NE(parseTour(R"({"splinelab-tour": 1, "stops": [{"document": "x.json"}]})", none).error.find("stops[0].document"),
              std::string::npos);
    auto one = [](std::string_view) -> std::optional<std::string_view> {
        return R"({"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0, 0], [1, 1]]}]})";
    };
    const TourResult ok = parseTour(R"({"splinelab-tour": 1, "stops": [{"document": "x.json", "show": "curve,grid", "mu": 0.75}]})", one);
    ASSERT_TRUE(ok.error.empty()) << ok.error;
    EXPECT_EQ(ok.stops[0].layers, (Layers{true, false, false, false, false, true}));
    EXPECT_EQ(ok.stops[0].mu, 0.75);
    EXPECT_NE(parseTour(R"({"splinelab-tour": 1, "stops": [{"document": "x.json", "show": "curves"}]})", one).error.find(".show"),
              std::string::npos);
}

TEST(BundledTour, SelectNamesAPointOfTheStopsDocument) {
    auto two = [](std::string_view) -> std::optional<std::string_view> {
        return R"({"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0, 0], [1, 1]]},
                                              {"name": "b:c", "kind": "bezier", "points": [[0, 0], [1, 1], [2, 0]]}]})";
    };
    auto stop = [&](const std::string& select) {
        return parseTour(R"({"splinelab-tour": 1, "stops": [{"document": "x.json", "select": )" + select + "}]}", two);
    };
    const TourResult none = parseTour(R"({"splinelab-tour": 1, "stops": [{"document": "x.json"}]})", two);
    ASSERT_TRUE(none.error.empty()) << none.error;
    EXPECT_FALSE(none.stops[0].select);
    const TourResult byIndex = stop(R"("0:1")"), byName = stop(R"("b:c:2")");
    ASSERT_TRUE(byIndex.error.empty()) << byIndex.error;
    EXPECT_EQ(byIndex.stops[0].select, (PointRef{0, 1, false}));
    ASSERT_TRUE(byName.error.empty()) << byName.error;  // split at the last ':': the curve "b:c"
    EXPECT_EQ(byName.stops[0].select, (PointRef{1, 2, false}));
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"6", "tour.json: stops[0].select: expected a string CURVE:POINT"},
        {R"("6")", "tour.json: stops[0].select: expected CURVE:POINT"},
        {R"("0:-1")", "tour.json: stops[0].select: expected CURVE:POINT"},
        {R"("0:2")", "tour.json: stops[0].select: curve 0 ('') has 2 points: 2 is not an index from 0 to 1"},
        {R"("c:0")", "tour.json: stops[0].select: no curve has the name 'c', and it is not an index from 0 to 1"},
    };
    for (const auto& [select, message] : bad) {
        const TourResult r = stop(select);
        EXPECT_TRUE(r.stops.empty()) << select;
        EXPECT_EQ(r.error.rfind(message, 0), 0u) << select << ": " << r.error;
    }
}

// ---------------------------------------------------------------------------------------------------------
// Beyond the lecture

const TourStop& stopOf(const TourResult& t, std::string_view document) {
    const auto it = std::find_if(t.stops.begin(), t.stops.end(), [&](const TourStop& s) { return s.sourceName == document; });
    if (it == t.stops.end()) throw std::runtime_error("no stop shows " + std::string(document));
    return *it;
}

TEST(BeyondTheLecture, FiveStopsFollowTheLecturesInOrder) {
    const TourResult t = bundledTour();
    ASSERT_TRUE(t.error.empty()) << t.error;
    ASSERT_EQ(t.stops.size(), 15u);
    for (size_t i = 0; i < t.stops.size(); ++i) {
        const TourStop& s = t.stops[i];
        EXPECT_EQ(s.title.rfind(std::to_string(i + 1) + ". ", 0), 0u) << s.title;
        EXPECT_EQ(s.sourceName.rfind(i < 10 ? "lecture/" : "beyond/", 0), 0u) << s.sourceName;
        EXPECT_EQ(s.part, i < 10 ? "" : "Beyond the lecture") << s.title;
    }
    const TourStop& deBoor = stopOf(t, "beyond/11-bspline-de-boor.json");
    EXPECT_TRUE(deBoor.layers.construction);
    EXPECT_EQ(deBoor.document.curves[0].kind, CurveKind::BSpline);
    EXPECT_EQ(deBoor.document.curves[0].degree, 3);
}

TEST(BeyondTheLecture, TheNurbsCircleIsAtItsRadiusEverywhere) {
    const TourResult t = bundledTour();
    const Curve& c = stopOf(t, "beyond/13-nurbs-circle.json").document.curves.at(0);
    ASSERT_EQ(c.points.size(), 9u);
    ASSERT_EQ(c.degree, 2);
    for (size_t i = 0; i < 9; ++i) EXPECT_EQ(c.weights.at(i), i % 2 == 0 ? 1.0 : std::sqrt(2.0) / 2) << i;
    // Centre and radius from the control square: the midpoint of P0 and P4, the distance to P0.
    const Point centre = (c.points[0] + c.points[4]) / 2.0;
    const double r = glm::length(c.points[0] - centre);
    const Domain d = curveDomain(c);
    double worst = 0;
    for (int k = 0; k <= 40000; ++k) {
        const double u = d.t0 + (d.t1 - d.t0) * k / 40000;
        worst = std::max(worst, std::abs(glm::length(curveEval(c, u) - centre) - r));
    }
    EXPECT_LT(worst, 1e-12 * r);
    // The whole circle, once: each quarter span ends at the next side's midpoint.
    for (int q = 0; q <= 4; ++q) EXPECT_LT(glm::length(curveEval(c, q) - c.points[static_cast<size_t>(2 * q)]), 1e-12 * r) << q;
}

TEST(BeyondTheLecture, MovingOneControlPointMovesOnlyPPlusOneSpans) {
    const TourResult t = bundledTour();
    const Document& doc = stopOf(t, "beyond/12-bspline-local-control.json").document;
    ASSERT_EQ(doc.curves.size(), 2u);
    const Curve &a = doc.curves[0], &b = doc.curves[1];
    ASSERT_EQ(a.points.size(), b.points.size());
    std::vector<size_t> moved;
    for (size_t i = 0; i < a.points.size(); ++i)
        if (a.points[i] != b.points[i]) moved.push_back(i);
    ASSERT_EQ(moved.size(), 1u);
    const size_t k = moved[0];
    const int p = a.degree;
    ASSERT_EQ(p, 3);
    // The clamped uniform knots: N_k,p is non-zero on [u_k, u_(k+p+1)] only.
    const std::vector<double> u = clampedUniformKnots(a.points.size(), p);
    const double lo = u[k], hi = u[k + static_cast<size_t>(p) + 1];
    int spansThatMoved = 0;
    for (size_t s = static_cast<size_t>(p); s < a.points.size(); ++s) {  // the spans [u_s, u_(s+1)] of the domain
        double most = 0;
        for (int j = 0; j <= 100; ++j) {
            const double tt = u[s] + (u[s + 1] - u[s]) * j / 100;
            most = std::max(most, glm::length(curveEval(a, tt) - curveEval(b, tt)));
        }
        const bool inside = u[s] >= lo && u[s + 1] <= hi;
        if (inside) {
            EXPECT_GT(most, 0.01) << s;
            ++spansThatMoved;
        } else {
            EXPECT_LT(most, 1e-12) << s;
        }
    }
    EXPECT_EQ(spansThatMoved, p + 1);
    EXPECT_LT(static_cast<size_t>(p + 1), a.points.size() - static_cast<size_t>(p));  // fewer than all of them
}

TEST(BeyondTheLecture, TheLocalControlStopShowsTheMovedPointsSpans) {
    const TourResult t = bundledTour();
    const TourStop& local = stopOf(t, "beyond/12-bspline-local-control.json");
    // The moved point of the second curve is selected, with the layer that highlights where the curve depends on it.
    ASSERT_TRUE(local.select);
    EXPECT_EQ(*local.select, (PointRef{1, 6, false}));
    EXPECT_NE(local.document.curves[0].points[6], local.document.curves[1].points[6]);
    EXPECT_TRUE(local.layers.influence);
    EXPECT_TRUE(local.layers.curve && local.layers.points && local.layers.polygon);
    // Showing the stop selects it; the other stops select nothing.
    EditorState s = makeEditorState(Document{}, "", glm::ivec2(900, 600));
    startTour(s, t.stops);
    EXPECT_TRUE(s.focus.selection.points.empty());
    const int index = static_cast<int>(&local - t.stops.data());
    ASSERT_TRUE(goToTourStop(s, index));
    EXPECT_EQ(s.focus.selection.points, (std::vector<PointRef>{PointRef{1, 6, false}}));
    EXPECT_EQ(s.focus.selection.curve, 1);
    ASSERT_TRUE(goToTourStop(s, index + 1));
    EXPECT_TRUE(s.focus.selection.points.empty());
}

// The jump of the second derivative at t, from the two sides (finite differences of the exact first derivative).
double secondDerivativeJump(const Curve& c, double t, double h = 1e-5) {
    const Point left = (curveDeriv(c, t - 1e-9) - curveDeriv(c, t - h)) / (h - 1e-9);
    const Point right = (curveDeriv(c, t + h) - curveDeriv(c, t + 1e-9)) / (h - 1e-9);
    return glm::length(right - left);
}

TEST(BeyondTheLecture, TheNaturalCubicIsC2WhereHermitePatchesAreOnlyC1) {
    const TourResult t = bundledTour();
    const Document& doc = stopOf(t, "beyond/14-natural-cubic-vs-hermite.json").document;
    ASSERT_EQ(doc.curves.size(), 2u);
    const Curve &natural = doc.curves[0], &hermite = doc.curves[1];
    ASSERT_EQ(natural.kind, CurveKind::NaturalCubic);
    ASSERT_EQ(hermite.kind, CurveKind::Hermite);
    ASSERT_EQ(natural.points.size(), hermite.points.size());
    const Point shift = hermite.points[0] - natural.points[0];  // the same knots, the copy shifted
    for (size_t i = 0; i < natural.points.size(); ++i) EXPECT_EQ(hermite.points[i] - natural.points[i], shift) << i;
    double naturalWorst = 0, hermiteLeast = 1e300;
    for (size_t i = 1; i + 1 < natural.points.size(); ++i) {
        const double ti = static_cast<double>(i);
        EXPECT_LT(glm::length(curveDeriv(natural, ti - 1e-12) - curveDeriv(natural, ti + 1e-12)), 1e-6) << i;  // C1
        EXPECT_LT(glm::length(curveDeriv(hermite, ti - 1e-12) - curveDeriv(hermite, ti + 1e-12)), 1e-6) << i;  // C1
        naturalWorst = std::max(naturalWorst, secondDerivativeJump(natural, ti));
        hermiteLeast = std::min(hermiteLeast, secondDerivativeJump(hermite, ti));
    }
    EXPECT_LT(naturalWorst, 1e-3);  // C2: no jump (to the finite differences' accuracy)
    EXPECT_GT(hermiteLeast, 0.5);   // C1 only: a jump at every interior knot
}

// Whether the polyline through the curve's samples crosses itself (segments that are not neighbours intersect).
bool selfIntersects(const Curve& c, int samples) {
    const Domain d = curveDomain(c);
    std::vector<glm::dvec2> q;
    for (int k = 0; k <= samples; ++k) {
        const Point p = curveEval(c, d.t0 + (d.t1 - d.t0) * k / samples);
        q.push_back({p.x, p.y});
    }
    auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
    for (size_t i = 0; i + 1 < q.size(); ++i)
        for (size_t j = i + 2; j + 1 < q.size(); ++j)
            if (cross(q[i], q[i + 1], q[j]) * cross(q[i], q[i + 1], q[j + 1]) < 0 &&
                cross(q[j], q[j + 1], q[i]) * cross(q[j], q[j + 1], q[i + 1]) < 0)
                return true;
    return false;
}

TEST(BeyondTheLecture, UniformCatmullRomLoopsWhereCentripetalDoesNot) {
    const TourResult t = bundledTour();
    const Document& doc = stopOf(t, "beyond/15-catmull-rom-uniform-vs-centripetal.json").document;
    ASSERT_EQ(doc.curves.size(), 2u);
    const Curve &uniform = doc.curves[0], &centripetal = doc.curves[1];
    EXPECT_EQ(uniform.points, centripetal.points);
    EXPECT_EQ(uniform.alpha, 0.0);
    EXPECT_EQ(centripetal.alpha, 0.5);
    EXPECT_TRUE(selfIntersects(uniform, 600));
    EXPECT_FALSE(selfIntersects(centripetal, 600));
    // The loop is in the short segment: there the uniform curve's x turns back, the centripetal one's never does.
    auto xTurnsBack = [](const Curve& c) {
        for (int k = 0; k <= 1000; ++k)
            if (curveDeriv(c, 1 + k / 1000.0).x < 0) return true;
        return false;
    };
    EXPECT_TRUE(xTurnsBack(uniform));
    EXPECT_FALSE(xTurnsBack(centripetal));
}

}  // namespace
}  // namespace splinelab
