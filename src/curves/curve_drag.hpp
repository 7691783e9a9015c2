// Dragging the curve itself: the least change of the control points (minimum norm) that puts the curve's point at a
// parameter t onto a target, for the kinds whose points are not on the curve (bezier, bezier-spline, bspline).
#pragma once

#include <cstddef>
#include <vector>

#include "curves/curve.hpp"
#include "curves/point.hpp"

namespace splinelab {

// The control points that a drag at t moves and their shares of the curve's point there: C(t) = sum w_i P_i + the
// part that stays. bezier: every point, w_i = B_i,n(t); bezier-spline: the two inner handles of the patch holding t,
// w = B_1,3(mu), B_2,3(mu) (the joints stay: a drag reshapes the patch between them); bspline: the p + 1 active
// points, w_i = N_i,p(t) w_i / sum_j N_j,p(t) w_j (the rational basis; N_i,p without weights), closed: a point that
// appears twice in the wrapped span gets the sum. Empty for the interpolating kinds. The curve must be valid.
struct ControlWeight {
    size_t index = 0;
    double weight = 0;
};
std::vector<ControlWeight> curveDragWeights(const Curve& c, double t);

// The minimum-norm change of those points that moves C(t) by d: dP_i = d w_i / sum_j w_j^2 (of every change with
// sum w_i dP_i = d, the one of least sum |dP_i|^2; its norm is |d| / sqrt(sum w_j^2)). 2D curves: d.z is ignored.
// Empty when sum w_j^2 is zero (a bezier-spline at a joint: no inner handle moves the curve there).
struct PointMove {
    size_t index = 0;
    Point position{0.0};  // the point's new position, points[index] + dP
};
std::vector<PointMove> minimumNormDrag(const Curve& c, double t, const Point& d);

// The drag applied: the points moved so that C(t) is at target; for a bezier-spline the moved handles then rule
// their joints (followHandle: an opposite handle follows a smooth or symmetric joint, an auto joint becomes smooth;
// the opposite handles belong to the neighbouring patches, so C(t) stays on the target). False, and c unchanged,
// when the point at t cannot be moved (see minimumNormDrag).
bool dragCurveTo(Curve& c, double t, const Point& target);

}  // namespace splinelab
