// Bezier curves of any degree: de Casteljau evaluation and construction, Bernstein weights,
// derivative, exact splitting and sub-segments, degree elevation, the cubic fit to a run of patches.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "curves/point.hpp"

namespace splinelab {

double binomial(int n, int k);                                  // C(n, k) as a double; 0 outside 0..n
double bernsteinWeight(int n, int i, double mu);                // C(n,i) mu^i (1-mu)^(n-i)
std::vector<double> bernsteinWeights(int n, double mu);         // all n+1 weights at mu; they sum to 1

Point bezierEval(std::span<const Point> P, double mu);          // de Casteljau; P.size() >= 1
Point bernsteinBlend(std::span<const Point> P, double mu);      // sum P_i C(N,i) mu^i (1-mu)^(N-i), direct
// Every level of de Casteljau's construction at mu: levels[0] = P, levels[k] has n+1-k points,
// levels[n] = { P(mu) }.
std::vector<std::vector<Point>> deCasteljauLevels(std::span<const Point> P, double mu);

std::vector<Point> bezierDerivative(std::span<const Point> P);  // n (P[i+1] - P[i]): degree n-1; {0} for one point
Point bezierDeriv(std::span<const Point> P, double mu);         // dP/dmu at mu

struct BezierHalves {
    std::vector<Point> left;   // the curve on [0, mu], reparametrised to [0, 1]
    std::vector<Point> right;  // the curve on [mu, 1], reparametrised to [0, 1]
};
BezierHalves bezierSplit(std::span<const Point> P, double mu);  // exact (de Casteljau), left.back() == right.front()
std::vector<Point> bezierSubsegment(std::span<const Point> P, double a, double b);  // the curve on [a, b] as a Bezier
std::vector<Point> bezierElevate(std::span<const Point> P);     // same curve, one degree higher

// The cubic through a bezier-spline run's two ends (3m + 1 points, m >= 1 patches) that fits the run best, its
// handles along the run's end handles (the neighbouring patches keep their tangents there): least squares in the
// two handle lengths over 16 points per patch (mu = (i + 1/2) / 16), each at its place in the cubic's parameter by
// the patches' shares of it, taken from the two handle lengths at every inner joint (a : b, as a de Casteljau split
// leaves them, so that a run split from one cubic gives that cubic back). Its two inner control points.
std::array<Point, 2> fitCubicToChain(std::span<const Point> chain);

}  // namespace splinelab
