// Interpolating curves: the parametric quadratic, the non-parametric parabola, and the interpolating
// polynomial at equispaced parameters in barycentric form (Berrut & Trefethen, SIAM Review 46, 2004).
#include "curves/interpolate.hpp"

#include <algorithm>
#include <cmath>

#include "curves/bezier.hpp"

namespace splinelab {

Point QuadraticCoeffs::eval(double mu) const { return (a2 * mu + a1) * mu + a0; }

QuadraticCoeffs quadraticThrough(const Point& p0, const Point& p1, const Point& p2) {
    // P(0) = a0, P(1/2) = a2/4 + a1/2 + a0, P(1) = a2 + a1 + a0.
    return QuadraticCoeffs{p0, 4.0 * p1 - 3.0 * p0 - p2, 2.0 * p0 - 4.0 * p1 + 2.0 * p2};
}

std::array<Point, 3> quadraticToBezier(const Point& p0, const Point& p1, const Point& p2) {
    // B(1/2) = (B0 + 2 B1 + B2) / 4 must equal P1.
    return {p0, 2.0 * p1 - 0.5 * (p0 + p2), p2};
}

std::array<Point, 3> bezierToQuadratic(const std::array<Point, 3>& B) {
    return {B[0], 0.25 * (B[0] + 2.0 * B[1] + B[2]), B[2]};
}

double ParabolaCoeffs::eval(double x) const { return (a2 * x + a1) * x + a0; }

double ParabolaCoeffs::deriv(double x) const { return 2.0 * a2 * x + a1; }

std::optional<ParabolaCoeffs> parabolaThrough(const Point& p0, const Point& p1, const Point& p2) {
    const double x0 = p0.x, x1 = p1.x, x2 = p2.x;
    if (x0 == x1 || x1 == x2 || x0 == x2) return std::nullopt;
    // Newton's divided differences, then expanded to the power form the lecture uses.
    const double d01 = (p1.y - p0.y) / (x1 - x0);
    const double d12 = (p2.y - p1.y) / (x2 - x1);
    const double a2 = (d12 - d01) / (x2 - x0);
    const double a1 = d01 - a2 * (x0 + x1);
    const double a0 = p0.y - x0 * (a1 + a2 * x0);
    if (!std::isfinite(a0) || !std::isfinite(a1) || !std::isfinite(a2)) return std::nullopt;
    return ParabolaCoeffs{a0, a1, a2};
}

std::array<Point, 3> parabolaToBezier(const ParabolaCoeffs& c, double xa, double xb) {
    const double ya = c.eval(xa);
    const double yb = c.eval(xb);
    const double xm = 0.5 * (xa + xb);
    const double ym = ya + 0.5 * (xb - xa) * c.deriv(xa);
    return {Point(xa, ya, 0.0), Point(xm, ym, 0.0), Point(xb, yb, 0.0)};
}

namespace {

// Barycentric weights for equispaced nodes: w_i = (-1)^i C(n, i).
std::vector<double> equispacedWeights(int n) {
    std::vector<double> w(static_cast<size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) w[static_cast<size_t>(i)] = ((i % 2) ? -1.0 : 1.0) * binomial(n, i);
    return w;
}

}  // namespace

Point polynomialEval(std::span<const Point> knots, double mu) {
    const int n = static_cast<int>(knots.size()) - 1;
    if (n < 0) return Point(0.0);
    if (n == 0) return knots[0];
    // The rounding error of the barycentric formula grows with the Lebesgue constant of equispaced knots
    // (about 2^n / (e n log n)); extended precision keeps it below the tolerances we draw at up to degree 63.
    const std::vector<double> w = equispacedWeights(n);
    long double num[3] = {0, 0, 0};
    long double den = 0.0L;
    const long double m = mu;
    for (int i = 0; i <= n; ++i) {
        const long double d = m - static_cast<long double>(i) / n;
        if (d == 0.0L || static_cast<double>(i) / n == mu) return knots[static_cast<size_t>(i)];
        const long double r = w[static_cast<size_t>(i)] / d;
        const Point& k = knots[static_cast<size_t>(i)];
        num[0] += r * k.x;
        num[1] += r * k.y;
        num[2] += r * k.z;
        den += r;
    }
    return Point(static_cast<double>(num[0] / den), static_cast<double>(num[1] / den), static_cast<double>(num[2] / den));
}

std::vector<double> lagrangeBasis(int n, double mu) {
    std::vector<double> L(static_cast<size_t>(std::max(n, 0)) + 1, 0.0);
    if (n <= 0) {
        L[0] = 1;
        return L;
    }
    const std::vector<double> w = equispacedWeights(n);
    std::vector<long double> r(L.size());
    long double den = 0.0L;
    const long double m = mu;
    for (int i = 0; i <= n; ++i) {
        const long double d = m - static_cast<long double>(i) / n;
        if (d == 0.0L || static_cast<double>(i) / n == mu) {  // at a node: the unit vector, as polynomialEval
            L[static_cast<size_t>(i)] = 1;
            return L;
        }
        r[static_cast<size_t>(i)] = w[static_cast<size_t>(i)] / d;
        den += r[static_cast<size_t>(i)];
    }
    for (size_t i = 0; i < L.size(); ++i) L[i] = static_cast<double>(r[i] / den);
    return L;
}

Point polynomialDeriv(std::span<const Point> knots, double mu) {
    const int n = static_cast<int>(knots.size()) - 1;
    if (n < 1) return Point(0.0);
    const std::vector<double> w = equispacedWeights(n);
    // At a node x_j: p'(x_j) = sum_{i != j} (w_i / w_j) (y_i - y_j) / (x_j - x_i).
    for (int j = 0; j <= n; ++j) {
        const double xj = static_cast<double>(j) / n;
        if (mu == xj) {
            Point s(0.0);
            for (int i = 0; i <= n; ++i) {
                if (i == j) continue;
                const double xi = static_cast<double>(i) / n;
                s += (w[static_cast<size_t>(i)] / w[static_cast<size_t>(j)]) *
                     (knots[static_cast<size_t>(i)] - knots[static_cast<size_t>(j)]) / (xj - xi);
            }
            return s;
        }
    }
    // Elsewhere: p'(x) = sum r_i (p(x) - y_i) / (x - x_i) / sum r_i, r_i = w_i / (x - x_i).
    const Point p = polynomialEval(knots, mu);
    Point num(0.0);
    double den = 0.0;
    for (int i = 0; i <= n; ++i) {
        const double d = mu - static_cast<double>(i) / n;
        const double r = w[static_cast<size_t>(i)] / d;
        num += r * (p - knots[static_cast<size_t>(i)]) / d;
        den += r;
    }
    return num / den;
}

std::vector<Point> polynomialToBezier(std::span<const Point> knots) {
    // Solve the Bernstein-Vandermonde system sum_j b_{j,n}(i/n) c_j = knots[i] by Gaussian elimination with
    // partial pivoting in extended precision.
    const int n = static_cast<int>(knots.size()) - 1;
    if (n < 1) return {knots.begin(), knots.end()};
    if (n <= 2) {
        if (n == 1) return {knots[0], knots[1]};
        const auto b = quadraticToBezier(knots[0], knots[1], knots[2]);
        return {b[0], b[1], b[2]};
    }
    const size_t m = static_cast<size_t>(n) + 1;
    std::vector<long double> A(m * m);
    std::vector<long double> rhs(m * 3);
    for (size_t i = 0; i < m; ++i) {
        const long double x = static_cast<long double>(i) / n;
        for (size_t j = 0; j < m; ++j) {
            const int jj = static_cast<int>(j);
            A[i * m + j] = static_cast<long double>(binomial(n, jj)) * std::pow(x, static_cast<long double>(jj)) *
                           std::pow(1.0L - x, static_cast<long double>(n - jj));
        }
        for (int c = 0; c < 3; ++c) rhs[i * 3 + static_cast<size_t>(c)] = knots[i][c];
    }
    for (size_t col = 0; col < m; ++col) {
        size_t piv = col;
        for (size_t r = col + 1; r < m; ++r)
            if (std::fabs(A[r * m + col]) > std::fabs(A[piv * m + col])) piv = r;
        if (piv != col) {
            for (size_t j = 0; j < m; ++j) std::swap(A[col * m + j], A[piv * m + j]);
            for (size_t c = 0; c < 3; ++c) std::swap(rhs[col * 3 + c], rhs[piv * 3 + c]);
        }
        const long double d = A[col * m + col];
        for (size_t r = col + 1; r < m; ++r) {
            const long double f = A[r * m + col] / d;
            if (f == 0.0L) continue;
            for (size_t j = col; j < m; ++j) A[r * m + j] -= f * A[col * m + j];
            for (size_t c = 0; c < 3; ++c) rhs[r * 3 + c] -= f * rhs[col * 3 + c];
        }
    }
    std::vector<Point> ctrl(m);
    for (size_t ii = m; ii-- > 0;) {
        for (size_t c = 0; c < 3; ++c) {
            long double s = rhs[ii * 3 + c];
            for (size_t j = ii + 1; j < m; ++j) s -= A[ii * m + j] * static_cast<long double>(ctrl[j][static_cast<int>(c)]);
            ctrl[ii][static_cast<int>(c)] = static_cast<double>(s / A[ii * m + ii]);
        }
    }
    // The ends are interpolated exactly.
    ctrl.front() = knots.front();
    ctrl.back() = knots.back();
    return ctrl;
}

std::vector<Point> bezierToPolynomialKnots(std::span<const Point> ctrl) {
    const int n = static_cast<int>(ctrl.size()) - 1;
    std::vector<Point> knots(ctrl.size());
    for (int i = 0; i <= n; ++i)
        knots[static_cast<size_t>(i)] = n == 0 ? ctrl[0] : bezierEval(ctrl, static_cast<double>(i) / n);
    return knots;
}

}  // namespace splinelab
