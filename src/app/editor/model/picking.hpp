// What is under the mouse: the nearest point within a radius (the selected curve's first), or the nearest
// place on a curve. Works in pixels through the same ViewTransform the renderer draws with.
#pragma once

#include <optional>
#include <span>

#include <glm/vec2.hpp>

#include "curves/curve.hpp"
#include "curves/patches.hpp"
#include "render/view_transform.hpp"
#include "scene/point_ref.hpp"

namespace splinelab {

struct PickOptions {
    double radiusPx = 8;      // a point is picked when its centre is at most this far from the cursor
    int preferredCurve = -1;  // the selected curve: its points win over other curves' points within the radius
    bool points = true;       // knots and control points are pickable (the points layer is shown)
    bool handles = true;      // Hermite gradient handles are pickable (the tangents layer is shown)
};

// The nearest pickable point of a visible (not hidden) curve within the radius; the preferred curve's
// nearest when it has one within the radius. Ties go to the later curve (drawn on top), and a knot wins
// over its own handle at equal distance.
std::optional<PointRef> pickPoint(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 pixel,
                                  const PickOptions& options);

struct CurveHit {
    int curve = -1;
    double t = 0;             // the parameter of the nearest point on the curve
    double distancePx = 0;
    Point position{0.0};      // curveEval(curve, t)
};
// The nearest point on any visible curve within radiusPx (the preferred curve first, as above). The
// parameter is refined on the true curve (not just its polyline) to 1e-12 of the domain.
std::optional<CurveHit> pickCurve(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 pixel,
                                  double radiusPx, int preferredCurve = -1);
// pickCurve's search on curve ci alone (nullopt if it is hidden or invalid, or nothing is within radiusPx). With
// patches, only those are searched, and the caller vouches that the curve is valid and that no other patch can
// come within radiusPx + 1 px of the pixel (PointIndex::pickCurve: the patches of chunks whose bounds reach it).
std::optional<CurveHit> nearestOnCurve(const Curve& c, int ci, const ViewTransform& view, glm::dvec2 pixel,
                                       double radiusPx, std::optional<std::span<const PatchRange>> patches = std::nullopt);
// The same on the curve of `patches` (made by the caller, e.g. with a bspline's kept spans), which must be valid.
std::optional<CurveHit> nearestOnCurve(const CurvePatches& patches, int ci, const ViewTransform& view, glm::dvec2 pixel,
                                       double radiusPx, std::optional<std::span<const PatchRange>> ranges);

}  // namespace splinelab
