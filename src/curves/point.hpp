// The point type of all curve mathematics: a double-precision 3-vector; 2D curves keep z = 0.
#pragma once

#include <cmath>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace splinelab {

using Point = glm::dvec3;

inline bool isFinitePoint(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// An axis-aligned rectangle in world units (x, y), y up: min is below and left of max.
struct Box2 {
    glm::dvec2 min{0, 0};
    glm::dvec2 max{0, 0};
    bool operator==(const Box2&) const = default;
};

}  // namespace splinelab
