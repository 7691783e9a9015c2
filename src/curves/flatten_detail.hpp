// What flatten.cpp shares with the reference flatteners (flatten_reference.cpp): the power-basis cubic, 2D and 3D
// vectors, and the flattening density. Not for other callers.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "curves/point.hpp"

namespace splinelab::flatten_detail {

using V2 = glm::dvec2;  // a planar curve's points (the fast path)
using V3 = glm::dvec3;

template <class V>
V fromPoint(const Point& p);
template <>
inline V2 fromPoint<V2>(const Point& p) {
    return V2(p.x, p.y);
}
template <>
inline V3 fromPoint<V3>(const Point& p) {
    return p;
}
inline Point toPoint(const V2& v) { return Point(v.x, v.y, 0.0); }
inline Point toPoint(const V3& v) { return v; }

template <class V>
double distSqToSegment(const V& p, const V& a, const V& b) {
    const V ab = b - a;
    const double len2 = glm::dot(ab, ab);
    V d = p - a;
    if (len2 > 0.0) {
        const double s = std::clamp(glm::dot(d, ab) / len2, 0.0, 1.0);
        d = p - (a + s * ab);
    }
    return glm::dot(d, d);
}

inline bool allFinite(std::span<const Point> ctrl) {
    for (const Point& p : ctrl)
        if (!isFinitePoint(p)) return false;
    return true;
}

inline bool allPlanar(std::span<const Point> ctrl) {
    for (const Point& p : ctrl)
        if (p.z != 0.0) return false;
    return true;
}

template <class V>
struct Cubic {
    V c0, c1, c2, c3;  // B(t) = c0 + c1 t + c2 t^2 + c3 t^3
    V eval(double t) const { return ((c3 * t + c2) * t + c1) * t + c0; }
    V deriv(double t) const { return ((3.0 * t) * c3 + 2.0 * c2) * t + c1; }
    V second(double t) const { return (6.0 * t) * c3 + 2.0 * c2; }
    // The power basis of the Bezier P0..P3 (four points).
    static Cubic fromBezier(std::span<const Point> P) {
        const V p0 = fromPoint<V>(P[0]), p1 = fromPoint<V>(P[1]), p2 = fromPoint<V>(P[2]), p3 = fromPoint<V>(P[3]);
        return {p0, 3.0 * (p1 - p0), 3.0 * (p2 - 2.0 * p1 + p0), p3 - 3.0 * p2 + 3.0 * p1 - p0};
    }
};

// sqrt(|B' x B''| / |B'|) at mu, from the control points d1 of B' and d2 of B'' (empty: B'' = 0): the segments per
// unit parameter of the optimal flattening, times sqrt(8 tol). 0 where B' = 0.
double densityAt(std::span<const Point> d1, std::span<const Point> d2, double mu);

}  // namespace splinelab::flatten_detail
