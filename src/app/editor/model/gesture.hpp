// A gesture in progress on the canvas: one value, a std::variant of the four (and the gestures still to come).
// Each alternative keeps what its gesture needs to step from where it started (no drift) and to be put back; what
// each does on begin, step, commit and cancel is in src/app/editor/tools (one file per gesture).
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>

#include "curves/curve.hpp"
#include "scene/point_ref.hpp"
#include "scene/selection.hpp"

namespace splinelab {

// A drag in progress: the points it moves and where they started, so that every step moves them from
// their original positions (no drift) and the whole drag becomes one undo step.
struct PointDrag {
    glm::dvec2 startPixel{0, 0};
    PointRef primary;                  // the point under the mouse: it is the one that snaps
    struct Moved {
        PointRef ref;
        Point start;                   // world position at the start (handle: handle position)
        std::optional<Point> startTangent;  // handles: the explicit gradient before, if there was one
    };
    std::vector<Moved> moved;
    // Bezier-spline points that move by the joint rules, not by the selection (joint_modes.hpp): the handles a
    // dragged joint carries, the opposite handle of a dragged one, the handles of auto joints beside a dragged joint.
    std::vector<Moved> followers;
    std::vector<std::pair<int, Curve>> curvesBefore;  // curves whose change is not a point edit (a default
                                                      // gradient made explicit, an auto joint made smooth), as they were
    bool changed = false;
};

// A drag of the curve itself (curve_drag.hpp), grabbed at parameter t away from its points: each step moves the
// control points from where they were at the press by the least change that puts the curve's point at t under the
// cursor. The whole drag is one undo step; Escape puts everything back.
struct CurveDrag {
    int curve = -1;
    double t = 0;
    glm::dvec2 startPixel{0, 0};
    Point grabbed{0.0};           // the curve's point at t when pressed
    Curve before;                 // the curve as it was
    std::vector<size_t> touched;  // the points a step may move (restored before each step)
    bool changed = false;
};

// Alt+drag on a bspline's control point: the vertical distance dragged scales its weight exponentially (up heavier,
// by e every kWeightDragPixelsPerE pixels), so a weight stays positive and a drag back returns it exactly. The curve
// gains weights (all 1) at the press; the whole drag is one undo step, Escape puts the curve back.
struct WeightDrag {
    int curve = -1;
    int index = -1;
    glm::dvec2 startPixel{0, 0};
    Curve before;         // the curve as it was
    double startWeight = 1;
    bool changed = false;
};
inline constexpr double kWeightDragPixelsPerE = 120;
// Weights a drag cannot pass (a weight of 1e-6 next to 1 already makes the point's pull vanish).
inline constexpr double kMinDraggedWeight = 1e-6, kMaxDraggedWeight = 1e6;

// A rubber band dragged from empty canvas: the points inside it are selected as it moves (added to those
// selected before with Shift). Escape gives the selection back as it was before the press.
struct BoxSelect {
    glm::dvec2 startPixel{0, 0}, currentPixel{0, 0};
    std::vector<PointRef> base;      // kept while the band moves: the selection before (Shift), else nothing
    Selection beforePress;           // what Escape restores
};

// A box smaller than this (pixels, both sides) is a click, not a box.
inline constexpr double kBoxSelectMinPx = 3;

// No gesture: the pointer only hovers.
struct NoGesture {};

using Gesture = std::variant<NoGesture, PointDrag, CurveDrag, WeightDrag, BoxSelect>;

}  // namespace splinelab
