// A per-axis affine map, the kind that takes world coordinates to pixels.
#pragma once

#include "curves/point.hpp"

namespace splinelab {

// p -> p * scale + offset (world to pixels is one: scale (s, -s, 1)). Bezier curves commute with affine maps, so
// flattening the mapped control points flattens the mapped curve.
struct AxisMap {
    Point scale{1.0, 1.0, 1.0};
    Point offset{0.0, 0.0, 0.0};
    Point apply(const Point& p) const { return p * scale + offset; }
};

}  // namespace splinelab
