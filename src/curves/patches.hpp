// A curve as a sequence of Bezier patches, the one home of what a patch is: how many a curve has, each one's control
// points and parameter interval, which patch holds a parameter, the joints between them, and a flattening streamed
// patch by patch with the clip rule. Export, drawing, picking and the editor ask here; none derives a patch itself.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "curves/axis_map.hpp"
#include "curves/bspline.hpp"
#include "curves/curve.hpp"
#include "curves/flatten.hpp"
#include "curves/point.hpp"

namespace splinelab {

// Patch j of a curve covers t in [t0, t1] of its domain as a Bezier of mu in [0, 1], t = t0 + (t1 - t0) mu, and the
// patches, end to end, are the curve exactly. Per kind:
//   bezier         1 patch: the curve itself, of any degree, on [0, 1]
//   bezier-spline  k cubics, patch j on [j, j+1]: points 3j .. 3j+3
//   hermite        n-1 cubics (n when closed), patch j on [j, j+1]: hermitePatchControls of knots j and j+1 (mod n)
//   quadratic      2 quadratics, on [0, 1/2] and [1/2, 1]: the middle knot is a joint
//   parabola       2 quadratics, between the knots in the order of x (t = x)
//   polynomial     n-1 pieces of degree n-1, one per knot interval [i/(n-1), (i+1)/(n-1)]
//   bspline        one piece of degree p per non-empty knot span [u_s, u_(s+1)] (BSplineSpans), from control points
//                  s-p .. s (homogeneous, with weights, for NURBS); uniform knots (default, closed): patch j on [j, j+1]
//   natural-cubic, catmull-rom   n-1 cubics (n when closed), patch j on [j, j+1]
// A new piecewise kind adds its row here (patchCount, CurvePatches) and every caller follows.

// The number of patches, in O(1) (0 when the curve has too few points for its kind).
size_t patchCount(const Curve& c);

// A patch and the local parameter mu in [0, 1] within it.
struct PatchAt {
    size_t index = 0;
    double mu = 0;
};

// The rule for `count` unit patches on [0, count] (the chains): t is clamped to the domain (NaN to 0), the patch is
// j = min(floor(t), count - 1), so that a joint t = j belongs to the patch it starts and the domain's end to the
// last one, and mu = t - j. count >= 1.
PatchAt unitPatchAt(double t, size_t count);

// True when CurvePatches derives each patch from a few points in O(degree^3) (the chains, catmull-rom, every bspline:
// uniform or its own knots, rational or not), so a patch costs the same in 10^3 or 10^6 points.
bool hasLocalPatches(const Curve& c);

// The patches of one curve. The curve must be valid (curveProblem empty) and outlive this view. O(1) to make for the
// chains, which hold their control points (or derive them in O(1) a patch); kinds whose patches come from one global
// form (quadratic, parabola, polynomial; a natural cubic's derivatives) compute them once here.
class CurvePatches {
public:
    explicit CurvePatches(const Curve& c);
    // A natural cubic's patches from derivatives kept by the caller (updateNaturalCubicDerivatives as its knots move),
    // in O(1): a view of *derivatives (size c.points.size()), which must outlive this object; c must be valid (its
    // caller checks, as for the chains). What is drawn while dragging; every other caller solves whole (above).
    CurvePatches(const Curve& c, const std::vector<Point>* derivatives);
    // A bspline with the spans of its knot vector made earlier (BSplineSpans; nullptr: made here): O(1), and the
    // caller vouches that c is valid and has the knots, degree and point count the spans were made for. Other
    // kinds ignore spans.
    CurvePatches(const Curve& c, std::shared_ptr<const BSplineSpans> spans);

    const Curve& curve() const { return *c_; }
    size_t count() const { return count_; }
    Domain interval(size_t j) const;  // patch j's [t0, t1]; j < count()
    int degree(size_t j) const;       // its control points minus one
    // Patch j's control points: a view into the curve (or into this object) where they are stored, else written to
    // scratch (whose capacity is reused: no allocation per patch in a loop). Valid until scratch or the curve changes.
    // Given weights, a rational patch's (NURBS) weights are written there, and it is cleared for a polynomial one.
    std::span<const Point> controls(size_t j, std::vector<Point>& scratch, std::vector<double>* weights = nullptr) const;
    BezierPiece patch(size_t j) const;  // the same, as a value
    // A bspline's: patch j's knot span s (control points s - p .. s, indices mod m when closed), and the spans.
    size_t knotSpan(size_t j) const { return spans_->span(j); }
    const std::shared_ptr<const BSplineSpans>& spans() const { return spans_; }

    // The patch holding curve parameter t, and mu within it: t clamped to the domain; a joint belongs to the patch
    // it starts, the end of the domain to the last patch (mu = 1). count() >= 1.
    PatchAt at(double t) const;
    // The patch that de Casteljau's construction shows at mu in [0, 1] over the whole curve: of k patches the one
    // holding mu k, that is unitPatchAt(mu k, k) (mu clamped). count() >= 1.
    PatchAt atConstructionMu(double mu) const;

    // The joints: count() + 1 of them, joint 0 the start of patch 0, joint i the end of patch i - 1 and the start
    // of patch i, joint count() the end of the last patch.
    size_t jointCount() const { return count_ ? count_ + 1 : 0; }
    double jointParameter(size_t i) const;
    Point jointPoint(size_t i) const;  // the curve's point there (a control point: the patches' ends are on it)
    bool closed() const;               // the last joint is the first one (a closed hermite)

private:
    const Curve* c_;
    size_t count_ = 0;
    std::vector<BezierPiece> pieces_;  // kinds with a global form only
    std::shared_ptr<const BSplineSpans> spans_;  // bspline only
    std::vector<Point> derivatives_;   // natural-cubic: the derivatives at the knots, from one solve
    const std::vector<Point>* kept_ = nullptr;  // natural-cubic: the caller's instead (a pointer: copies stay valid)
};

// Patches [first, last) of a curve.
struct PatchRange {
    size_t first = 0, last = 0;
    bool operator==(const PatchRange&) const = default;
};
// The patches whose control points change when points [first, last] of a valid curve move: a hermite knot's own
// two patches and its neighbours' (their central-difference gradients use it), patches i-2 .. i+1, wrapping round
// a closed curve, and the same for a catmull-rom knot (segment j uses knots j-1 .. j+2); a bezier-spline point's
// patch (a joint both of its own); a bspline control point i's knot spans i .. i + p (the support of N_i,p,
// [u_i, u_(i+p+1)]), those of them that are non-empty (uniform or its own knots, NURBS too; closed: wrapping); a
// natural cubic's patches first - 1 - W .. last + W (W = kNaturalCubicWindow, wrapping when closed): its change
// reaches the whole curve, decaying, but every other patch's control points move by at most kNaturalCubicFarChange
// / 3 (about 1e-22) times the largest move of a point (natural_cubic.hpp states the bound); every patch of the other
// kinds. At most two ranges, ascending; empty when the curve has no patches. A bspline with its own knots costs O(m)
// here (its spans are found); given its patches (their spans), O(log m).
std::vector<PatchRange> patchesTouchedBy(const Curve& c, size_t first, size_t last);
std::vector<PatchRange> patchesTouchedBy(const CurvePatches& patches, size_t first, size_t last);

// Where a valid curve depends on its point i (i < points.size()): the closure of the parameters t at which moving
// P_i moves C(t), the exact rule (patchesTouchedBy is the flattening's cautious one). Per kind:
//   bspline        the support of N_i,p, [u_i, u_(i+p+1)] within the domain (bsplinePointSupport: NURBS, custom and
//                  closed knots too)
//   bezier-spline  a joint 3j: patches j - 1 and j; a handle 3j + 1 or 3j + 2: patch j
//   hermite        patches i - 1 and i (its own), and i - 2 and i + 1 where the neighbour's gradient is the default
//                  one (a central or one-sided difference that uses P_i), wrapping round a closed curve
//   catmull-rom    segments i - 2 .. i + 1 (segment j is made of knots j - 1 .. j + 2, phantoms included), wrapping
//   the others     the whole domain (bezier, quadratic, parabola, polynomial; a natural cubic's change decays but
//                  reaches every piece)
// Ascending, disjoint ranges of positive length (a closed curve's may be two: [0, a] and [b, end]); empty when the
// curve does not depend on P_i at all (a bspline whose knots give N_i no room in the domain). O(1) but for the
// whole-domain kinds' curveDomain.
std::vector<Domain> curvePointSupport(const Curve& c, size_t i);
// The patches inside the ranges, one PatchRange per range that holds any (a support's ends are joints, so its
// patches are whole: a patch counts when its middle is in the range): what the influence layer strokes and counts
// ("4 of 9 spans"). O(patches inside) for the unit kinds, O(count) for the others.
std::vector<PatchRange> patchesWithin(const CurvePatches& patches, std::span<const Domain> ranges);

// A hermite curve's knot handles: hermiteHandle(knot, its resolved gradient), the outgoing one (the incoming one is
// hermiteHandle(knot, -gradient)). knotHandle is O(1) (knot < points.size()); knotHandles is every knot's, empty
// unless the curve is a hermite.
Point knotHandle(const Curve& c, size_t knot);
std::vector<Point> knotHandles(const Curve& c);

// The clip rule: true when every point lies beyond one and the same side of the box (x, y). A Bezier with these
// control points is then out of sight there (convex hull), and its flattening can be its chord.
bool allBeyondOneSide(std::span<const Point> pts, const Box2& box);

// How to flatten: within tol of the mapped curve (tol in mapped units, e.g. pixels), vertices mapped by map. With a
// clip box (mapped x, y), a patch whose mapped control points are allBeyondOneSide of it is not refined: its
// flattening is its chord, marked clipped, so that what is off screen costs nothing however far the curve swings.
struct PatchFlattening {
    double tol = kDefaultPixelTolerance;
    AxisMap map{};
    std::optional<Box2> clip;
};

// One patch's flattening: vertices on the mapped curve with their curve parameter, strictly increasing, from the
// patch's first joint to its last (both included, so consecutive patches repeat their shared joint).
struct FlatPatch {
    size_t index = 0;
    std::span<const FlatVertex> vertices;
    bool clipped = false;  // all control points beyond one side of the clip box: vertices are the chord
};

// Flattens patches of one curve one at a time, in any order, with its scratch kept between calls. Each patch is
// flattenBezier of its mapped control points (the clip rule first), except: a polynomial's vertices are moved onto
// its barycentric form (its Bezier form only rounds it), and a polynomial above kMaxPolynomialBezierDegree is
// flattened from barycentric evaluations checked on 15 interior samples per segment (a measured, not a proven bound:
// its Bezier form is too ill-conditioned to bound it), at most kMaxSampledFlattenVertices vertices per flattener.
class PatchFlattener {
public:
    PatchFlattener(const CurvePatches& patches, const PatchFlattening& how);
    FlatPatch flatten(size_t j);  // j < patches.count(); the span is valid until the next call

private:
    void flattenSampled(size_t j);
    const CurvePatches& patches_;
    PatchFlattening how_;
    bool sampled_ = false;
    size_t concatenated_ = 0;  // vertices flattened so far, joints counted once (for the sampled path's cap)
    std::vector<Point> ctrl_, mapped_;
    std::vector<double> weights_;  // a rational patch's
    std::vector<FlatVertex> out_;
};

// Streams patches [first, last) of the curve (last clamped to the count) to f(const FlatPatch&), in order.
template <class F>
void flattenPatches(const CurvePatches& patches, const PatchFlattening& how, F&& f, size_t first = 0,
                    size_t last = std::numeric_limits<size_t>::max()) {
    PatchFlattener flattener(patches, how);
    last = std::min(last, patches.count());
    for (size_t j = first; j < last; ++j) f(flattener.flatten(j));
}

}  // namespace splinelab
