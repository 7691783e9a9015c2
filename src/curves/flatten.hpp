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
void flattenBezier(std::span<const Point> ctrl, double tol, double t0, double t1, std::vector<FlatVertex>& out,
                   bool appendFirst = true);

// Uniform flattening with the segment count of Wang's formula: n = ceil(sqrt(d (d-1) M / (8 tol)))
// where M is the largest second difference; a baseline for benchmarks.
int wangSegmentCount(std::span<const Point> ctrl, double tol);

// The largest distance from the Bezier to the polyline, measured by dense evaluation (for tests and benchmarks).
double flatteningDeviation(std::span<const Point> ctrl, std::span<const FlatVertex> poly, double t0, double t1,
                           int samplesPerSegment = 64);

}  // namespace splinelab
