// The kind controls' choices for a curve, without Dear ImGui: the kinds grouped as the sidebar lists them, the
// conversion target a curve is offered first, and for a target the two conversions with whether each can be done
// and, when keeping the shape cannot, the reason convertKeepingShape gives.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "curves/curve.hpp"

namespace splinelab {

// The kinds in two groups, as the kind combos list them: interpolating ones pass through their points.
struct KindGroup {
    std::string_view name;  // "interpolating", "approximating"
    std::span<const CurveKind> kinds;
};
std::span<const KindGroup> kindGroups();  // every kind exactly once

// The kind a curve is offered to become first: its counterpart in the other group (bezier <-> polynomial,
// bezier-spline <-> hermite, bspline <-> natural-cubic, the lecture's interpolating ones -> bezier, catmull-rom ->
// bezier-spline, exactly as a hermite).
CurveKind counterpartKind(CurveKind k);

// One of the two conversions of curve c to target.
struct ConversionOffer {
    bool possible = false;
    std::string reason;   // why not (keep the shape: convertKeepingShape's reason; keep the points: the problem)
};
struct KindChoice {
    CurveKind current = CurveKind::Bezier, target = CurveKind::Bezier;
    ConversionOffer keepShape;   // the same curve as the target kind, exactly
    ConversionOffer keepPoints;  // the same points read as the target kind
};
// Both conversions of c to target; target == c.kind offers neither (nothing to convert).
KindChoice kindChoice(const Curve& c, CurveKind target);

}  // namespace splinelab
