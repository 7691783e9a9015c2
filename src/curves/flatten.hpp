// Flattening: polylines whose vertices lie on the curve and carry their parameter.
#pragma once

#include <span>
#include <vector>

#include "curves/point.hpp"

namespace splinelab {

struct FlatVertex {
    Point p;   // a point on the curve
    double t;  // its parameter in the curve's domain
};

inline constexpr double kDefaultPixelTolerance = 0.25;  // px: invisible with anti-aliased drawing

// Appends the flattening of a Bezier (any degree) whose parameter mu in [0,1] maps to t in [t0,t1]:
// every point of the curve lies within tol of the polyline segment that stands for it. The first
// vertex is appended only when appendFirst (so that pieces chain without repeating joints).
// Near-optimal: vertices placed by the integral of sqrt(|curvature| / (8 tol)) ds (Levien's parabola integral on
// the osculating parabolas of a cubic), each segment then proven from the sub-curve's control points and split where
// the proof fails. Parameters strictly increase; vertices are evaluated on the curve, the ends exactly.
// Bounds: at most 2^20 segments per call (beyond it, e.g. tol < 1e-12 of the curve's size, the tolerance is not
// kept); tol <= 0 or NaN means "as fine as that cap allows"; a curve with a non-finite point gets its chord.
void flattenBezier(std::span<const Point> ctrl, double tol, double t0, double t1, std::vector<FlatVertex>& out,
                   bool appendFirst = true);

}  // namespace splinelab
