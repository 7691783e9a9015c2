// Cubic Hermite patches: the lecture's matrix form, default gradients, and the exact Bezier-chain form.
#include "curves/hermite.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab {

Mat4 hermiteMatrix() {
    // Rows: P(0) = a0, P'(0) = a1, P(1) = a0 + a1 + a2 + a3, P'(1) = a1 + 2 a2 + 3 a3.
    return {{{1, 0, 0, 0}, {0, 1, 0, 0}, {1, 1, 1, 1}, {0, 1, 2, 3}}};
}

Mat4 hermiteInverseMatrix() {
    return {{{1, 0, 0, 0}, {0, 1, 0, 0}, {-3, -2, 3, -1}, {2, 1, -2, 1}}};
}

std::array<double, 4> hermiteBasis(double mu) {
    const Mat4 M = hermiteInverseMatrix();
    const double powers[4] = {1, mu, mu * mu, mu * mu * mu};
    std::array<double, 4> h{};
    for (size_t k = 0; k < 4; ++k)
        for (size_t r = 0; r < 4; ++r) h[k] += powers[r] * M[r][k];
    return h;
}

Mat4 multiply(const Mat4& A, const Mat4& B) {
    Mat4 C{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += A[i][k] * B[k][j];
            C[i][j] = s;
        }
    return C;
}

CubicCoeffs hermitePatchCoeffs(const Point& p0, const Point& t0, const Point& p1, const Point& t1) {
    const Mat4 M = hermiteInverseMatrix();
    const Point g[4] = {p0, t0, p1, t1};
    Point a[4];
    for (int i = 0; i < 4; ++i) {
        a[i] = Point(0.0);
        for (int k = 0; k < 4; ++k)
            if (M[i][k] != 0.0) a[i] += M[i][k] * g[k];
    }
    return CubicCoeffs{a[0], a[1], a[2], a[3]};
}

int hermitePatchCount(int knotCount, bool closed) {
    if (knotCount < 2) return 0;
    return closed ? knotCount : knotCount - 1;
}

Point centralDifferenceTangent(std::span<const Point> knots, size_t i, bool closed) {
    const size_t n = knots.size();
    if (n < 2) return Point(0.0);
    if (closed) return (knots[(i + 1) % n] - knots[(i + n - 1) % n]) / 2.0;
    if (i == 0) return knots[1] - knots[0];
    if (i == n - 1) return knots[n - 1] - knots[n - 2];
    return (knots[i + 1] - knots[i - 1]) / 2.0;
}

std::vector<Point> centralDifferenceTangents(std::span<const Point> knots, bool closed) {
    std::vector<Point> t(knots.size());
    for (size_t i = 0; i < t.size(); ++i) t[i] = centralDifferenceTangent(knots, i, closed);
    return t;
}

std::vector<Point> resolveTangents(std::span<const Point> knots, std::span<const std::optional<Point>> given,
                                   bool closed) {
    std::vector<Point> t = centralDifferenceTangents(knots, closed);
    if (given.size() == knots.size())
        for (size_t i = 0; i < t.size(); ++i)
            if (given[i]) t[i] = *given[i];
    return t;
}

std::vector<Point> hermiteToBezierChain(std::span<const Point> knots, std::span<const Point> tangents, bool closed) {
    const int n = static_cast<int>(knots.size());
    const int patches = hermitePatchCount(n, closed);
    std::vector<Point> chain;
    if (patches == 0 || tangents.size() != knots.size()) return chain;
    chain.reserve(static_cast<size_t>(3 * patches + 1));
    chain.push_back(knots[0]);
    for (int j = 0; j < patches; ++j) {
        const size_t a = static_cast<size_t>(j), b = static_cast<size_t>((j + 1) % n);
        const std::array<Point, 4> P = hermitePatchControls(knots[a], tangents[a], knots[b], tangents[b]);
        chain.insert(chain.end(), P.begin() + 1, P.end());
    }
    return chain;
}

namespace {
bool nearlyEqual(const Point& a, const Point& b, double relTol, double scale) {
    const Point d = a - b;
    const double m = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    return m <= relTol * scale;
}
}  // namespace

std::optional<HermiteForm> bezierChainToHermite(std::span<const Point> chain, double relTol) {
    if (chain.size() < 4 || (chain.size() - 1) % 3 != 0) return std::nullopt;
    const size_t k = (chain.size() - 1) / 3;
    double scale = 0;
    for (const Point& p : chain) scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    scale = std::max(scale, 1e-300);
    HermiteForm h;
    h.closed = k >= 2 && chain.front() == chain.back();
    const size_t knots = h.closed ? k : k + 1;
    h.knots.resize(knots);
    h.tangents.resize(knots);
    for (size_t i = 0; i < knots; ++i) h.knots[i] = chain[3 * i];
    for (size_t i = 0; i < knots; ++i) {
        const bool hasOut = i < k;
        const bool hasIn = i > 0 || h.closed;
        const Point out = hasOut ? gradientFromHandle(chain[3 * i], chain[3 * i + 1]) : Point(0.0);
        const size_t inIdx = i == 0 ? 3 * k : 3 * i;
        const Point in = hasIn ? -gradientFromHandle(chain[inIdx], chain[inIdx - 1]) : Point(0.0);
        if (hasOut && hasIn && !nearlyEqual(out, in, relTol, scale)) return std::nullopt;
        h.tangents[i] = hasOut ? out : in;
    }
    return h;
}

}  // namespace splinelab
