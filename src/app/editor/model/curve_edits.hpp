// Edits of one curve as pure functions: insert a point without changing the shape, append, delete, move.
// Each returns a valid curve or a message saying why it refuses; none changes its argument.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "curves/curve.hpp"
#include "scene/point_ref.hpp"

namespace splinelab {

struct CurveEditResult {
    std::optional<Curve> curve;  // nullopt: refused, see message
    std::string message;         // what happened or why not, for the status line
    int newIndex = -1;           // the point that was added (to select it), -1 when none
    // An insertion that cannot keep the shape exactly (hermite): how far the new curve strays from the old one,
    // in world units (the larger of the two one-sided distances between the split patch and the new two patches,
    // measured on dense samples). nullopt when the shape is kept exactly or the change is not measured.
    std::optional<double> shapeChange;
};

// One place of a curve's arrays replaced: points[at, at + removed) by inserted, and the same for the data that
// goes with them. What an undo step keeps of an insertion or deletion instead of two copies of the curve.
template <class T>
struct SpliceRun {
    std::size_t at = 0;
    std::vector<T> removed, inserted;
    bool operator==(const SpliceRun&) const = default;
};
struct PointSplice {
    SpliceRun<Point> points;
    // Gradients (hermite) in the array of one entry per point that an empty `tangents` stands for (nullopt:
    // default); stored{Before,After}: whether the curve keeps a tangents array before and after the edit.
    SpliceRun<std::optional<Point>> tangents;
    bool tangentsStoredBefore = false, tangentsStoredAfter = false;
    SpliceRun<double> weights, knots;     // bspline: indices into weights and knots
    SpliceRun<JointMode> jointModes;      // bezier-spline: indices into jointModes
    // The curve has no modes before the edit (every joint a corner): forwards they are allocated, all corners, before
    // the run applies; backwards emptied again after it (O(1) in the history for a long chain's first mode).
    bool jointModesAllocated = false;
    bool operator==(const PointSplice&) const = default;
    std::ptrdiff_t pointDelta() const {
        return static_cast<std::ptrdiff_t>(points.inserted.size()) - static_cast<std::ptrdiff_t>(points.removed.size());
    }
};
// Applies the splice forwards (removed -> inserted) or backwards to the curve it was made for, in O(entries
// changed + the arrays' move behind them); the curve must be the one it fits (asserted).
void applySplice(Curve& c, const PointSplice& s, bool forward);
// The splice that turns a into b (same kind and settings, other arrays differing in one place at most): common
// prefix and suffix left out. O(size), for edits that are computed on a copy.
std::optional<PointSplice> spliceBetween(const Curve& a, const Curve& b);

// An insertion or deletion as a splice: what insertPointAt / deletePoints make, without copying the curve. For
// the long chains (hermite, bezier-spline of more than kSpliceDirectMinPoints points) it is computed in O(1) from
// the patch concerned (the curve must be valid, as every curve in the editor is); for the others it is the
// spliceBetween of the full edit, or (a cubic bezier that becomes a bezier-spline) the whole new curve. Neither
// when refused (message says why).
struct CurveSpliceResult {
    std::optional<PointSplice> splice;
    std::optional<Curve> curve;  // the edit is not a splice: the new curve
    std::string message;
    int newIndex = -1;
    std::optional<double> shapeChange;
};
inline constexpr std::size_t kSpliceDirectMinPoints = 64;
CurveSpliceResult insertSpliceAt(const Curve& c, double t, std::optional<Point> clicked = std::nullopt);
CurveSpliceResult deleteSplice(const Curve& c, std::span<const int> points, std::span<const int> handles);

// Inserts a point at parameter t of the curve's domain (clicked: where the user clicked, in world units; by
// default the curve's point at t):
// - bezier-spline: the patch holding t split there by de Casteljau (3 more points, the same curve exactly, the
//   new joint at P(t));
// - bezier of 4 points (cubic): the same split, and the curve becomes a two-patch bezier-spline;
// - bezier of another degree: a control point inserted into the polygon edge nearest to clicked, at the foot
//   of the perpendicular (the polygon keeps its path, the curve changes; raiseDegree keeps the shape);
// - hermite: a new knot P(t), the neighbouring knots' gradients frozen (explicit) so every other patch stays
//   exactly as it was; the new knot's gradient minimises the squared distance to the old patch (a single
//   gradient per knot cannot reproduce both halves exactly unless the split is at an end), and shapeChange
//   says how far the split patch moved;
// - polynomial: a new knot P(t) between its neighbours; the curve passes through all old knots and the new
//   one but is another polynomial (of one degree more);
// - quadratic, parabola: refused (exactly 3 points).
CurveEditResult insertPointAt(const Curve& c, double t, std::optional<Point> clicked = std::nullopt);

// Degree elevation of a bezier: one more control point, the same curve exactly (refused for other kinds).
CurveEditResult raiseDegree(const Curve& c);

// Appends a point at the end (double-click on empty canvas): bezier, polynomial, hermite get one more
// point; bezier-spline gets a patch whose first handle continues the last one smoothly; quadratic and
// parabola refuse.
CurveEditResult appendPoint(const Curve& c, const Point& p);

// Deletes points (indices into points) and resets handles (knot indices whose explicit gradient goes back
// to the default). A bezier-spline joint takes its two handles with it (the patches around it merge into the one
// cubic that fits them best along their outer handles' directions, fitCubicToChain: those two handles are refitted,
// and shapeChange says how far the curve moved); a bezier-spline handle alone cannot go. Refuses when the result would be invalid (a parabola keeps 3 points).
CurveEditResult deletePoints(const Curve& c, std::span<const int> points, std::span<const int> handles);

// The world position of a pickable point: points[index], or the knot's gradient handle (knotHandle).
Point pointPosition(const Curve& c, const PointRef& ref);
// Moves one point to a world position (2D curves keep z = 0). A handle move makes that knot's gradient
// explicit (gradientFromHandle). No validity check: see curveProblem.
void setPointPosition(Curve& c, const PointRef& ref, const Point& position);

// The Hermite patch pieces of the insertion (exposed for tests): the squared-error minimising gradient at
// the new knot of patch (p0, t0, p1, t1) split at s in (0, 1), measured at `samples` points per half.
Point bestSplitGradient(const Point& p0, const Point& t0, const Point& p1, const Point& t1, double s,
                        int samples = 64);

double weightOf(const Curve& c, size_t index);  // a bspline control point's weight: 1 without weights

}  // namespace splinelab
