// Handle modes of bezier-spline joints: what each mode means for a joint's two handles, as pure functions that the
// editor calls when a joint, a handle or a mode changes. Joint i is points[3i]; its incoming handle points[3i - 1]
// (i > 0), its outgoing one points[3i + 1] (i < k). A mode is an editing rule, not a constraint of the curve: a
// document may name a mode its handles do not (yet) obey, and the rule is applied when the joint is next edited.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

#include "curves/curve.hpp"
#include "curves/point.hpp"

namespace splinelab {

inline constexpr JointMode kAllJointModes[] = {JointMode::Corner, JointMode::Smooth, JointMode::Symmetric,
                                               JointMode::Auto};
std::string_view jointModeName(JointMode m);  // "corner", "smooth", "symmetric", "auto"
std::optional<JointMode> jointModeFromName(std::string_view name);

// The mode that keeps a joint's measured continuity (measure's classes) when it is next edited: C1 symmetric, G1
// smooth, otherwise corner. A chain converted from a smoother kind and a patch split by a double-click get theirs
// by it.
JointMode jointModeForContinuity(int parametric, int geometric);
// Joint i's mode: corner when the curve has none (jointModes empty) or is not a bezier-spline.
JointMode jointModeAt(const Curve& c, size_t joint);
// The joint a point of a bezier-spline belongs to: index / 3 for a joint and its outgoing handle, index / 3 + 1 for
// an incoming handle.
size_t jointOfPoint(size_t index);
bool isHandleIndex(size_t index);  // index % 3 != 0: a handle, not a joint
// The other handle of the joint that handle `index` belongs to, or nullopt at an end joint (it has only one).
std::optional<size_t> oppositeHandle(const Curve& c, size_t index);

// Where the opposite handle goes when one handle of a joint moved to `moved` under mode m: smooth: on the line from
// `moved` through the joint, on the other side, its length |opposite - joint| kept; symmetric: the mirror image
// 2 joint - moved; corner and auto: where it is. A moved handle on the joint itself gives no direction: the
// opposite stays.
Point oppositeHandleFor(JointMode m, const Point& joint, const Point& moved, const Point& opposite);

// The auto rule (Catmull-Rom on the joints, t spaced by 1 per patch): gradient g = (J[i+1] - J[i-1]) / 2 inside,
// one-sided J[1] - J[0], J[k] - J[k-1] at the ends (centralDifferenceTangent of the joints), handles J[i] -+ g / 3,
// so that an auto joint is C1 in t. `incoming` is meaningless at joint 0, `outgoing` at joint k.
struct JointHandles {
    Point incoming{0.0}, outgoing{0.0};
};
JointHandles autoHandles(const Curve& c, size_t joint);

// Makes joint i's handles obey its mode (c.jointModes[i], corner when empty), as when the mode is chosen: corner:
// nothing; smooth: both handles turn onto one line through the joint, along the mean of the outgoing direction and
// the reversed incoming one, each keeping its length; symmetric: that line too, both of their mean length; auto:
// autoHandles. An end joint has nothing to align (auto still sets its one handle). Only points[3i -+ 1] change.
void applyJointMode(Curve& c, size_t joint);
// Sets joint i's mode and applies it (jointModes allocated on first use, emptied again when every joint is a corner).
void setJointMode(Curve& c, size_t joint, JointMode m);

// The user moved handle `index` (already in place): an auto joint becomes smooth (the user has taken its handles
// over), and the opposite handle follows the joint's mode (oppositeHandleFor). Returns whether the mode changed.
bool followHandle(Curve& c, size_t index);
// Sets the handles of every auto joint in [firstJoint, lastJoint] (clamped to the joints) from its neighbours:
// after joints moved, the auto joints beside them follow.
void refreshAutoJoints(Curve& c, size_t firstJoint, size_t lastJoint);
// Moves point `index` of a bezier-spline to `position` (2D: z = 0) by the rules above: a joint carries its two
// handles (and the auto joints beside it follow), a handle rules its joint's other one (followHandle).
void moveChainPoint(Curve& c, size_t index, const Point& position);

}  // namespace splinelab
