// Helpers for curve tests: distances, and independent Bernstein and Cox-de Boor evaluations in extended precision.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "curves/curve.hpp"
#include "curves/point.hpp"

namespace splinelab::test {

inline Curve makeCurve(CurveKind k, std::vector<Point> pts, int dim = 2) {
    Curve c;
    c.kind = k;
    c.dim = dim;
    c.points = std::move(pts);
    return c;
}

inline double dist(const Point& a, const Point& b) {
    const Point d = a - b;
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

// C(n,i) mu^i (1-mu)^(n-i) from factorials in long double: written here independently of the library.
inline long double bernsteinLD(int n, int i, long double mu) {
    long double c = 1.0L;
    for (int k = 1; k <= i; ++k) c = c * (n - i + k) / k;
    return c * std::pow(mu, static_cast<long double>(i)) * std::pow(1.0L - mu, static_cast<long double>(n - i));
}

inline Point bernsteinSumLD(std::span<const Point> P, double mu) {
    const int n = static_cast<int>(P.size()) - 1;
    long double x = 0, y = 0, z = 0;
    for (int i = 0; i <= n; ++i) {
        const long double w = bernsteinLD(n, i, mu);
        x += w * P[static_cast<size_t>(i)].x;
        y += w * P[static_cast<size_t>(i)].y;
        z += w * P[static_cast<size_t>(i)].z;
    }
    return Point(static_cast<double>(x), static_cast<double>(y), static_cast<double>(z));
}

inline double segmentDistance(const Point& p, const Point& a, const Point& b) {
    const Point ab = b - a;
    const double l2 = ab.x * ab.x + ab.y * ab.y + ab.z * ab.z;
    double s = l2 > 0 ? ((p - a).x * ab.x + (p - a).y * ab.y + (p - a).z * ab.z) / l2 : 0.0;
    s = s < 0 ? 0 : (s > 1 ? 1 : s);
    return dist(p, a + s * ab);
}

// Every N_k,p(t) of the knot vector u, written here from the definition in long double (0/0 = 0), independently of
// the library: the recursion's table degree by degree (all N_k,0, then all N_k,1, ...), so degree 20 costs p m, not 2^p.
inline std::vector<long double> basisTableLD(const std::vector<double>& u, int p, long double t) {
    std::vector<long double> N(u.size() - 1);
    for (size_t k = 0; k + 1 < u.size(); ++k) N[k] = (u[k] <= t && t < u[k + 1]) ? 1.0L : 0.0L;
    for (int q = 1; q <= p; ++q)
        for (size_t k = 0; k + q + 1 < u.size(); ++k) {
            long double r = 0;
            const long double dl = static_cast<long double>(u[k + q]) - u[k], dr = static_cast<long double>(u[k + q + 1]) - u[k + 1];
            if (dl > 0) r += (t - u[k]) / dl * N[k];
            if (dr > 0) r += (u[k + q + 1] - t) / dr * N[k + 1];
            N[k] = r;
        }
    return N;
}
inline long double basisLD(const std::vector<double>& u, size_t i, int p, long double t) { return basisTableLD(u, p, t)[i]; }

}  // namespace splinelab::test
