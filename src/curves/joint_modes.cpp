// Handle modes of bezier-spline joints: the rules for a joint's handles after an edit.
#include "curves/joint_modes.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "curves/hermite.hpp"

namespace splinelab {

namespace {

size_t jointCount(const Curve& c) { return c.points.size() < 4 ? 0 : (c.points.size() - 1) / 3 + 1; }

Point flat(const Curve& c, Point p) {
    if (c.dim == 2) p.z = 0.0;
    return p;
}

// The unit vector along v, or nullopt when v has no direction (zero, or too small to normalise).
std::optional<Point> direction(const Point& v) {
    const double len = glm::length(v);
    if (!(len > 0) || !std::isfinite(len)) return std::nullopt;
    return v / len;
}

}  // namespace

std::string_view jointModeName(JointMode m) {
    switch (m) {
        case JointMode::Corner: return "corner";
        case JointMode::Smooth: return "smooth";
        case JointMode::Symmetric: return "symmetric";
        case JointMode::Auto: return "auto";
    }
    return "corner";
}

std::optional<JointMode> jointModeFromName(std::string_view name) {
    for (JointMode m : kAllJointModes)
        if (jointModeName(m) == name) return m;
    return std::nullopt;
}

JointMode jointModeForContinuity(int parametric, int geometric) {
    return parametric >= 1 ? JointMode::Symmetric : geometric >= 1 ? JointMode::Smooth : JointMode::Corner;
}

JointMode jointModeAt(const Curve& c, size_t joint) {
    if (c.kind != CurveKind::BezierSpline || joint >= c.jointModes.size()) return JointMode::Corner;
    return c.jointModes[joint];
}

size_t jointOfPoint(size_t index) { return index % 3 == 2 ? index / 3 + 1 : index / 3; }
bool isHandleIndex(size_t index) { return index % 3 != 0; }

std::optional<size_t> oppositeHandle(const Curve& c, size_t index) {
    if (!isHandleIndex(index) || index >= c.points.size()) return std::nullopt;
    const size_t other = index % 3 == 1 ? index - 2 : index + 2;  // 3i + 1 <-> 3i - 1
    if (index % 3 == 1 && index < 2) return std::nullopt;         // joint 0 has no incoming handle
    if (other >= c.points.size()) return std::nullopt;            // the last joint has no outgoing one
    return other;
}

Point oppositeHandleFor(JointMode m, const Point& joint, const Point& moved, const Point& opposite) {
    switch (m) {
        case JointMode::Smooth: {
            const auto dir = direction(joint - moved);
            if (!dir) return opposite;
            return joint + *dir * glm::length(opposite - joint);
        }
        case JointMode::Symmetric: return 2.0 * joint - moved;
        case JointMode::Corner:
        case JointMode::Auto: return opposite;
    }
    return opposite;
}

JointHandles autoHandles(const Curve& c, size_t joint) {
    const size_t k = jointCount(c) - 1;
    // The joints around this one, so that the gradient is the Hermite default's, written once (hermite.hpp).
    std::array<Point, 3> around{};
    size_t n = 0, self = 0;
    if (joint > 0) around[n++] = c.points[3 * (joint - 1)];
    self = n;
    around[n++] = c.points[3 * joint];
    if (joint < k) around[n++] = c.points[3 * (joint + 1)];
    const Point g = centralDifferenceTangent(std::span<const Point>(around.data(), n), self, false);
    const Point& j = c.points[3 * joint];
    return {flat(c, hermiteHandle(j, -g)), flat(c, hermiteHandle(j, g))};
}

void applyJointMode(Curve& c, size_t joint) {
    const size_t joints = jointCount(c);
    if (c.kind != CurveKind::BezierSpline || joint >= joints) return;
    const JointMode m = jointModeAt(c, joint);
    const bool hasIn = joint > 0, hasOut = joint + 1 < joints;
    const Point j = c.points[3 * joint];
    if (m == JointMode::Auto) {
        const JointHandles h = autoHandles(c, joint);
        if (hasIn) c.points[3 * joint - 1] = h.incoming;
        if (hasOut) c.points[3 * joint + 1] = h.outgoing;
        return;
    }
    if (m == JointMode::Corner || !hasIn || !hasOut) return;
    Point& in = c.points[3 * joint - 1];
    Point& out = c.points[3 * joint + 1];
    const double inLen = glm::length(in - j), outLen = glm::length(out - j);
    const auto inDir = direction(j - in), outDir = direction(out - j);  // both point forwards
    std::optional<Point> dir;
    if (inDir && outDir) dir = direction(*inDir + *outDir);
    if (!dir) dir = outDir ? outDir : inDir;  // one handle on the joint, or the two exactly opposed: keep one
    if (!dir) return;                          // both on the joint: nothing to align
    const double a = m == JointMode::Symmetric ? (inLen + outLen) / 2 : inLen;
    const double b = m == JointMode::Symmetric ? (inLen + outLen) / 2 : outLen;
    in = flat(c, j - *dir * a);
    out = flat(c, j + *dir * b);
}

void setJointMode(Curve& c, size_t joint, JointMode m) {
    const size_t joints = jointCount(c);
    if (c.kind != CurveKind::BezierSpline || joint >= joints) return;
    if (c.jointModes.empty()) c.jointModes.assign(joints, JointMode::Corner);
    c.jointModes[joint] = m;
    applyJointMode(c, joint);
    if (std::all_of(c.jointModes.begin(), c.jointModes.end(), [](JointMode x) { return x == JointMode::Corner; }))
        c.jointModes.clear();
}

bool followHandle(Curve& c, size_t index) {
    if (c.kind != CurveKind::BezierSpline || !isHandleIndex(index) || index >= c.points.size()) return false;
    const size_t joint = jointOfPoint(index);
    bool changed = false;
    if (jointModeAt(c, joint) == JointMode::Auto) {
        c.jointModes[joint] = JointMode::Smooth;
        changed = true;
    }
    if (const auto other = oppositeHandle(c, index))
        c.points[*other] = flat(c, oppositeHandleFor(jointModeAt(c, joint), c.points[3 * joint], c.points[index], c.points[*other]));
    return changed;
}

void refreshAutoJoints(Curve& c, size_t firstJoint, size_t lastJoint) {
    const size_t joints = jointCount(c);
    if (c.kind != CurveKind::BezierSpline || c.jointModes.empty() || joints == 0) return;
    lastJoint = std::min(lastJoint, joints - 1);
    for (size_t i = firstJoint; i <= lastJoint; ++i)
        if (c.jointModes[i] == JointMode::Auto) applyJointMode(c, i);
}

void moveChainPoint(Curve& c, size_t index, const Point& position) {
    if (c.kind != CurveKind::BezierSpline || index >= c.points.size()) return;
    const Point delta = flat(c, position) - c.points[index];
    c.points[index] += delta;
    if (isHandleIndex(index)) {
        followHandle(c, index);
        return;
    }
    const size_t joint = index / 3;
    if (joint > 0) c.points[index - 1] += delta;
    if (index + 1 < c.points.size()) c.points[index + 1] += delta;
    refreshAutoJoints(c, joint > 0 ? joint - 1 : 0, joint + 1);
}

}  // namespace splinelab
