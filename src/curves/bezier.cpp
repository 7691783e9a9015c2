// Bezier curves of any degree, by de Casteljau's construction (stable at any degree).
#include "curves/bezier.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace splinelab {

double binomial(int n, int k) {
    if (k < 0 || k > n) return 0.0;
    if (k > n - k) k = n - k;
    double r = 1.0;
    for (int j = 1; j <= k; ++j) r = r * (n - k + j) / j;
    return r;  // exact while the intermediate products stay below 2^53
}

double bernsteinWeight(int n, int i, double mu) {
    if (i < 0 || i > n) return 0.0;
    if (n <= 60) return binomial(n, i) * std::pow(mu, i) * std::pow(1.0 - mu, n - i);
    // Large degrees: in logarithms, so that a huge binomial times tiny powers does not overflow to inf * 0.
    if (mu <= 0.0) return i == 0 ? 1.0 : 0.0;
    if (mu >= 1.0) return i == n ? 1.0 : 0.0;
    const double logC = std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0);
    return std::exp(logC + i * std::log(mu) + (n - i) * std::log1p(-mu));
}

std::vector<double> bernsteinWeights(int n, double mu) {
    // de Casteljau on the unit vectors: non-negative terms only, so the weights sum to one to rounding.
    std::vector<double> w(static_cast<size_t>(n) + 1, 0.0);
    w[0] = 1.0;
    const double u = 1.0 - mu;
    for (int j = 1; j <= n; ++j) {
        double saved = 0.0;
        for (int k = 0; k < j; ++k) {
            const double tmp = w[static_cast<size_t>(k)];
            w[static_cast<size_t>(k)] = saved + u * tmp;
            saved = mu * tmp;
        }
        w[static_cast<size_t>(j)] = saved;
    }
    return w;
}

Point bezierEval(std::span<const Point> P, double mu) {
    const size_t n = P.size();
    if (n == 0) return Point(0.0);
    if (n == 1 || mu == 0.0) return P[0];
    if (mu == 1.0) return P[n - 1];  // the ends are interpolated exactly, not to rounding
    if (n == 4) {  // the cubic (every row of a cubic's export): the loop below unrolled, the same operations
        const Point a = P[0] + mu * (P[1] - P[0]), b = P[1] + mu * (P[2] - P[1]), c = P[2] + mu * (P[3] - P[2]);
        const Point d = a + mu * (b - a), e = b + mu * (c - b);
        return d + mu * (e - d);
    }
    if (n <= 16) {
        Point tmp[16];
        for (size_t i = 0; i < n; ++i) tmp[i] = P[i];
        for (size_t level = n - 1; level > 0; --level)
            for (size_t i = 0; i < level; ++i) tmp[i] = tmp[i] + mu * (tmp[i + 1] - tmp[i]);
        return tmp[0];
    }
    std::vector<Point> tmp(P.begin(), P.end());
    for (size_t level = n - 1; level > 0; --level)
        for (size_t i = 0; i < level; ++i) tmp[i] = tmp[i] + mu * (tmp[i + 1] - tmp[i]);
    return tmp[0];
}

Point bernsteinBlend(std::span<const Point> P, double mu) {
    const int n = static_cast<int>(P.size()) - 1;
    Point sum(0.0);
    for (int i = 0; i <= n; ++i) sum += P[static_cast<size_t>(i)] * bernsteinWeight(n, i, mu);
    return sum;
}

std::vector<std::vector<Point>> deCasteljauLevels(std::span<const Point> P, double mu) {
    std::vector<std::vector<Point>> levels;
    if (P.empty()) return levels;
    levels.emplace_back(P.begin(), P.end());
    while (levels.back().size() > 1) {
        const std::vector<Point>& prev = levels.back();
        std::vector<Point> next(prev.size() - 1);
        for (size_t i = 0; i + 1 < prev.size(); ++i) next[i] = prev[i] + mu * (prev[i + 1] - prev[i]);
        levels.push_back(std::move(next));
    }
    return levels;
}

std::vector<Point> bezierDerivative(std::span<const Point> P) {
    if (P.size() < 2) return {Point(0.0)};
    const double n = static_cast<double>(P.size() - 1);
    std::vector<Point> d(P.size() - 1);
    for (size_t i = 0; i + 1 < P.size(); ++i) d[i] = n * (P[i + 1] - P[i]);
    return d;
}

Point bezierDeriv(std::span<const Point> P, double mu) {
    if (P.size() < 2) return Point(0.0);
    const std::vector<Point> d = bezierDerivative(P);
    return bezierEval(d, mu);
}

BezierHalves bezierSplit(std::span<const Point> P, double mu) {
    BezierHalves h;
    if (P.empty()) return h;
    const size_t n = P.size();
    h.left.resize(n);
    h.right.resize(n);
    std::vector<Point> tmp(P.begin(), P.end());
    h.left[0] = tmp[0];
    h.right[n - 1] = tmp[n - 1];
    for (size_t level = 1; level < n; ++level) {
        for (size_t i = 0; i + level < n; ++i) tmp[i] = tmp[i] + mu * (tmp[i + 1] - tmp[i]);
        h.left[level] = tmp[0];
        h.right[n - 1 - level] = tmp[n - 1 - level];
    }
    return h;
}

std::vector<Point> bezierSubsegment(std::span<const Point> P, double a, double b) {
    if (P.empty()) return {};
    if (a == 0.0 && b == 1.0) return {P.begin(), P.end()};
    // Blossoming by two splits: keep [a, 1], then its left part up to (b - a) / (1 - a).
    if (a == 1.0) {
        return std::vector<Point>(P.size(), bezierEval(P, 1.0));
    }
    std::vector<Point> right = a == 0.0 ? std::vector<Point>(P.begin(), P.end()) : bezierSplit(P, a).right;
    const double s = (b - a) / (1.0 - a);
    if (s == 1.0) return right;
    return bezierSplit(right, s).left;
}

std::vector<Point> bezierElevate(std::span<const Point> P) {
    if (P.empty()) return {};
    const size_t n = P.size() - 1;  // degree
    std::vector<Point> Q(n + 2);
    Q[0] = P[0];
    Q[n + 1] = P[n];
    const double d = static_cast<double>(n + 1);
    for (size_t i = 1; i <= n; ++i) {
        const double a = static_cast<double>(i) / d;
        Q[i] = a * P[i - 1] + (1.0 - a) * P[i];
    }
    return Q;
}

std::array<Point, 2> fitCubicToChain(std::span<const Point> chain) {
    const size_t m = (chain.size() - 1) / 3;
    if (m <= 1) return {chain[1], chain[2]};
    auto length = [](const Point& v) { return std::sqrt(glm::dot(v, v)); };
    // Patch k's share of the cubic's parameter: at joint k the handles are d_k C'(u) / 3 and d_{k+1} C'(u) / 3.
    std::vector<double> share(m, 1.0);
    for (size_t k = 1; k < m; ++k) {
        const double a = length(chain[3 * k] - chain[3 * k - 1]), b = length(chain[3 * k + 1] - chain[3 * k]);
        const double ratio = a > 0 && b > 0 ? std::clamp(b / a, 1e-3, 1e3) : 1.0;  // a handle on its joint: even
        share[k] = share[k - 1] * ratio;
    }
    double total = 0;
    for (double d : share) total += d;
    // The unknowns are the handles' lengths alpha, beta along the run's end directions (P1 = P0 + alpha d0,
    // P2 = P3 + beta d3): the neighbouring patches keep their tangents at the ends. A handle on its end has no
    // direction and stays there.
    const Point P0 = chain.front(), P3 = chain.back();
    const double l0 = length(chain[1] - P0), l3 = length(chain[chain.size() - 2] - P3);
    const Point d0 = l0 > 0 ? (chain[1] - P0) / l0 : Point(0.0), d3 = l3 > 0 ? (chain[chain.size() - 2] - P3) / l3 : Point(0.0);
    double a11 = 0, a12 = 0, a22 = 0, r1 = 0, r2 = 0;
    constexpr int kPerPatch = 16;
    double u0 = 0;
    for (size_t k = 0; k < m; ++k) {
        const std::span<const Point> patch = chain.subspan(3 * k, 4);
        for (int i = 0; i < kPerPatch; ++i) {
            const double mu = (i + 0.5) / kPerPatch, u = (u0 + share[k] * mu) / total, v = 1 - u;
            const double b0 = v * v * v, b1 = 3 * u * v * v, b2 = 3 * u * u * v, b3 = u * u * u;
            const Point rest = bezierEval(patch, mu) - (b0 + b1) * P0 - (b2 + b3) * P3;
            const Point e1 = b1 * d0, e2 = b2 * d3;
            a11 += glm::dot(e1, e1);
            a12 += glm::dot(e1, e2);
            a22 += glm::dot(e2, e2);
            r1 += glm::dot(e1, rest);
            r2 += glm::dot(e2, rest);
        }
        u0 += share[k];
    }
    double alpha = 0, beta = 0;
    const double det = a11 * a22 - a12 * a12;
    if (a11 > 0 && a22 > 0 && det > 1e-12 * a11 * a22) {
        alpha = (a22 * r1 - a12 * r2) / det;
        beta = (a11 * r2 - a12 * r1) / det;
    } else if (a11 > 0) {  // one direction only (or both along one line): fit that one
        alpha = r1 / a11;
    } else if (a22 > 0) {
        beta = r2 / a22;
    }
    return {P0 + alpha * d0, P3 + beta * d3};
}

}  // namespace splinelab
