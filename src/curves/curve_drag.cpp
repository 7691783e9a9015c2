// Dragging the curve itself: the minimum-norm move of the control points that puts C(t) on a target.
#include "curves/curve_drag.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "curves/bezier.hpp"
#include "curves/bspline.hpp"
#include "curves/joint_modes.hpp"
#include "curves/patches.hpp"

namespace splinelab {

std::vector<ControlWeight> curveDragWeights(const Curve& c, double t) {
    std::vector<ControlWeight> out;
    switch (c.kind) {
        case CurveKind::Bezier: {
            const Domain d = curveDomain(c);
            const double mu = std::clamp(t, d.t0, d.t1);
            const std::vector<double> b = bernsteinWeights(static_cast<int>(c.points.size()) - 1, mu);
            for (size_t i = 0; i < b.size(); ++i) out.push_back({i, b[i]});
            break;
        }
        case CurveKind::BezierSpline: {
            const PatchAt at = CurvePatches(c).at(t);
            const std::vector<double> b = bernsteinWeights(3, at.mu);
            out.push_back({3 * at.index + 1, b[1]});
            out.push_back({3 * at.index + 2, b[2]});
            break;
        }
        case CurveKind::BSpline: {
            const BSplineBasis basis = bsplineBasis(c, t);
            const size_t m = c.points.size();
            double sum = 0;
            for (size_t j = 0; j < basis.values.size(); ++j) {
                const size_t i = (basis.firstPoint + j) % m;
                const double w = basis.values[j] * (c.weights.empty() ? 1.0 : c.weights[i]);
                sum += w;
                bool merged = false;
                for (ControlWeight& e : out)
                    if (e.index == i) e.weight += w, merged = true;
                if (!merged) out.push_back({i, w});
            }
            for (ControlWeight& e : out) e.weight /= sum;
            break;
        }
        // The interpolating kinds are dragged by a knot, not by their curve.
        case CurveKind::Hermite:
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
        case CurveKind::Polynomial:
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: break;
    }
    return out;
}

std::vector<PointMove> minimumNormDrag(const Curve& c, double t, const Point& d) {
    const std::vector<ControlWeight> w = curveDragWeights(c, t);
    double sum2 = 0;
    for (const ControlWeight& e : w) sum2 += e.weight * e.weight;
    std::vector<PointMove> out;
    if (!(sum2 > 0)) return out;
    const Point step = c.dim == 2 ? Point(d.x, d.y, 0.0) : d;
    out.reserve(w.size());
    for (const ControlWeight& e : w)
        if (e.weight != 0) out.push_back({e.index, c.points[e.index] + step * (e.weight / sum2)});
    return out;
}

bool dragCurveTo(Curve& c, double t, const Point& target) {
    const std::vector<PointMove> moves = minimumNormDrag(c, t, target - curveEval(c, t));
    if (moves.empty()) return false;
    for (const PointMove& m : moves) c.points[m.index] = m.position;
    if (c.kind == CurveKind::BezierSpline)
        for (const PointMove& m : moves) followHandle(c, m.index);
    return true;
}

}  // namespace splinelab
