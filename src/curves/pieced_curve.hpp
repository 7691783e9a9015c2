// A curve as the measurements see it: its exact (polynomial or rational) Bezier pieces, one at a time, and each
// piece's point and first two derivatives with respect to the curve's parameter t.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "curves/curve.hpp"
#include "curves/point.hpp"

namespace splinelab {

// One polynomial or rational Bezier piece: mu in [0, 1] maps linearly onto t in [t0, t1]. With weights (one per
// control point, all positive) the piece is rational: sum B_i w_i P_i / sum B_i w_i.
struct MeasurePiece {
    std::vector<Point> ctrl;
    std::vector<double> weights;  // empty: polynomial
    double t0 = 0, t1 = 1;
};

// A curve as the measurements see it: its pieces in order, read one at a time (a million-patch chain needs no
// vector of pieces), whether piece boundaries are joints (a spline's patches) or only where a single polynomial
// was cut (a quadratic at its middle knot), and whether the end joins the start.
struct PiecedCurve {
    int dim = 2;
    size_t count = 0;
    std::function<void(size_t, MeasurePiece&)> piece;  // fills piece i (i < count)
    bool jointed = false;
    bool closed = false;
    // When set, the curve's own evaluation (e.g. a high-degree polynomial's barycentric form, whose Bezier form has
    // lost digits): points reported and the speed integrated come from these, roots are located on the pieces.
    std::function<Point(double)> evalOverride, derivOverride;
};
PiecedCurve piecedCurve(const Curve& c);                  // an invalid curve has no pieces
PiecedCurve piecedCurve(std::vector<MeasurePiece> pieces, int dim, bool jointed = true, bool closed = false);

// A PiecedCurve made from a Curve refers to it: the curve must outlive it.

struct Jet {
    Point p, d1, d2;  // C(t), dC/dt, d2C/dt2
};
Jet pieceJet(const MeasurePiece& piece, double mu);        // the ends exactly; rational pieces by the quotient rule
double muOf(const MeasurePiece& piece, double t);          // clamped to [0, 1]
double tOf(const MeasurePiece& piece, double mu);          // t1 exactly at mu = 1
// The piece holding t: the first whose end is at or past t (a joint belongs to the piece it ends), by bisection.
size_t pieceHolding(const PiecedCurve& pc, double t);     // pc.count >= 1
Point curvePointAt(const PiecedCurve& pc, double t);       // the point at t (the override if any)

}  // namespace splinelab
