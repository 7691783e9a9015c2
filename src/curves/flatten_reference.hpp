// Flattenings to measure ours against, for tests and benchmarks only (the splinelab_curves_reference library, not
// shipped): Wang's uniform flattening, the optimum segment count, and the deviation measured by dense evaluation.
#pragma once

#include <span>
#include <vector>

#include "curves/flatten.hpp"

namespace splinelab {

// The same contract with n = wangSegmentCount(ctrl, tol) segments at evenly spaced parameters (keeps tol, 2x the
// segments of flattenBezier on typical cubics): the baseline for benchmarks.
void flattenBezierUniformWang(std::span<const Point> ctrl, double tol, double t0, double t1,
                              std::vector<FlatVertex>& out, bool appendFirst = true);

// The optimum segment count that any flattening within tol approaches: the integral of sqrt(|curvature| / (8 tol))
// ds over the curve, by composite 5-point Gauss-Legendre on `panels` panels (for tests and benchmarks).
double flatteningOptimumSegments(std::span<const Point> ctrl, double tol, int panels = 512);

// Uniform flattening with the segment count of Wang's formula: n = ceil(sqrt(d (d-1) M / (8 tol)))
// where M is the largest second difference; a baseline for benchmarks.
int wangSegmentCount(std::span<const Point> ctrl, double tol);

// The largest distance from the Bezier to the polyline, measured by dense evaluation (for tests and benchmarks).
double flatteningDeviation(std::span<const Point> ctrl, std::span<const FlatVertex> poly, double t0, double t1,
                           int samplesPerSegment = 64);

}  // namespace splinelab
