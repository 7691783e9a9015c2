// Picking by distance in pixel space: pickPoint is the linear scan that PointIndex (point_index.*) answers
// with a spatial index and is checked against; pickCurve flattens only what is near the pixel.
#include "editor/model/picking.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "curves/kind_facts.hpp"
#include "curves/patches.hpp"
#include "editor/model/curve_edits.hpp"

namespace splinelab {

namespace {

struct Best {
    double d2 = std::numeric_limits<double>::infinity();
    std::optional<PointRef> ref;
    void offer(double dist2, const PointRef& r) {
        if (dist2 <= d2) {  // <=: later candidates (drawn on top) win ties
            d2 = dist2;
            ref = r;
        }
    }
};

void scanCurve(const Curve& c, int ci, const ViewTransform& view, glm::dvec2 pixel, const PickOptions& o, Best& best) {
    const double r2 = o.radiusPx * o.radiusPx;
    auto consider = [&](const Point& p, const PointRef& ref) {
        const glm::dvec2 d = view.worldToPixel(p) - pixel;
        const double d2 = glm::dot(d, d);
        if (d2 <= r2) best.offer(d2, ref);
    };
    if (o.handles && hasGradientHandles(c.kind) && !curveProblem(c)) {
        const std::vector<Point> h = knotHandles(c);
        for (size_t i = 0; i < h.size(); ++i) consider(h[i], PointRef{ci, static_cast<int>(i), true});
    }
    if (o.points)
        for (size_t i = 0; i < c.points.size(); ++i) consider(c.points[i], PointRef{ci, static_cast<int>(i), false});
}

}  // namespace

std::optional<PointRef> pickPoint(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 pixel,
                                  const PickOptions& options) {
    const int n = static_cast<int>(curves.size());
    if (options.preferredCurve >= 0 && options.preferredCurve < n && !curves[options.preferredCurve].hidden) {
        Best preferred;
        scanCurve(curves[options.preferredCurve], options.preferredCurve, view, pixel, options, preferred);
        if (preferred.ref) return preferred.ref;
    }
    Best best;
    for (int i = 0; i < n; ++i)
        if (!curves[i].hidden) scanCurve(curves[i], i, view, pixel, options, best);
    return best.ref;
}

namespace {

// Distance from p to segment ab and the segment parameter of the nearest point.
double segmentDistance2(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, double& along) {
    const glm::dvec2 ab = b - a;
    const double l2 = glm::dot(ab, ab);
    along = l2 > 0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
    const glm::dvec2 d = a + along * ab - p;
    return glm::dot(d, d);
}

}  // namespace

std::optional<CurveHit> nearestOnCurve(const Curve& c, int ci, const ViewTransform& view, glm::dvec2 pixel,
                                       double radiusPx, std::optional<std::span<const PatchRange>> patches) {
    if (c.hidden || (!patches && curveProblem(c))) return std::nullopt;
    return nearestOnCurve(CurvePatches(c), ci, view, pixel, radiusPx, patches);
}

std::optional<CurveHit> nearestOnCurve(const CurvePatches& chain, int ci, const ViewTransform& view, glm::dvec2 pixel,
                                       double radiusPx, std::optional<std::span<const PatchRange>> patches) {
    const Curve& c = chain.curve();
    if (c.hidden) return std::nullopt;
    // Flattened in pixels, and only near the pixel: a piece whose control points all lie beyond one side of the pick
    // square (a clipped patch) is farther than the radius, as all of it is. The curve is streamed patch by patch, so
    // that a long curve costs a hull test per patch, not its whole flattening at the screen's tolerance.
    const AxisMap map = view.toPixels();
    const double reach = radiusPx + 1.0;
    const Box2 near{{pixel.x - reach, pixel.y - reach}, {pixel.x + reach, pixel.y + reach}};
    struct Segment {
        double ta, tb, d2;
    };
    std::vector<Segment> segs;
    double bestD2 = std::numeric_limits<double>::infinity();
    auto addPolyline = [&](std::span<const FlatVertex> poly) {
        for (size_t i = 0; i + 1 < poly.size(); ++i) {
            double along = 0;
            const double d2 = segmentDistance2(pixel, glm::dvec2(poly[i].p.x, poly[i].p.y),
                                               glm::dvec2(poly[i + 1].p.x, poly[i + 1].p.y), along);
            segs.push_back({poly[i].t, poly[i + 1].t, d2});
            bestD2 = std::min(bestD2, d2);
        }
    };
    const PatchFlattening how{kDefaultPixelTolerance, map, near};
    auto add = [&](const FlatPatch& p) {
        if (!p.clipped) addPolyline(p.vertices);
    };
    if (patches)
        for (const PatchRange& r : *patches) flattenPatches(chain, how, add, r.first, r.last);
    else
        flattenPatches(chain, how, add);
    // The curve is within 0.25 px of its polyline, so the nearest point of the curve lies on a piece whose segment
    // is within 0.5 px of the nearest segment: each such piece is searched on the true curve, by golden section
    // within its parameter interval (the distance is unimodal there at that tolerance), and the best wins.
    const double bestD = std::sqrt(bestD2);
    if (!(bestD <= radiusPx + 0.5)) return std::nullopt;
    const double candidateD2 = (bestD + 0.5) * (bestD + 0.5);
    auto dist2At = [&](double t) {
        const glm::dvec2 d = view.worldToPixel(curveEval(c, t)) - pixel;
        return glm::dot(d, d);
    };
    const double phi = (std::sqrt(5.0) - 1) / 2;
    const double span = std::max(1.0, curveDomain(c).t1 - curveDomain(c).t0);
    double t = 0.0, tD2 = std::numeric_limits<double>::infinity();
    auto offer = [&](double ct) {
        const double d2 = dist2At(ct);
        if (d2 < tD2) tD2 = d2, t = ct;
    };
    for (const Segment& sg : segs) {
        if (!(sg.d2 <= candidateD2)) continue;
        double lo = sg.ta, hi = sg.tb;
        offer(lo);
        offer(hi);
        double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
        double f1 = dist2At(x1), f2 = dist2At(x2);
        for (int it = 0; it < 200 && hi - lo > 1e-13 * span; ++it) {
            if (f1 < f2) {
                hi = x2, x2 = x1, f2 = f1;
                x1 = hi - phi * (hi - lo), f1 = dist2At(x1);
            } else {
                lo = x1, x1 = x2, f1 = f2;
                x2 = lo + phi * (hi - lo), f2 = dist2At(x2);
            }
        }
        offer(0.5 * (lo + hi));
    }
    const double d = std::sqrt(tD2);
    if (d > radiusPx) return std::nullopt;
    return CurveHit{ci, t, d, curveEval(c, t)};
}

std::optional<CurveHit> pickCurve(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 pixel,
                                  double radiusPx, int preferredCurve) {
    const int n = static_cast<int>(curves.size());
    if (preferredCurve >= 0 && preferredCurve < n)
        if (auto hit = nearestOnCurve(curves[preferredCurve], preferredCurve, view, pixel, radiusPx)) return hit;
    std::optional<CurveHit> best;
    for (int i = 0; i < n; ++i)
        if (auto hit = nearestOnCurve(curves[i], i, view, pixel, radiusPx))
            if (!best || hit->distancePx <= best->distancePx) best = hit;
    return best;
}

}  // namespace splinelab
