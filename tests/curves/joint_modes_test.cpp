// Handle modes of bezier-spline joints: the invariants of each mode after random handle and joint moves, computed
// here from the points (cross products, distances), not from the library's own rules.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "curves/joint_modes.hpp"
#include "curves/measure.hpp"
#include "curves/pieced_curve.hpp"
#include "test_support.hpp"

namespace splinelab {
namespace {

using test::dist;

Curve threePatches() {
    return test::makeCurve(CurveKind::BezierSpline, {{0, 0, 0}, {10, 20, 0}, {30, 25, 0}, {40, 0, 0}, {55, -20, 0},
                                                     {70, -5, 0}, {80, 10, 0}, {90, 30, 0}, {105, 20, 0}, {120, 0, 0}});
}

// |(a - j) x (b - j)| / (|a - j| |b - j|): the sine of the angle between the two handles (0: collinear).
double sineBetween(const Point& j, const Point& a, const Point& b) {
    const Point u = a - j, v = b - j;
    const double cross = u.x * v.y - u.y * v.x;
    return std::abs(cross) / (std::hypot(u.x, u.y) * std::hypot(v.x, v.y));
}
// Whether a and b lie on opposite sides of j (the dot product of the two handles is negative).
bool opposed(const Point& j, const Point& a, const Point& b) {
    const Point u = a - j, v = b - j;
    return u.x * v.x + u.y * v.y < 0;
}

TEST(JointModes, NamesRoundTripAndUnknownIsRefused) {
    for (JointMode m : kAllJointModes) EXPECT_EQ(jointModeFromName(jointModeName(m)), m);
    EXPECT_FALSE(jointModeFromName("Smooth"));
    EXPECT_FALSE(jointModeFromName(""));
    EXPECT_EQ(jointModeName(JointMode::Symmetric), "symmetric");
}

TEST(JointModes, PointIndicesAndOppositeHandles) {
    const Curve c = threePatches();  // joints 0, 3, 6, 9
    EXPECT_EQ(jointOfPoint(1), 0u);
    EXPECT_EQ(jointOfPoint(2), 1u);
    EXPECT_EQ(jointOfPoint(3), 1u);
    EXPECT_EQ(jointOfPoint(4), 1u);
    EXPECT_EQ(jointOfPoint(8), 3u);
    EXPECT_FALSE(oppositeHandle(c, 1));  // joint 0 has only an outgoing handle
    EXPECT_FALSE(oppositeHandle(c, 8));  // the last joint only an incoming one
    EXPECT_EQ(oppositeHandle(c, 2), 4u);
    EXPECT_EQ(oppositeHandle(c, 4), 2u);
    EXPECT_EQ(oppositeHandle(c, 7), 5u);
    EXPECT_FALSE(oppositeHandle(c, 3));  // a joint is not a handle
}

TEST(JointModes, CurveProblemChecksTheCount) {
    Curve c = threePatches();
    c.jointModes = {JointMode::Corner, JointMode::Smooth, JointMode::Auto, JointMode::Corner};
    EXPECT_FALSE(curveProblem(c));
    c.jointModes.pop_back();
    ASSERT_TRUE(curveProblem(c));
    EXPECT_NE(curveProblem(c)->find("expected one mode per joint (4), got 3"), std::string::npos);
    Curve h = test::makeCurve(CurveKind::Hermite, {{0, 0, 0}, {1, 1, 0}});
    h.jointModes = {JointMode::Smooth, JointMode::Smooth};
    ASSERT_TRUE(curveProblem(h));
}

TEST(JointModes, SettingSmoothAlignsKeepingLengthsAndSymmetricEqualises) {
    Curve c = threePatches();
    const Point j = c.points[3];
    const double inLen = dist(c.points[2], j), outLen = dist(c.points[4], j);
    setJointMode(c, 1, JointMode::Smooth);
    EXPECT_LT(sineBetween(j, c.points[2], c.points[4]), 1e-14);
    EXPECT_TRUE(opposed(j, c.points[2], c.points[4]));
    EXPECT_NEAR(dist(c.points[2], j), inLen, 1e-12 * inLen);
    EXPECT_NEAR(dist(c.points[4], j), outLen, 1e-12 * outLen);
    EXPECT_EQ(c.points[3], j);
    setJointMode(c, 1, JointMode::Symmetric);
    EXPECT_NEAR(dist(c.points[2], j), (inLen + outLen) / 2, 1e-12 * inLen);
    EXPECT_NEAR(dist(c.points[4], j), (inLen + outLen) / 2, 1e-12 * inLen);
    EXPECT_LT(dist(c.points[2] + c.points[4], 2.0 * j), 1e-12 * inLen);
    setJointMode(c, 1, JointMode::Corner);
    EXPECT_TRUE(c.jointModes.empty()) << "all corners again: nothing to save";
}

TEST(JointModes, AutoIsCatmullRomOnTheJoints) {
    Curve c = threePatches();
    setJointMode(c, 1, JointMode::Auto);
    const Point g = (c.points[6] - c.points[0]) / 2.0;  // Catmull-Rom gradient from the neighbouring joints
    EXPECT_LT(dist(c.points[2], c.points[3] - g / 3.0), 1e-12);
    EXPECT_LT(dist(c.points[4], c.points[3] + g / 3.0), 1e-12);
    setJointMode(c, 0, JointMode::Auto);  // an end: one-sided difference
    EXPECT_LT(dist(c.points[1], c.points[0] + (c.points[3] - c.points[0]) / 3.0), 1e-12);
    // A neighbour moves: refreshing the auto joints follows it.
    c.points[6] += Point(5, 7, 0);
    refreshAutoJoints(c, 0, 2);
    const Point g2 = (c.points[6] - c.points[0]) / 2.0;
    EXPECT_LT(dist(c.points[4], c.points[3] + g2 / 3.0), 1e-12);
}

TEST(JointModes, DraggingAnAutoHandleMakesTheJointSmooth) {
    Curve c = threePatches();
    setJointMode(c, 1, JointMode::Auto);
    const double inLen = dist(c.points[2], c.points[3]);
    c.points[4] = Point(60, 40, 0);
    EXPECT_TRUE(followHandle(c, 4));
    EXPECT_EQ(jointModeAt(c, 1), JointMode::Smooth);
    EXPECT_LT(sineBetween(c.points[3], c.points[2], c.points[4]), 1e-14);
    EXPECT_NEAR(dist(c.points[2], c.points[3]), inLen, 1e-12 * inLen);
}

// Random handle drags on every interior joint: smooth keeps the two handles collinear and opposed with the opposite
// length unchanged; symmetric keeps them mirrored; corner leaves the opposite handle alone.
TEST(JointModes, InvariantsAfterRandomDrags) {
    std::mt19937 rng(1313);
    std::uniform_real_distribution<double> u(-200, 200);
    for (JointMode m : {JointMode::Corner, JointMode::Smooth, JointMode::Symmetric}) {
        Curve c = threePatches();
        setJointMode(c, 1, m);
        setJointMode(c, 2, m);
        for (int step = 0; step < 500; ++step) {
            const size_t handles[] = {2, 4, 5, 7};
            const size_t h = handles[rng() % 4];
            const size_t other = *oppositeHandle(c, h);
            const size_t joint = jointOfPoint(h);
            const Point j = c.points[3 * joint];
            const Point otherBefore = c.points[other];
            const double otherLen = dist(otherBefore, j);
            c.points[h] = Point(u(rng), u(rng), 0);
            followHandle(c, h);
            EXPECT_EQ(c.points[3 * joint], j);
            if (m == JointMode::Corner) {
                EXPECT_EQ(c.points[other], otherBefore);
            } else if (m == JointMode::Smooth) {
                EXPECT_LT(sineBetween(j, c.points[h], c.points[other]), 1e-12);
                EXPECT_TRUE(opposed(j, c.points[h], c.points[other]));
                EXPECT_NEAR(dist(c.points[other], j), otherLen, 1e-12 * (1 + otherLen));
            } else {
                EXPECT_LT(dist(c.points[h] - j, j - c.points[other]), 1e-12 * (1 + dist(c.points[h], j)));
            }
        }
    }
}

// What measure reports: a smooth joint at least G1, a symmetric one at least C1 (and an auto one, C1 by
// construction), a corner with a kink C0.
TEST(JointModes, MeasureSeesTheModesContinuity) {
    Curve c = threePatches();
    setJointMode(c, 1, JointMode::Smooth);
    setJointMode(c, 2, JointMode::Symmetric);
    const std::vector<JointContinuity> joints = curveJointContinuity(piecedCurve(c));
    ASSERT_EQ(joints.size(), 2u);
    EXPECT_GE(joints[0].geometric, 1);
    EXPECT_EQ(joints[0].parametric, 0) << "unequal handle lengths: G1 only";
    EXPECT_GE(joints[1].parametric, 1);
    setJointMode(c, 1, JointMode::Auto);
    EXPECT_GE(curveJointContinuity(piecedCurve(c))[0].parametric, 1);
    setJointMode(c, 1, JointMode::Corner);  // the handles stay where auto put them: still C1
    Curve kink = threePatches();
    EXPECT_EQ(curveJointContinuity(piecedCurve(kink))[0].geometric, 0);
}

}  // namespace
}  // namespace splinelab
