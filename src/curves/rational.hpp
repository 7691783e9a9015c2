// Rational Bezier curves (the pieces of NURBS): evaluation by de Casteljau on homogeneous points, and flattening
// within a proven bound.
#pragma once

#include <span>
#include <vector>

#include "curves/flatten.hpp"
#include "curves/point.hpp"

namespace splinelab {

// P(mu) = sum B_i(mu) w_i P_i / sum B_i(mu) w_i, by de Casteljau on (w P, w); w.size() == P.size(), all w > 0.
Point rationalBezierEval(std::span<const Point> P, std::span<const double> w, double mu);

// Appends the flattening of a rational Bezier with positive weights whose mu in [0,1] maps to t in [t0,t1], with
// flattenBezier's contract (every point of the curve within tol of the segment that stands for it; first vertex
// only when appendFirst; at most 2^20 segments). The bound: with positive weights each point of the curve is a
// convex combination of the control points (the weights B_i w_i / sum B_j w_j are >= 0 and sum to 1), so the curve
// lies in their convex hull; the distance to the chord segment is a convex function, so over the hull it is at
// most its largest value at a control point. A sub-piece (homogeneous de Casteljau halves, exact) is accepted when
// every control point is within tol of its chord, and halved otherwise.
void flattenRationalBezier(std::span<const Point> P, std::span<const double> w, double tol, double t0, double t1,
                           std::vector<FlatVertex>& out, bool appendFirst = true);

}  // namespace splinelab
