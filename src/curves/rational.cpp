// Rational Bezier evaluation and flattening on homogeneous control points (w x, w y, w z, w).
#include "curves/rational.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace splinelab {
namespace {

using HPoint = glm::dvec4;

Point project(const HPoint& h) { return Point(h.x, h.y, h.z) / h.w; }

std::vector<HPoint> lift(std::span<const Point> P, std::span<const double> w) {
    std::vector<HPoint> h(P.size());
    for (size_t i = 0; i < P.size(); ++i) h[i] = HPoint(w[i] * P[i], w[i]);
    return h;
}

double segmentDistance(const Point& p, const Point& a, const Point& b) {
    const Point ab = b - a;
    const double l2 = glm::dot(ab, ab);
    const double s = l2 > 0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + s * ab));
}

inline constexpr size_t kMaxSegments = size_t(1) << 20;  // flattenBezier's cap

}  // namespace

Point rationalBezierEval(std::span<const Point> P, std::span<const double> w, double mu) {
    std::vector<HPoint> d = lift(P, w);
    for (size_t r = 1; r < d.size(); ++r)
        for (size_t i = 0; i + r < d.size(); ++i) d[i] = (1.0 - mu) * d[i] + mu * d[i + 1];
    return project(d[0]);
}

void flattenRationalBezier(std::span<const Point> P, std::span<const double> w, double tol, double t0, double t1,
                           std::vector<FlatVertex>& out, bool appendFirst) {
    if (P.empty()) return;
    if (appendFirst) out.push_back({P.front(), t0});
    struct Part {
        std::vector<HPoint> h;
        double a, b;  // its range of t
    };
    std::vector<Part> stack;
    stack.push_back({lift(P, w), t0, t1});
    size_t segments = 0;
    std::vector<Point> q;
    while (!stack.empty()) {
        Part part = std::move(stack.back());
        stack.pop_back();
        q.clear();
        for (const HPoint& h : part.h) q.push_back(project(h));
        bool ok = true;
        for (size_t i = 1; i + 1 < q.size() && ok; ++i) ok = segmentDistance(q[i], q.front(), q.back()) <= tol;
        const double mid = 0.5 * (part.a + part.b);
        const bool canSplit = part.a < mid && mid < part.b && segments + stack.size() + 2 <= kMaxSegments;
        bool finite = true;
        for (const Point& p : q) finite = finite && isFinitePoint(p);
        if (ok || !canSplit || !finite) {
            out.push_back({q.back(), part.b});
            ++segments;
            continue;
        }
        // Halves by homogeneous de Casteljau at 1/2: left takes the first of every level, right the last.
        const size_t n = part.h.size();
        std::vector<HPoint> left(n), right(n), d = part.h;
        left[0] = d[0];
        right[n - 1] = d[n - 1];
        for (size_t r = 1; r < n; ++r) {
            for (size_t i = 0; i + r < n; ++i) d[i] = 0.5 * (d[i] + d[i + 1]);
            left[r] = d[0];
            right[n - 1 - r] = d[n - 1 - r];
        }
        stack.push_back({std::move(right), mid, part.b});
        stack.push_back({std::move(left), part.a, mid});
    }
    out.back().p = P.back();  // the end exactly
}

}  // namespace splinelab
