// The benchmark's curve set: 10,000 random cubic Beziers in a 1000 x 1000 box, seeded, and how to judge a polyline
// that stands for one of them (vertices need not carry parameters: Cairo's and AGG's do not).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "curves/bezier.hpp"
#include "curves/point.hpp"

namespace splinelab::bench {

inline constexpr int kCurveCount = 10'000;
inline constexpr double kBox = 1000.0;
inline constexpr double kTolerance = 0.25;
inline constexpr std::uint64_t kSeed = 5;

using Cubic = std::array<Point, 4>;

inline std::vector<Cubic> randomCubics(int count = kCurveCount, std::uint64_t seed = kSeed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, kBox);
    std::vector<Cubic> cs(static_cast<size_t>(count));
    for (Cubic& c : cs)
        for (Point& p : c) {
            const double x = u(rng);
            p = Point(x, u(rng), 0.0);
        }
    return cs;
}

struct XY {
    double x, y;
};

inline double segmentDistance(const XY& p, const XY& a, const XY& b) {
    const double abx = b.x - a.x, aby = b.y - a.y;
    const double l2 = abx * abx + aby * aby;
    double s = l2 > 0 ? ((p.x - a.x) * abx + (p.y - a.y) * aby) / l2 : 0.0;
    s = s < 0 ? 0 : (s > 1 ? 1 : s);
    const double dx = p.x - (a.x + s * abx), dy = p.y - (a.y + s * aby);
    return std::sqrt(dx * dx + dy * dy);
}

// The Hausdorff distance between the curve and the polyline, by dense sampling of both: every point of the curve
// must be near the polyline and every point of the polyline near the curve. It needs no vertex parameters, so it
// judges all methods alike; a cut-off hairpin tip shows up in the first direction.
inline double hausdorffDeviation(const Cubic& c, std::span<const XY> poly, int curveSamples = 4096,
                                 int perSegment = 16) {
    std::vector<XY> curve(static_cast<size_t>(curveSamples) + 1);
    for (int i = 0; i <= curveSamples; ++i) {
        const Point p = bezierEval(c, double(i) / curveSamples);
        curve[static_cast<size_t>(i)] = {p.x, p.y};
    }
    double worst = 0.0;
    // Curve -> polyline. A sample near a segment already found cannot raise the worst; only the others are
    // measured against every segment.
    size_t hint = 0;
    for (const XY& p : curve) {
        if (poly.size() < 2) break;
        double d = 1e300;
        size_t best = hint;
        for (size_t k = hint > 2 ? hint - 2 : 0; k < std::min(poly.size() - 1, hint + 3); ++k) {
            const double e = segmentDistance(p, poly[k], poly[k + 1]);
            if (e < d) d = e, best = k;
        }
        hint = best;
        if (d <= worst) continue;
        for (size_t k = 0; k + 1 < poly.size(); ++k) {
            const double e = segmentDistance(p, poly[k], poly[k + 1]);
            if (e < d) {
                d = e;
                hint = k;
            }
        }
        worst = std::max(worst, d);
    }
    // Polyline -> curve: points along each segment against the curve's dense samples (as a fine polyline).
    hint = 0;
    for (size_t k = 0; k + 1 < poly.size(); ++k)
        for (int s = 0; s <= perSegment; ++s) {
            const double a = double(s) / perSegment;
            const XY p{poly[k].x + a * (poly[k + 1].x - poly[k].x), poly[k].y + a * (poly[k + 1].y - poly[k].y)};
            double d = 1e300;
            size_t best = hint;
            for (size_t j = hint > 8 ? hint - 8 : 0; j < std::min(curve.size() - 1, hint + 24); ++j) {
                const double e = segmentDistance(p, curve[j], curve[j + 1]);
                if (e < d) d = e, best = j;
            }
            hint = best;
            if (d <= worst) continue;
            for (size_t j = 0; j + 1 < curve.size(); ++j) {
                const double e = segmentDistance(p, curve[j], curve[j + 1]);
                if (e < d) {
                    d = e;
                    hint = j;
                }
            }
            worst = std::max(worst, d);
        }
    return worst;
}

}  // namespace splinelab::bench
