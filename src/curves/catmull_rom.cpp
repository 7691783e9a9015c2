// Catmull-Rom segments as cubic Bezier pieces: the Barry-Goldman end tangents of each segment, with phantom end
// knots, wrap-around for closed curves, and a defined limit where knots coincide.
#include "curves/catmull_rom.hpp"

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "curves/kind_facts.hpp"

namespace splinelab {
namespace {

// Knot k of the curve with the phantoms of an open one (k = -1 and k = n) and wrap-around for a closed one.
Point knotAt(const Curve& c, long k) {
    const auto n = static_cast<long>(c.points.size());
    if (c.closed) return c.points[static_cast<size_t>(((k % n) + n) % n)];
    if (k < 0) return 2.0 * c.points[0] - c.points[1];
    if (k >= n) return 2.0 * c.points[static_cast<size_t>(n - 1)] - c.points[static_cast<size_t>(n - 2)];
    return c.points[static_cast<size_t>(k)];
}

// (b - a) / dt, with 0 for a zero interval: the limit of |b - a| / |b - a|^alpha for alpha < 1.
Point slope(const Point& a, const Point& b, double dt) { return dt > 0 ? (b - a) / dt : Point(0.0); }

}  // namespace

std::optional<CurveIssue> catmullRomIssue(const Curve& c) {
    const size_t n = c.points.size();
    if (const PointCount& count = kindFacts(CurveKind::CatmullRom).count; !count.allows(n))
        return CurveIssue{"points", std::string(count.rule) + ", got " + std::to_string(n)};
    if (c.closed && n < 3) return CurveIssue{"points", "a closed catmull-rom needs at least 3 knots, got " + std::to_string(n)};
    if (!(c.alpha >= 0.0 && c.alpha <= 1.0)) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", c.alpha);
        return CurveIssue{"alpha", std::string("expected a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got ") + buf};
    }
    return std::nullopt;
}

size_t catmullRomPieceCount(const Curve& c) {
    const size_t n = c.points.size();
    if (n < 2) return 0;
    return c.closed ? n : n - 1;
}

std::array<Point, 2> catmullRomEndDerivatives(const Curve& c, size_t j) {
    const long k = static_cast<long>(j);
    const Point P0 = knotAt(c, k - 1), P1 = knotAt(c, k), P2 = knotAt(c, k + 1), P3 = knotAt(c, k + 2);
    auto interval = [&](const Point& a, const Point& b) {
        return c.alpha == 0.0 ? 1.0 : std::pow(glm::length(b - a), c.alpha);
    };
    const double d0 = interval(P0, P1), d1 = interval(P1, P2), d2 = interval(P2, P3);
    if (!(d1 > 0)) return {Point(0.0), Point(0.0)};  // P1 == P2: the segment is that point
    const Point m1 = slope(P0, P1, d0) - slope(P0, P2, d0 + d1) + slope(P1, P2, d1);
    const Point m2 = slope(P1, P2, d1) - slope(P1, P3, d1 + d2) + slope(P2, P3, d2);
    return {m1 * d1, m2 * d1};
}

std::array<Point, 4> catmullRomPiece(const Curve& c, size_t j) {
    const std::array<Point, 2> D = catmullRomEndDerivatives(c, j);
    const Point P1 = c.points[j], P2 = c.points[(j + 1) % c.points.size()];
    return {P1, P1 + D[0] / 3.0, P2 - D[1] / 3.0, P2};
}

std::vector<BezierPiece> catmullRomBezierPieces(const Curve& c) {
    const size_t count = catmullRomPieceCount(c);
    std::vector<BezierPiece> out;
    out.reserve(count);
    for (size_t j = 0; j < count; ++j) {
        const std::array<Point, 4> q = catmullRomPiece(c, j);
        out.push_back({{q.begin(), q.end()}, static_cast<double>(j), static_cast<double>(j + 1), {}});
    }
    return out;
}

}  // namespace splinelab
