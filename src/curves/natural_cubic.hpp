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
// The locality of the system, the one home of its window. The homogeneous rows e_(i-1) + 4 e_i + e_(i+1) = 0 are
// solved by rho^k with rho = 2 - sqrt 3 (about 0.268), and a maximum principle (each inner row has |e_i| <=
// (|e_(i-1)| + |e_(i+1)|) / 4; a clamped end row e_0 = 0; a natural end row 2 e_0 + e_1 = 0 reflects the decaying
// solution, adding (2 + 1/rho) / (2 + rho) rho^(k + 2i) at row i, k rows from the cut, which keeps the factor below
// 1.9) gives, for rows solved between two cuts lo and hi whose values are off by e_lo and e_hi:
//   |e_i| <= 2 (|e_lo| rho^(i - lo) + |e_hi| rho^(hi - i)).
// Moving knots [a, b] by at most delta changes the right-hand side only at rows a-1 .. b+1, by at most 6 delta;
// every row's diagonal exceeds its other entries by at least 1, so the derivatives change by at most 6 delta, and at
// k rows beyond a-1 .. b+1 by at most 12 delta rho^k (on a closed curve, plus as much from the other way round).
// With W = 40, rho^W < 1.4e-23: 12 rho^W delta < 1.6e-22 delta.
inline constexpr size_t kNaturalCubicWindow = 40;            // W: rows beyond the changed ones that are solved again
inline constexpr double kNaturalCubicFarChange = 3.2e-22;    // 2 x 12 rho^W: a derivative's change beyond the
                                                             // window, per unit of the largest knot move
// One knot's derivative in O(1) for long curves: the system restricted to the 2 W + 1 knots around i with an
// estimate at the cuts. An error e at a cut reaches knot i multiplied by at most 2 rho^W < 3e-23, far below
// rounding; short curves are solved whole.
Point naturalCubicDerivativeAt(const Curve& c, size_t i);

// The rows (knots) a move of knots [first, last] solves again: first - 1 - W .. last + 1 + W, the cuts included,
// clamped to the ends of an open curve; on a closed one they may run below 0 or past n - 1 (indices mod n).
// Every derivative outside (lo, hi) changes by at most kNaturalCubicFarChange times the largest knot move.
struct NaturalCubicRows {
    long lo = 0, hi = -1;  // inclusive
    bool whole = false;    // the window covers the curve: it is solved whole
};
NaturalCubicRows naturalCubicRowsMovedBy(const Curve& c, size_t first, size_t last);

// D, the derivatives of c before knots [first, last] moved (and nothing else), becomes those of c now in
// O(last - first + W): the rows strictly between the cuts of naturalCubicRowsMovedBy solved again from the knots
// as they are, with the cuts' derivatives as they were. Each derivative then differs from a whole solve's by
// at most kNaturalCubicFarChange times the move (bound above; the cut's error reaches the rows inside decayed)
// plus rounding. Many updates do not pile up rounding: each row solved again is computed afresh from the knots, old
// values entering only through the cuts, damped by 2 rho^k; what can add up is kNaturalCubicFarChange times each
// step's move (3e-16 of the curve's size after 10^6 steps that each cross it). D.size() must be c.points.size().
void updateNaturalCubicDerivatives(const Curve& c, size_t first, size_t last, std::vector<Point>& D);

size_t naturalCubicPieceCount(const Curve& c);  // n - 1 open, n closed
// Piece i on t in [i, i+1] in Bezier form: K_i, K_i + D_i / 3, K_(i+1) - D_(i+1) / 3, K_(i+1).
std::array<Point, 4> naturalCubicPiece(const Curve& c, size_t i);
// Piece i from the derivatives D (naturalCubicDerivatives of the curve): what naturalCubicBezierPieces holds.
std::array<Point, 4> naturalCubicPieceFrom(const Curve& c, std::span<const Point> D, size_t i);
// All pieces from one solve of the whole system (O(n)).
std::vector<BezierPiece> naturalCubicBezierPieces(const Curve& c);

}  // namespace splinelab
