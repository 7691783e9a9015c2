// The cubic patch in power form and its exact four-point Bezier equivalent.
#include "curves/cubic.hpp"

#include "curves/hermite.hpp"

namespace splinelab {

Point CubicCoeffs::eval(double mu) const { return ((a3 * mu + a2) * mu + a1) * mu + a0; }

Point CubicCoeffs::deriv(double mu) const { return (3.0 * a3 * mu + 2.0 * a2) * mu + a1; }

CubicCoeffs bezierToCubicCoeffs(const std::array<Point, 4>& P) {
    CubicCoeffs c;
    c.a3 = P[3] - 3.0 * P[2] + 3.0 * P[1] - P[0];
    c.a2 = 3.0 * P[2] - 6.0 * P[1] + 3.0 * P[0];
    c.a1 = 3.0 * P[1] - 3.0 * P[0];
    c.a0 = P[0];
    return c;
}

std::array<Point, 4> cubicCoeffsToBezier(const CubicCoeffs& c) {
    const Point p0 = c.a0;
    const Point p1 = hermiteHandle(c.a0, c.a1);  // P1 = P0 + P'(0) / 3
    const Point p2 = c.a0 + 2.0 * c.a1 / 3.0 + c.a2 / 3.0;
    const Point p3 = c.a0 + c.a1 + c.a2 + c.a3;
    return {p0, p1, p2, p3};
}

}  // namespace splinelab
