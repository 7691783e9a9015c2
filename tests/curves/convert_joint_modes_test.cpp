// convert --keep shape to a bezier-spline gives each joint the handle mode its smoothness calls for, checked against
// the handles themselves: symmetric where the source is C1 (the handles mirror each other: equal derivatives in t),
// smooth where it is only G1 (collinear, of different lengths), corner where it kinks; and the other way, a chain
// with auto joints converts its auto handles.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "curves/curve.hpp"
#include "curves/joint_modes.hpp"
#include "curves/measure.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::dist;
using splinelab::test::makeCurve;

namespace {

// Unevenly spaced knots: a centripetal Catmull-Rom's intervals differ, so its t-derivative jumps at them.
const std::vector<Point> kKnots = {Point(0, 0, 0), Point(100, 150, 0), Point(130, 100, 0), Point(300, 0, 0),
                                   Point(380, 60, 0)};

Curve toChain(const Curve& c) {
    ShapeConversion r = convertKeepingShape(c, CurveKind::BezierSpline);
    EXPECT_TRUE(r.curve) << r.reason;
    return r.curve ? *r.curve : Curve{};
}

// The two handles of joint i, from the joint: incoming (points[3i - 1]) and outgoing (points[3i + 1]); at a closing
// joint the incoming one is the last patch's.
struct Handles {
    Point in, out;
};
Handles handlesAt(const Curve& chain, size_t i) {
    const size_t n = chain.points.size(), k = (n - 1) / 3;
    const Point j = chain.points[3 * i];
    const Point in = (i == 0 ? chain.points[3 * k - 1] : chain.points[3 * i - 1]) - j;
    const Point out = chain.points[i == k ? 1 : 3 * i + 1] - j;
    return {in, out};
}

double scaleOf(const Curve& c) {
    double s = 0;
    for (const Point& p : c.points) s = std::max(s, glm::length(p));
    return s;
}

void expectMirrored(const Curve& chain, size_t i, const std::string& what) {
    const Handles h = handlesAt(chain, i);
    EXPECT_LT(glm::length(h.in + h.out), 1e-12 * scaleOf(chain)) << what << " joint " << i;
}

// Collinear and opposed, of lengths that differ by more than rounding.
void expectSmoothOnly(const Curve& chain, size_t i, const std::string& what) {
    const Handles h = handlesAt(chain, i);
    const Point a = glm::normalize(h.in), b = glm::normalize(h.out);
    EXPECT_LT(glm::length(a + b), 1e-12) << what << " joint " << i << ": collinear";
    EXPECT_GT(std::abs(glm::length(h.in) - glm::length(h.out)), 1e-6 * scaleOf(chain)) << what << " joint " << i;
}

}  // namespace

TEST(ConvertJointModes, NaturalCubicGivesSymmetricJoints) {
    for (const bool closed : {false, true}) {
        Curve c = makeCurve(CurveKind::NaturalCubic, kKnots);
        c.closed = closed;
        const Curve chain = toChain(c);
        const size_t k = (chain.points.size() - 1) / 3;
        ASSERT_EQ(chain.jointModes.size(), k + 1);
        const std::string what = closed ? "closed natural-cubic" : "natural-cubic";
        for (size_t i = 1; i < k; ++i) {
            expectMirrored(chain, i, what);  // C2, hence C1: the handles mirror each other
            EXPECT_EQ(chain.jointModes[i], JointMode::Symmetric) << what << " joint " << i;
        }
        // The ends: an open chain's have one handle each; a closed one's closing joint is C2 as well.
        const JointMode ends = closed ? JointMode::Symmetric : JointMode::Corner;
        if (closed) expectMirrored(chain, 0, what);
        EXPECT_EQ(chain.jointModes.front(), ends) << what;
        EXPECT_EQ(chain.jointModes.back(), ends) << what;
    }
}

TEST(ConvertJointModes, HermiteWithDefaultGradientsGivesSymmetricJoints) {
    for (const bool closed : {false, true}) {
        Curve c = makeCurve(CurveKind::Hermite, kKnots);
        c.closed = closed;
        const Curve chain = toChain(c);
        const size_t k = (chain.points.size() - 1) / 3;
        ASSERT_EQ(chain.jointModes.size(), k + 1);
        for (size_t i = closed ? 0 : 1; i < k; ++i) {
            expectMirrored(chain, i, "hermite");  // one gradient per knot: knot -+ gradient / 3
            EXPECT_EQ(chain.jointModes[i], JointMode::Symmetric) << "joint " << i;
        }
        EXPECT_EQ(chain.jointModes.back(), closed ? JointMode::Symmetric : JointMode::Corner);
    }
}

TEST(ConvertJointModes, CentripetalCatmullRomGivesSmoothJoints) {
    // Barry-Goldman with unequal intervals: the tangent's direction is continuous at a knot, its t-derivative is not.
    for (const bool closed : {false, true}) {
        Curve c = makeCurve(CurveKind::CatmullRom, kKnots);
        c.alpha = 0.5;
        c.closed = closed;
        const Curve chain = toChain(c);
        const size_t k = (chain.points.size() - 1) / 3;
        ASSERT_EQ(chain.jointModes.size(), k + 1);
        const std::string what = closed ? "closed centripetal catmull-rom" : "centripetal catmull-rom";
        for (size_t i = closed ? 0 : 1; i < k; ++i) {
            expectSmoothOnly(chain, i, what);
            EXPECT_EQ(chain.jointModes[i], JointMode::Smooth) << what << " joint " << i;
        }
    }
    // Uniform (alpha 0): the central differences, C1.
    Curve uniform = makeCurve(CurveKind::CatmullRom, kKnots);
    uniform.alpha = 0;
    const Curve chain = toChain(uniform);
    ASSERT_EQ(chain.jointModes.size(), 5u);
    for (size_t i = 1; i < 4; ++i) EXPECT_EQ(chain.jointModes[i], JointMode::Symmetric) << "joint " << i;
}

TEST(ConvertJointModes, ABSplineKinkIsACornerAndASingleBezierHasNoModes) {
    // Degree 3 with a knot of multiplicity 3 at 1: C0 there, a kink for these points; C2 at the simple knot 2.
    Curve b = makeCurve(CurveKind::BSpline, {Point(0, 0, 0), Point(50, 100, 0), Point(100, 100, 0), Point(150, 0, 0),
                                             Point(200, 100, 0), Point(250, 100, 0), Point(300, 0, 0),
                                             Point(350, 50, 0)});
    b.degree = 3;
    b.knots = {0, 0, 0, 0, 1, 1, 1, 2, 3, 3, 3, 3};
    ASSERT_FALSE(curveProblem(b)) << *curveProblem(b);
    const Curve chain = toChain(b);
    ASSERT_EQ(chain.jointModes.size(), 4u);
    EXPECT_EQ(chain.jointModes[1], JointMode::Corner);     // the triple knot: the handles point different ways
    EXPECT_EQ(chain.jointModes[2], JointMode::Symmetric);  // the simple knot, on unit spans: C2
    expectMirrored(chain, 2, "bspline");
    // One patch: two end joints, no modes (the document keeps no "joints" key).
    const Curve single = toChain(makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 2, 0), Point(3, 2, 0), Point(4, 0, 0)}));
    EXPECT_TRUE(single.jointModes.empty());
}

TEST(ConvertJointModes, DraggingAConvertedChainKeepsItsSmoothness) {
    Curve c = makeCurve(CurveKind::CatmullRom, kKnots);
    c.alpha = 0.5;
    Curve smooth = toChain(c);
    Curve symmetric = toChain(makeCurve(CurveKind::NaturalCubic, kKnots));
    // Drag every interior joint's outgoing handle somewhere else: the opposite one follows its mode.
    for (Curve* chain : {&smooth, &symmetric})
        for (size_t i = 1; i + 1 < chain->jointModes.size(); ++i)
            moveChainPoint(*chain, 3 * i + 1, chain->points[3 * i + 1] + Point(17.0 * double(i), -23.0, 0));
    for (const JointContinuity& j : curveJointContinuity(piecedCurve(smooth))) EXPECT_GE(j.geometric, 1) << j.t;
    for (const JointContinuity& j : curveJointContinuity(piecedCurve(symmetric))) EXPECT_GE(j.parametric, 1) << j.t;
}

TEST(ConvertJointModes, AChainWithAutoJointsConvertsItsAutoHandles) {
    // Every joint auto: its handles J -+ g / 3 with g the joints' central difference, i.e. hermite's default
    // gradients; the conversion reads those handles, so the hermite has the joints as knots and no explicit gradient.
    Curve chain = makeCurve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(9, 9, 0), Point(40, 70, 0), Point(100, 150, 0),
                                                       Point(0, 0, 0), Point(0, 0, 0), Point(130, 100, 0), Point(7, 7, 0),
                                                       Point(1, 1, 0), Point(300, 0, 0)});
    for (size_t i = 0; i < 4; ++i) setJointMode(chain, i, JointMode::Auto);
    ShapeConversion h = convertKeepingShape(chain, CurveKind::Hermite);
    ASSERT_TRUE(h.curve) << h.reason;
    EXPECT_EQ(h.curve->points, (std::vector<Point>{Point(0, 0, 0), Point(100, 150, 0), Point(130, 100, 0), Point(300, 0, 0)}));
    EXPECT_TRUE(h.curve->tangents.empty()) << "the auto handles are the default gradients";
    for (double t = 0; t <= 3; t += 0.125) EXPECT_LT(dist(curveEval(chain, t), curveEval(*h.curve, t)), 1e-10) << t;
    // And back: symmetric joints (C1), the ends corners.
    const Curve back = toChain(*h.curve);
    EXPECT_EQ(back.jointModes, (std::vector<JointMode>{JointMode::Corner, JointMode::Symmetric, JointMode::Symmetric,
                                                       JointMode::Corner}));
}
