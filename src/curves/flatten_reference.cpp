// The reference flatteners: Wang's uniform count and flattening, the optimum count by quadrature of the density, and
// the measured deviation.
#include "curves/flatten_reference.hpp"

#include <algorithm>
#include <cmath>

#include "curves/bezier.hpp"
#include "curves/flatten_detail.hpp"

namespace splinelab {

using namespace flatten_detail;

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

namespace {

template <class V>
void uniformCubic(std::span<const Point> P, int n, double t0, double t1, std::vector<FlatVertex>& out) {
    const Cubic<V> B = Cubic<V>::fromBezier(P);
    const double dt = 1.0 / n, dT = (t1 - t0) / n;
    for (int i = 1; i < n; ++i) out.push_back({toPoint(B.eval(i * dt)), t0 + i * dT});
    out.push_back({P[3], t1});
}

}  // namespace

void flattenBezierUniformWang(std::span<const Point> ctrl, double tol, double t0, double t1,
                              std::vector<FlatVertex>& out, bool appendFirst) {
    if (ctrl.empty()) return;
    if (appendFirst) out.push_back({ctrl.front(), t0});
    if (ctrl.size() == 1) return;
    const int n = wangSegmentCount(ctrl, tol);
    out.reserve(out.size() + static_cast<size_t>(n));
    if (ctrl.size() == 4) {
        if (allPlanar(ctrl))
            uniformCubic<V2>(ctrl, n, t0, t1, out);
        else
            uniformCubic<V3>(ctrl, n, t0, t1, out);
        return;
    }
    for (int i = 1; i < n; ++i) out.push_back({bezierEval(ctrl, double(i) / n), t0 + (t1 - t0) * i / n});
    out.push_back({ctrl.back(), t1});
}

double flatteningOptimumSegments(std::span<const Point> ctrl, double tol, int panels) {
    if (ctrl.size() < 3 || !(tol > 0.0) || !allFinite(ctrl)) return 0.0;
    const std::vector<Point> d1 = bezierDerivative(ctrl);
    const std::vector<Point> d2 = bezierDerivative(d1);
    // Composite Gauss-Legendre, 5 nodes per panel: the density has square-root kinks at inflections and narrow
    // peaks at near-cusps, so the panels are many rather than the order high.
    static constexpr double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                    0.9061798459386640};
    static constexpr double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                    0.2369268850561891};
    panels = std::max(panels, 1);
    double sum = 0.0;
    const double h = 1.0 / panels;
    for (int k = 0; k < panels; ++k) {
        const double mid = (k + 0.5) * h;
        for (int q = 0; q < 5; ++q) sum += w[q] * 0.5 * h * densityAt(d1, d2, mid + 0.5 * h * x[q]);
    }
    return sum / std::sqrt(8.0 * tol);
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
            worst = std::max(worst, std::sqrt(distSqToSegment<V3>(p, a.p, b.p)));
        }
    }
    return worst;
}

}  // namespace splinelab
