// Cubic Hermite patches in the lecture's matrix form, central-difference gradients, and the exact
// conversion between Hermite splines and chains of cubic Bezier patches.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "curves/cubic.hpp"

namespace splinelab {

using Mat4 = std::array<std::array<double, 4>, 4>;

// (P_i, P'_i, P_i+1, P'_i+1)^T = H (a0, a1, a2, a3)^T.
Mat4 hermiteMatrix();
// (a0, a1, a2, a3)^T = H^-1 (P_i, P'_i, P_i+1, P'_i+1)^T. Third row (-3, -2, 3, -1): the lecture misprints it.
Mat4 hermiteInverseMatrix();
Mat4 multiply(const Mat4& A, const Mat4& B);

CubicCoeffs hermitePatchCoeffs(const Point& p0, const Point& t0, const Point& p1, const Point& t1);
// The four Hermite basis functions at mu, the weights of (P_i, P'_i, P_i+1, P'_i+1) in P(mu): the row
// (1, mu, mu^2, mu^3) H^-1, i.e. 2mu^3 - 3mu^2 + 1, mu^3 - 2mu^2 + mu, -2mu^3 + 3mu^2, mu^3 - mu^2. The first and
// third sum to 1 (a partition of unity of the points); the gradients' two vanish at both ends.
std::array<double, 4> hermiteBasis(double mu);

// The handle rule, the one place it is written: a knot with gradient g has its outgoing handle at knot + g / 3
// (the inner Bezier control point of the cubic patch leaving it, since B'(0) = 3 (P1 - P0)); its incoming handle
// is hermiteHandle(knot, -g) = knot - g / 3.
inline Point hermiteHandle(const Point& knot, const Point& gradient) { return knot + gradient / 3.0; }
// The inverse: the gradient that puts the outgoing handle at `handle`, 3 (handle - knot) (the incoming one at
// `handle`: its negation).
inline Point gradientFromHandle(const Point& knot, const Point& handle) { return 3.0 * (handle - knot); }
// The chain control-point rule: the Hermite patch from p0 (gradient g0) to p1 (gradient g1) as a cubic Bezier,
// {p0, p0 + g0 / 3, p1 - g1 / 3, p1}, exactly.
inline std::array<Point, 4> hermitePatchControls(const Point& p0, const Point& g0, const Point& p1, const Point& g1) {
    return {p0, hermiteHandle(p0, g0), hermiteHandle(p1, -g1), p1};
}

// Number of patches of a Hermite spline of n knots: n-1 open, n closed (n >= 2).
int hermitePatchCount(int knotCount, bool closed);

// Default gradients: (P[i+1] - P[i-1]) / 2 inside; open ends one-sided P[1]-P[0] and P[n]-P[n-1];
// closed curves wrap around.
std::vector<Point> centralDifferenceTangents(std::span<const Point> knots, bool closed);
Point centralDifferenceTangent(std::span<const Point> knots, size_t i, bool closed);  // knot i's alone, in O(1)

// Gradients per knot: the given one where set, the central difference otherwise.
// given is empty (all default) or has one entry per knot.
std::vector<Point> resolveTangents(std::span<const Point> knots, std::span<const std::optional<Point>> given,
                                   bool closed);

// Exact Bezier form: 3k+1 points for k patches, P1 = P[i] + P'[i]/3, P2 = P[i+1] - P'[i+1]/3.
// A closed spline's chain ends on its first knot.
std::vector<Point> hermiteToBezierChain(std::span<const Point> knots, std::span<const Point> tangents, bool closed);

struct HermiteForm {
    std::vector<Point> knots;
    std::vector<Point> tangents;
    bool closed = false;
};
// The inverse: exact when the chain is C1 at every joint (incoming and outgoing handles agree to relTol);
// nullopt otherwise. A chain whose last point equals its first (and is C1 there) becomes closed.
std::optional<HermiteForm> bezierChainToHermite(std::span<const Point> chain, double relTol = 1e-9);

}  // namespace splinelab
