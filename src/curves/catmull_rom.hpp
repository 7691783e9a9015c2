// Catmull-Rom curves with uniform, centripetal or chordal parameters: segment j is the Barry-Goldman cubic of knots
// j-1..j+2 with knot intervals |P_(k+1) - P_k|^alpha, reparametrised linearly to t in [j, j+1].
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "curves/curve.hpp"

namespace splinelab {

std::optional<CurveIssue> catmullRomIssue(const Curve& c);  // counts and alpha (c.kind == CatmullRom)

size_t catmullRomPieceCount(const Curve& c);  // n - 1 open, n closed
// dC/dt at both ends of segment j (t in [j, j+1]): the Barry-Goldman tangents at t1 and t2,
//   m1 = (P1 - P0) / (t1 - t0) - (P2 - P0) / (t2 - t0) + (P2 - P1) / (t2 - t1),
//   m2 = (P2 - P1) / (t2 - t1) - (P3 - P1) / (t3 - t1) + (P3 - P2) / (t3 - t2),
// times t2 - t1 for the unit segment. Open ends use the phantom knots 2 P_0 - P_1 and 2 P_(n-1) - P_(n-2).
// Coincident knots (a zero interval, alpha > 0) are defined by the limit for alpha < 1: a term over a zero interval
// is 0, and a segment between two equal knots is that point (zero derivatives).
std::array<Point, 2> catmullRomEndDerivatives(const Curve& c, size_t j);
// Segment j in Bezier form: P_j, P_j + D_j / 3, P_(j+1) - D_(j+1) / 3, P_(j+1), with the derivatives above.
std::array<Point, 4> catmullRomPiece(const Curve& c, size_t j);
std::vector<BezierPiece> catmullRomBezierPieces(const Curve& c);

}  // namespace splinelab
