// The cubic patch P(mu) = a3 mu^3 + a2 mu^2 + a1 mu + a0 and its exact equivalence with a four-point Bezier.
#pragma once

#include <array>

#include "curves/point.hpp"

namespace splinelab {

struct CubicCoeffs {
    Point a0, a1, a2, a3;
    Point eval(double mu) const;   // Horner's rule
    Point deriv(double mu) const;  // 3 a3 mu^2 + 2 a2 mu + a1
};

// The lecture's equivalence: a3 = P3 - 3P2 + 3P1 - P0, a2 = 3P2 - 6P1 + 3P0, a1 = 3P1 - 3P0, a0 = P0.
CubicCoeffs bezierToCubicCoeffs(const std::array<Point, 4>& P);
std::array<Point, 4> cubicCoeffsToBezier(const CubicCoeffs& c);  // the inverse

}  // namespace splinelab
