// The readout of the curve under the cursor, against the closed forms of a scaled parabola (X = 400 + 200 x,
// Y = 100 + 200 x^2 for x in [-1, 1]): curvature scales by 1/200, arc length by 200.
#include <gtest/gtest.h>

#include <cmath>

#include "editor/cursor_readout.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::px;
using test::stateWith;

double parabolaLength(double u) { return u / 2 * std::sqrt(1 + 4 * u * u) + std::asinh(2 * u) / 4; }

TEST(CursorReadout, TheCurveUnderTheCursorAndItsFacts) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(200, 300, 0), Point(400, -100, 0), Point(600, 300, 0)});
    EditorState s = stateWith({c});
    EXPECT_FALSE(cursorReadout(s)) << "no cursor yet";
    const double x = 0.3, t = (x + 1) / 2;
    s.cursorPixel = px(400 + 200 * x, 100 + 200 * x * x) + glm::dvec2(0, 0.5);  // half a pixel off the curve
    const auto r = cursorReadout(s);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->curve, 0);
    const double sx = std::sqrt(1 + 4 * x * x);
    // The pick lands within half a pixel: t within about 0.5 / 200 of the closed form's.
    EXPECT_NEAR(r->facts.t, t, 2e-3);
    const double xp = 2 * r->facts.t - 1, sp = std::sqrt(1 + 4 * xp * xp);  // the facts at the picked t exactly
    EXPECT_NEAR(r->facts.point.x, 400 + 200 * xp, 1e-9);
    EXPECT_NEAR(r->facts.point.y, 100 + 200 * xp * xp, 1e-9);
    EXPECT_NEAR(r->facts.tangent.x, 1 / sp, 1e-12);
    EXPECT_NEAR(r->facts.tangent.y, 2 * xp / sp, 1e-12);
    EXPECT_NEAR(r->facts.curvature, 2 / (sp * sp * sp) / 200, 1e-14);
    EXPECT_NEAR(r->facts.arcLength, 200 * (parabolaLength(xp) - parabolaLength(-1)), 1e-7);
    EXPECT_NEAR(r->facts.curvature, 2 / (sx * sx * sx) / 200, 1e-4);
    const std::string line = readoutText(*r, 2);
    EXPECT_EQ(line.rfind("curve 0  t 0.6", 0), 0u) << line;
    EXPECT_NE(line.find("  tangent ("), std::string::npos) << line;
    EXPECT_NE(line.find("  curvature 0.00"), std::string::npos) << line;
    // Far from every curve: nothing.
    s.cursorPixel = px(700, 550);
    EXPECT_FALSE(cursorReadout(s));
}

TEST(CursorReadout, DuringACurveDragItFollowsTheGrabbedPoint) {
    const Curve c = makeCurve(CurveKind::Bezier, {Point(200, 300, 0), Point(400, -100, 0), Point(600, 300, 0)});
    EditorState s = stateWith({c});
    const Point at = curveEval(c, 0.25);
    pointerDown(s, px(at.x, at.y), {});
    pointerMove(s, px(at.x + 30, at.y + 20), {});
    const auto r = cursorReadout(s);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->facts.point.x, at.x + 30, 1e-6);
    EXPECT_NEAR(r->facts.point.y, at.y + 20, 1e-6);
    pointerUp(s);
}

// On a long NURBS with its own knots the readout's pick (the editor's index, searching the chunks near the cursor)
// is the whole search's: the same curve and parameter.
TEST(CursorReadout, OnALongNurbsItPicksAsTheWholeSearchDoes) {
    std::vector<Point> P;
    for (int i = 0; i < 2000; ++i) P.push_back(Point(20 + i * 0.38, 300 + 150 * std::sin(i * 0.013), 0.0));
    Curve c = makeCurve(CurveKind::BSpline, P);
    c.degree = 3;
    for (int i = 0; i < 2000; ++i) c.weights.push_back(1.0 + 0.5 * std::sin(i * 0.7));
    c.knots.assign(4, 0.0);
    for (int v = 1; c.knots.size() < P.size(); ++v)
        for (int q = 0; q < (v % 4 == 0 ? 2 : 1) && c.knots.size() < P.size(); ++q) c.knots.push_back(v);
    c.knots.insert(c.knots.end(), 4, c.knots.back() + 1.0);
    ASSERT_FALSE(curveProblem(c).has_value()) << *curveProblem(c);
    EditorState s = stateWith({c});
    int hits = 0;
    for (int k = 0; k < 40; ++k) {
        const Domain d = curveDomain(c);
        const Point at = curveEval(c, d.t0 + (d.t1 - d.t0) * (k + 0.5) / 40.0);
        s.cursorPixel = s.view.worldToPixel(at) + glm::dvec2(0.5 * (k % 5), -0.75 * (k % 3));
        const auto r = cursorReadout(s);
        const auto want = pickCurve(s.doc.curves, s.view, *s.cursorPixel, s.pick.radiusPx, s.style.selection.curve);
        ASSERT_EQ(r.has_value(), want.has_value()) << k;
        if (!r) continue;
        ++hits;
        EXPECT_EQ(r->curve, want->curve) << k;
        EXPECT_NEAR(r->facts.t, want->t, 1e-9 * d.t1) << k;
    }
    EXPECT_GT(hits, 30);
}

}  // namespace
}  // namespace splinelab
