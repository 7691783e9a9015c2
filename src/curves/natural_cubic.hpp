// The natural cubic spline: the C2 piecewise cubic through n knots at t = 0, 1, ..., n-1 with zero second
// derivative at both ends (or a given first derivative there), or the periodic C2 spline when closed.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "curves/curve.hpp"

namespace splinelab {

std::optional<CurveIssue> naturalCubicIssue(const Curve& c);  // counts and end tangents (c.kind == NaturalCubic)

// The first derivatives D_i at the knots: the solution of the tridiagonal system of C2 continuity at unit spacing,
//   D_(i-1) + 4 D_i + D_(i+1) = 3 (K_(i+1) - K_(i-1))   at every inner knot (every knot, indices mod n, closed),
//   2 D_0 + D_1 = 3 (K_1 - K_0),  D_(n-2) + 2 D_(n-1) = 3 (K_(n-1) - K_(n-2))   (natural ends: P'' = 0),
// a row D_0 = T_0 or D_(n-1) = T_1 where an end tangent is given. Thomas' algorithm (the matrix is strictly
// diagonally dominant in the inner rows, so no pivoting is needed); closed: cyclic, by Sherman-Morrison.
std::vector<Point> naturalCubicDerivatives(std::span<const Point> knots, const std::array<std::optional<Point>, 2>& ends,
                                           bool closed);
// One knot's derivative in O(1) for long curves: the system restricted to the 2 W + 1 knots around i (W = 40)
// with an estimate at the cuts. An error e at a cut reaches knot i multiplied by at most (2 - sqrt 3)^W < 1e-22
// (the decay of the inverse of the [1 4 1] matrix), far below rounding; short curves are solved whole.
Point naturalCubicDerivativeAt(const Curve& c, size_t i);

size_t naturalCubicPieceCount(const Curve& c);  // n - 1 open, n closed
// Piece i on t in [i, i+1] in Bezier form: K_i, K_i + D_i / 3, K_(i+1) - D_(i+1) / 3, K_(i+1).
std::array<Point, 4> naturalCubicPiece(const Curve& c, size_t i);
// Piece i from the derivatives D (naturalCubicDerivatives of the curve): what naturalCubicBezierPieces holds.
std::array<Point, 4> naturalCubicPieceFrom(const Curve& c, std::span<const Point> D, size_t i);
// All pieces from one solve of the whole system (O(n)).
std::vector<BezierPiece> naturalCubicBezierPieces(const Curve& c);

}  // namespace splinelab
