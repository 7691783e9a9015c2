// Scalar Bernstein polynomials: arithmetic and root isolation by subdivision (Lane and Riesenfeld).
#include "curves/bernstein_poly.hpp"

#include <algorithm>
#include <cmath>

#include "curves/bezier.hpp"

namespace splinelab {

double bernsteinValue(std::span<const double> c, double mu) {
    if (c.empty()) return 0.0;
    if (mu == 0.0) return c.front();
    if (mu == 1.0) return c.back();
    double tmp[64];
    std::vector<double> big;
    double* v = tmp;
    if (c.size() > 64) {
        big.assign(c.begin(), c.end());
        v = big.data();
    } else {
        std::copy(c.begin(), c.end(), tmp);
    }
    for (size_t level = c.size() - 1; level > 0; --level)
        for (size_t i = 0; i < level; ++i) v[i] += mu * (v[i + 1] - v[i]);
    return v[0];
}

BernsteinPoly bernsteinDerivative(std::span<const double> c) {
    if (c.size() < 2) return {0.0};
    const double n = static_cast<double>(c.size() - 1);
    BernsteinPoly d(c.size() - 1);
    for (size_t i = 0; i + 1 < c.size(); ++i) d[i] = n * (c[i + 1] - c[i]);
    return d;
}

BernsteinPoly bernsteinProduct(std::span<const double> a, std::span<const double> b) {
    if (a.empty() || b.empty()) return {};
    const int m = static_cast<int>(a.size()) - 1, n = static_cast<int>(b.size()) - 1;
    BernsteinPoly p(static_cast<size_t>(m + n) + 1, 0.0);
    for (int i = 0; i <= m; ++i)
        for (int j = 0; j <= n; ++j)
            p[static_cast<size_t>(i + j)] += binomial(m, i) * binomial(n, j) * a[static_cast<size_t>(i)] * b[static_cast<size_t>(j)];
    for (int k = 0; k <= m + n; ++k) p[static_cast<size_t>(k)] /= binomial(m + n, k);
    return p;
}

BernsteinPoly bernsteinElevateTo(BernsteinPoly c, size_t degree) {
    while (!c.empty() && c.size() < degree + 1) {
        const size_t n = c.size() - 1;  // current degree
        BernsteinPoly e(n + 2);
        e[0] = c[0];
        e[n + 1] = c[n];
        for (size_t i = 1; i <= n; ++i) {
            const double r = static_cast<double>(i) / static_cast<double>(n + 1);
            e[i] = r * c[i - 1] + (1.0 - r) * c[i];
        }
        c = std::move(e);
    }
    return c;
}

BernsteinPoly bernsteinDifference(std::span<const double> a, std::span<const double> b) {
    const size_t deg = std::max(a.size(), b.size()) - 1;
    BernsteinPoly x = bernsteinElevateTo({a.begin(), a.end()}, deg);
    const BernsteinPoly y = bernsteinElevateTo({b.begin(), b.end()}, deg);
    for (size_t i = 0; i < x.size(); ++i) x[i] -= y[i];
    return x;
}

namespace {

int signOf(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

int signChanges(std::span<const double> c) {
    int changes = 0, last = 0;
    for (double v : c) {
        const int s = signOf(v);
        if (s == 0) continue;
        if (last != 0 && s != last) ++changes;
        last = s;
    }
    return changes;
}

// The one root of c in (lo, hi) of the whole [0, 1] where c(lo) and c(hi) have opposite signs.
double bisect(std::span<const double> c, double lo, double hi) {
    double flo = bernsteinValue(c, lo);
    for (int it = 0; it < 200 && hi - lo > 0; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        const double fm = bernsteinValue(c, mid);
        if (fm == 0.0) return mid;
        if (signOf(fm) == signOf(flo)) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

// Roots of the restriction of the whole polynomial `whole` to [a, b], whose local coefficients are `local`.
void isolate(std::span<const double> whole, const BernsteinPoly& local, double a, double b, std::vector<double>& out) {
    const int changes = signChanges(local);
    if (changes == 0) return;
    if (changes == 1 && signOf(local.front()) * signOf(local.back()) < 0) {
        out.push_back(bisect(whole, a, b));
        return;
    }
    if (b - a < 0x1p-46) {
        out.push_back(0.5 * (a + b));
        return;
    }
    // de Casteljau at 1/2: the left half's coefficients are the first of each level, the right's the last.
    const size_t n = local.size();
    BernsteinPoly left(n), right(n), tmp = local;
    for (size_t level = 0; level < n; ++level) {
        left[level] = tmp[0];
        right[n - 1 - level] = tmp[n - 1 - level];
        for (size_t i = 0; i + 1 < n - level; ++i) tmp[i] = 0.5 * (tmp[i] + tmp[i + 1]);
    }
    const double mid = 0.5 * (a + b);
    isolate(whole, left, a, mid, out);
    if (right.front() == 0.0) out.push_back(mid);
    isolate(whole, right, mid, b, out);
}

void quadraticRoots(std::span<const double> c, std::vector<double>& out) {
    // Power form A mu^2 + B mu + C.
    const double A = c[0] - 2.0 * c[1] + c[2], B = 2.0 * (c[1] - c[0]), C = c[0];
    const double scale = std::max({std::abs(c[0]), std::abs(c[1]), std::abs(c[2])});
    std::vector<double> r;
    if (std::abs(A) <= 1e-14 * scale) {
        if (B != 0.0) r.push_back(-C / B);
    } else {
        const double disc = B * B - 4.0 * A * C;
        if (disc >= 0.0) {
            const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
            if (q != 0.0) r.push_back(C / q);
            r.push_back(q / A);
        }
    }
    for (double x : r) {
        for (int k = 0; k < 2; ++k) {  // Newton polishes the cancellation of the formula's smaller root
            const double f = (A * x + B) * x + C, df = 2.0 * A * x + B;
            if (df != 0.0) x -= f / df;
        }
        if (x >= 0.0 && x <= 1.0) out.push_back(x);
    }
}

}  // namespace

std::vector<double> bernsteinRoots(std::span<const double> c) {
    std::vector<double> out;
    if (c.empty() || std::all_of(c.begin(), c.end(), [](double v) { return v == 0.0; })) return out;
    if (c.size() == 2) {
        if (signOf(c[0]) * signOf(c[1]) <= 0 && c[0] != c[1]) out.push_back(c[0] / (c[0] - c[1]));
    } else if (c.size() == 3) {
        quadraticRoots(c, out);
    } else {
        if (c.front() == 0.0) out.push_back(0.0);
        isolate(c, BernsteinPoly(c.begin(), c.end()), 0.0, 1.0, out);
        if (c.back() == 0.0) out.push_back(1.0);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end(), [](double x, double y) { return y - x < 1e-13; }), out.end());
    return out;
}

}  // namespace splinelab
