// A curve's arc length as a function of its parameter, and the inverse.
#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "curves/pieced_curve.hpp"

namespace splinelab {

// Arc length to kArcLengthRelTol of the total. Each piece is integrated by adaptive Gauss-Legendre: a panel's
// 16-point value is compared with the sum of its two halves' 16-point values, and the halves are accepted when
// the two agree to 1e-10 of the halves' value or of the panel's share (by parameter width) of a lower bound on
// the whole length (the chord polygon through the pieces' ends and midpoints). The difference between the two
// estimates overestimates the error of the finer one wherever the speed is smooth (it shrinks by 2^-32 per
// halving there), so the accepted panels sum to the length within about 1e-10 relative; at a cusp (zero speed,
// where |C'| has a kink) the absolute share bounds it. Panels stop halving at a width of 2^-40 of their piece.
inline constexpr double kArcLengthRelTol = 1e-10;
class ArcLength {
public:
    explicit ArcLength(const PiecedCurve& pc);
    explicit ArcLength(const Curve& c) : ArcLength(piecedCurve(c)) {}
    double total() const { return cum_.empty() ? 0.0 : cum_.back(); }
    double at(double t) const;         // arc length from the start of the domain to t (clamped to the domain)
    double paramAt(double s) const;    // the t whose arc length is s (clamped to [0, total]): Newton, bisection-safe
    // The pieces [first, end) of each range changed, not their count nor their parameter intervals (a point moved
    // in a curve of local patches): integrates those again and sums the lengths from the first of them anew.
    // O(pieces changed) of integration plus O(pieces after) additions. The absolute share of the tolerance stays
    // the one the table was made with.
    void refreshPieces(std::span<const std::pair<size_t, size_t>> ranges);
    size_t pieceCount() const { return cum_.size(); }
    double t0() const { return t0_; }
    double t1() const { return t1_; }

private:
    double speed(size_t piece, double t) const;      // |dC/dt| on the selected piece
    double gauss(double a, double b) const;          // 16-point Gauss-Legendre of the speed on [a, b]
    double integrate(double a, double b) const;      // adaptive, on the selected piece
    size_t locate(double t) const;                   // the piece holding t
    void select(size_t i) const;
    PiecedCurve pc_;
    std::vector<double> len_;          // len_[i]: length of piece i
    std::vector<double> cum_;          // cum_[i]: length up to the end of piece i, the sum of len_ in order
    double t0_ = 0, t1_ = 0;
    double rate_ = 0;                  // the absolute tolerance per unit of t
    mutable MeasurePiece cur_;
    mutable std::vector<Point> d1_;  // the selected piece's dC/dt control points (polynomial pieces)
    mutable size_t curIndex_ = static_cast<size_t>(-1);
};
double curveLength(const Curve& c);
// An ArcLength made from a Curve refers to it: the curve must outlive it.


}  // namespace splinelab
