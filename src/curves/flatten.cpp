// Adaptive flattening with a guaranteed bound: a Bezier lies in the convex hull of its control points, and the
// distance to a segment is convex, so when every control point is within tol of the chord, so is the curve.
#include "curves/flatten.hpp"

#include <algorithm>
#include <cmath>

#include "curves/bezier.hpp"

namespace splinelab {

namespace {

double distanceToSegment(const Point& p, const Point& a, const Point& b) {
    const Point ab = b - a;
    const double len2 = ab.x * ab.x + ab.y * ab.y + ab.z * ab.z;
    Point d = p - a;
    if (len2 > 0.0) {
        double s = (d.x * ab.x + d.y * ab.y + d.z * ab.z) / len2;
        s = std::clamp(s, 0.0, 1.0);
        d = p - (a + s * ab);
    }
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

bool hullWithinChord(std::span<const Point> ctrl, double tol) {
    const Point& a = ctrl.front();
    const Point& b = ctrl.back();
    for (size_t i = 1; i + 1 < ctrl.size(); ++i)
        if (!(distanceToSegment(ctrl[i], a, b) <= tol)) return false;  // NaN counts as too far
    return true;
}

struct Pending {
    std::vector<Point> ctrl;
    double t0, t1;
    int depth;
};

constexpr int kMaxDepth = 52;  // parameter intervals below 2^-52 of the piece cannot be split further

}  // namespace

void flattenBezier(std::span<const Point> ctrl, double tol, double t0, double t1, std::vector<FlatVertex>& out,
                   bool appendFirst) {
    if (ctrl.empty()) return;
    if (appendFirst) out.push_back({ctrl.front(), t0});
    if (ctrl.size() == 1) return;
    if (!(tol > 0.0)) tol = 0.0;
    // Depth-first, left half first, so vertices come out in parameter order.
    std::vector<Pending> stack;
    stack.push_back({std::vector<Point>(ctrl.begin(), ctrl.end()), t0, t1, 0});
    while (!stack.empty()) {
        Pending piece = std::move(stack.back());
        stack.pop_back();
        if (piece.depth >= kMaxDepth || hullWithinChord(piece.ctrl, tol)) {
            out.push_back({piece.ctrl.back(), piece.t1});
            continue;
        }
        BezierHalves h = bezierSplit(piece.ctrl, 0.5);
        const double tm = 0.5 * (piece.t0 + piece.t1);
        stack.push_back({std::move(h.right), tm, piece.t1, piece.depth + 1});
        stack.push_back({std::move(h.left), piece.t0, tm, piece.depth + 1});
    }
    out.back().t = t1;
}

int wangSegmentCount(std::span<const Point> ctrl, double tol) {
    const int d = static_cast<int>(ctrl.size()) - 1;
    if (d < 2) return 1;
    double M = 0.0;
    for (size_t i = 0; i + 2 < ctrl.size(); ++i) {
        const Point s = ctrl[i + 2] - 2.0 * ctrl[i + 1] + ctrl[i];
        M = std::max(M, std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z));
    }
    if (!(tol > 0.0)) return 1;
    const double n = std::ceil(std::sqrt(d * (d - 1) * M / (8.0 * tol)));
    return std::max(1, static_cast<int>(std::min(n, 1.0e7)));
}

double flatteningDeviation(std::span<const Point> ctrl, std::span<const FlatVertex> poly, double t0, double t1,
                           int samplesPerSegment) {
    double worst = 0.0;
    const double span = t1 - t0;
    for (size_t i = 0; i + 1 < poly.size(); ++i) {
        const FlatVertex& a = poly[i];
        const FlatVertex& b = poly[i + 1];
        for (int s = 0; s <= samplesPerSegment; ++s) {
            const double t = a.t + (b.t - a.t) * s / samplesPerSegment;
            const double mu = span != 0.0 ? (t - t0) / span : 0.0;
            const Point p = bezierEval(ctrl, mu);
            worst = std::max(worst, distanceToSegment(p, a.p, b.p));
        }
    }
    return worst;
}

}  // namespace splinelab
