// Scalar polynomials in Bernstein form on [0, 1]: products, derivatives, evaluation and every real root, for
// the measurements (extrema, inflections) that need the zeros of a curve's derivatives.
#pragma once

#include <span>
#include <vector>

namespace splinelab {

// Coefficients c_0..c_n of sum c_i C(n,i) mu^i (1-mu)^(n-i).
using BernsteinPoly = std::vector<double>;

double bernsteinValue(std::span<const double> c, double mu);             // de Casteljau; 0 for no coefficients
BernsteinPoly bernsteinDerivative(std::span<const double> c);            // n (c_{i+1} - c_i); {0} for a constant
BernsteinPoly bernsteinProduct(std::span<const double> a, std::span<const double> b);  // degree m + n
BernsteinPoly bernsteinElevateTo(BernsteinPoly c, size_t degree);       // the same polynomial, higher degree
// a - b, after raising the lower degree to the higher.
BernsteinPoly bernsteinDifference(std::span<const double> a, std::span<const double> b);

// Every root in [0, 1], ascending, each simple or odd-multiplicity root once (even-multiplicity roots may be
// reported or not: they are where the sign does not change). Degree <= 2 in closed form (the stable quadratic
// formula, polished by Newton); higher degrees by de Casteljau subdivision at 1/2 until the coefficients have
// one sign change (Descartes' rule of signs for the Bernstein basis: then exactly one root), then bisection.
// Intervals narrower than 2^-46 that still have several sign changes (a cluster of roots) give their midpoint.
// The zero polynomial has no roots.
std::vector<double> bernsteinRoots(std::span<const double> c);

}  // namespace splinelab
