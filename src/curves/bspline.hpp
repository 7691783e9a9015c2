// B-splines and NURBS: knot vectors, the Cox-de Boor basis, de Boor's algorithm with all its levels, Boehm's knot
// insertion, and the exact (homogeneous, for NURBS) Bezier piece of every knot span.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "curves/curve.hpp"

namespace splinelab {

// The clamped uniform default for m control points of degree p: [0 x (p+1), 1, 2, ..., m-p-1, (m-p) x (p+1)].
std::vector<double> clampedUniformKnots(size_t m, int p);
// The knot vector in use: the given one, the clamped uniform default, or for a closed curve the periodic uniform
// u_i = i - p (i = 0 .. m + 2p, basis functions N_0..N_(m+p-1) on P_(i mod m)).
std::vector<double> bsplineKnots(const Curve& c);

// N_i,p(t) by the Cox-de Boor recursion (a term with a zero denominator is 0). Right-continuous: N_i,0 is 1 on
// [u_i, u_(i+1)); callers evaluate the end of a domain as the limit from inside by choosing the span (knotSpan).
double coxDeBoor(std::span<const double> knots, size_t i, int p, double t);

// The first reason a bspline cannot be built (the degree, the count, the knots, the weights), or nullopt. Only
// for c.kind == BSpline; the points' own checks are curveProblem's.
std::optional<CurveIssue> bsplineIssue(const Curve& c);

Domain bsplineDomain(const Curve& c);          // [u_p, u_m]; closed: [0, m]
std::vector<double> bsplineJoints(const Curve& c);  // the distinct knot values in the domain, ascending
// The knot span s (u_s <= t < u_(s+1), non-empty) that holds t, t clamped to the domain; the end of the domain
// belongs to the last non-empty span.
size_t bsplineSpan(const Curve& c, double t);

// Where the curve depends on control point i (i < points.size(), a valid curve): the support of its basis
// function, [u_i, u_(i+p+1)] clipped to the domain (a NURBS too: w_i N_i P_i is the only term with P_i); closed, the
// two periodic basis functions on P_i (N_i and N_(i+m)), so the range wraps round [0, m]. Ascending, disjoint,
// each of positive length; O(1) (the default and periodic knots are not made).
std::vector<Domain> bsplinePointSupport(const Curve& c, size_t i);

// de Boor's algorithm at t: levels[0] are the p + 1 active control points P_(s-p)..P_s (for NURBS projected;
// the scheme runs on the homogeneous points w P, w and each level is shown projected), level r has p + 1 - r
// points, levels[p] = { C(t) }. firstPoint is the index of levels[0][0] in c.points.
struct DeBoorLevels {
    size_t span = 0;
    size_t firstPoint = 0;
    std::vector<std::vector<Point>> levels;
    std::vector<std::vector<double>> weights;  // the homogeneous weight of every level's points (all 1 if non-rational)
};
DeBoorLevels deBoorLevels(const Curve& c, double t);
// The p + 1 basis functions that can be non-zero at t (clamped to the domain): values[j] = N_(s-p+j),p(t) in the
// span s = bsplineSpan(c, t), by the triangular Cox-de Boor scheme (The NURBS Book, algorithm A2.2), which takes the
// end of the domain from inside; they sum to 1. firstPoint is the control point of values[0] (closed: the points
// wrap, index mod m). Weights are not applied (see curveDragWeights for the rational basis).
struct BSplineBasis {
    size_t span = 0;
    size_t firstPoint = 0;
    std::vector<double> values;
};
BSplineBasis bsplineBasis(const Curve& c, double t);
Point bsplineEval(const Curve& c, double t);
Point bsplineDeriv(const Curve& c, double t);  // dC/dt (quotient rule on the homogeneous derivative for NURBS)

// The Bezier pieces: one per non-empty knot span [u_s, u_(s+1)] in the domain, degree p, the points those of
// Boehm's insertion of u_s and u_(s+1) up to multiplicity p, i.e. the blossoms b(u_s^(p-k), u_(s+1)^k); for
// NURBS on the homogeneous points, then projected with their weights. Adjacent pieces share their joint point
// exactly (the value at the joint is computed once, in the span after it; a closed curve's last piece ends on
// the first piece's start).
size_t bsplinePieceCount(const Curve& c);
BezierPiece bsplinePiece(const Curve& c, size_t i);
std::vector<BezierPiece> bsplineBezierPieces(const Curve& c);

// Which knot span holds each Bezier piece: piece i is the i-th non-empty span s in [p, count) (u_s < u_(s+1)), the
// span whose piece depends on control points s - p .. s alone (N_i,p is non-zero only on [u_i, u_(i+p+1)]). Made
// once per knot vector: O(1) for the default and periodic knots and for a curve's own knots with no empty span in
// the domain (piece i is span first + i), else a table of one scan, O(m); then O(1) a piece and O(log m) a span.
// A caller that keeps it while only points move (a drag) pays nothing per frame for it. The curve must be a
// valid bspline, and its degree, point count and knots must not change while the spans are used for it.
class BSplineSpans {
public:
    BSplineSpans() = default;
    explicit BSplineSpans(const Curve& c);
    size_t count() const { return count_; }  // bsplinePieceCount
    size_t span(size_t piece) const { return table_.empty() ? first_ + piece : table_[piece]; }  // piece < count()
    size_t pieceAtOrAfter(size_t s) const;  // the first piece whose span is >= s; count() when none
    bool operator==(const BSplineSpans&) const = default;

private:
    size_t first_ = 0, count_ = 0;
    std::vector<std::uint32_t> table_;  // empty: the spans from first_ on are all non-empty
};

// The Bezier piece of non-empty knot span s in the domain, written into ctrl (and its weights into *weights when
// the curve is rational; cleared otherwise), reusing their capacity: bsplinePiece's points, bit for bit, from
// control points s - p .. s and knots u_(s-p+1) .. u_(s+p) only (its joint with the next piece, computed in the
// next non-empty span, gives the points after s coefficient 0 exactly). O(p^3), no allocation once warm.
void bsplineSpanPiece(const Curve& c, size_t s, std::vector<Point>& ctrl, std::vector<double>* weights);

// Boehm's knot insertion: the same curve (open bsplines) with u in the domain inserted once; knots (and weights,
// for NURBS) are explicit in the result. Refused (nullopt) when u is outside the domain, on a closed curve, or
// when u's multiplicity is already p.
std::optional<Curve> bsplineInsertKnot(const Curve& c, double u);

}  // namespace splinelab
