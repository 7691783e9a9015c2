// Interpolating curves of the lecture: the parametric quadratic through three points, the non-parametric
// parabola y = a2 x^2 + a1 x + a0, and the interpolating polynomial through n+1 knots at mu = i/n.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "curves/point.hpp"

namespace splinelab {

// P(mu) = a2 mu^2 + a1 mu + a0 with P(0) = P0, P(1/2) = P1, P(1) = P2.
struct QuadraticCoeffs {
    Point a0, a1, a2;
    Point eval(double mu) const;
};
QuadraticCoeffs quadraticThrough(const Point& p0, const Point& p1, const Point& p2);
std::array<Point, 3> quadraticToBezier(const Point& p0, const Point& p1, const Point& p2);  // exact
std::array<Point, 3> bezierToQuadratic(const std::array<Point, 3>& B);  // the knots at mu = 0, 1/2, 1

// y = a2 x^2 + a1 x + a0 through three points of distinct x (only x and y are read).
struct ParabolaCoeffs {
    double a0, a1, a2;
    double eval(double x) const;
    double deriv(double x) const;
};
std::optional<ParabolaCoeffs> parabolaThrough(const Point& p0, const Point& p1, const Point& p2);  // nullopt: x not distinct
// The parabola's arc over [xa, xb] as a quadratic Bezier whose x is linear in mu (exact).
std::array<Point, 3> parabolaToBezier(const ParabolaCoeffs& c, double xa, double xb);

// The interpolating polynomial of degree n through knots[i] at mu = i/n, in barycentric form.
Point polynomialEval(std::span<const Point> knots, double mu);
Point polynomialDeriv(std::span<const Point> knots, double mu);
// The n + 1 Lagrange basis polynomials of the nodes i/n at mu, L_i(mu) = prod_(j != i) (mu - j/n) / (i/n - j/n), so
// that the polynomial is sum L_i(mu) knots[i]: the same barycentric form as polynomialEval (in extended precision),
// exactly the unit vector e_i at node i/n; they sum to 1. n >= 0.
std::vector<double> lagrangeBasis(int n, double mu);
// The same polynomial's Bezier control points (exact in exact arithmetic; conditioning worsens with degree).
std::vector<Point> polynomialToBezier(std::span<const Point> knots);
std::vector<Point> bezierToPolynomialKnots(std::span<const Point> ctrl);  // the curve at mu = i/n

}  // namespace splinelab
