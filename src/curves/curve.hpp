// A curve of any kind of the lecture, and what every kind can do: validate, evaluate, sample, flatten,
// give its exact Bezier form (patch by patch: patches.hpp), and convert to another kind.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "curves/axis_map.hpp"
#include "curves/flatten.hpp"
#include "curves/point.hpp"

namespace splinelab {

enum class CurveKind { Bezier, BezierSpline, Hermite, Quadratic, Parabola, Polynomial, BSpline, NaturalCubic, CatmullRom };
// The last kind: a new kind is added after it and becomes it (kind_facts.cpp's table has one row per value up to it).
inline constexpr CurveKind kLastKind = CurveKind::CatmullRom;

inline constexpr auto kAllKinds = [] {
    std::array<CurveKind, static_cast<size_t>(kLastKind) + 1> kinds{};
    for (size_t i = 0; i < kinds.size(); ++i) kinds[i] = static_cast<CurveKind>(i);
    return kinds;
}();

// The facts of each kind are one row of kind_facts.hpp; these three read it.
std::string_view kindName(CurveKind k);                       // "bezier", "bezier-spline", "hermite", ...
std::optional<CurveKind> kindFromName(std::string_view name);
bool isInterpolating(CurveKind k);  // passes through its points (hermite, quadratic, parabola, polynomial,
                                    // natural-cubic, catmull-rom); bezier, bezier-spline and bspline approximate
// A point of a curve of dimension dim: finite, and z = 0 when the curve is 2D.
bool isPointOfDim(const Point& p, int dim);

// How a bezier-spline joint's two handles follow each other when one is edited (joint_modes.hpp has the rules):
// corner: independently; smooth: collinear through the joint; symmetric: mirrored; auto: set from the neighbouring
// joints.
enum class JointMode : unsigned char { Corner, Smooth, Symmetric, Auto };

struct Curve {
    std::string name;
    CurveKind kind = CurveKind::Bezier;
    int dim = 2;                                  // 2 or 3; 2D curves keep z = 0
    std::vector<Point> points;                    // knots or control points
    std::vector<std::optional<Point>> tangents;   // hermite only: empty, or one per knot (nullopt: default)
    bool closed = false;                          // hermite, bspline (periodic uniform), natural-cubic, catmull-rom
    bool hidden = false;                          // editor state, saved with the document
    int degree = 3;                               // bspline only: p in 1..kMaxBSplineDegree
    std::vector<double> knots;                    // bspline only: empty (clamped uniform) or m + p + 1 values
    std::vector<double> weights;                  // bspline only: empty (non-rational) or one > 0 per point (NURBS)
    double alpha = 0.5;                           // catmull-rom only: 0 uniform, 0.5 centripetal, 1 chordal
    std::array<std::optional<Point>, 2> endTangents;  // natural-cubic only: a first derivative replaces that end's
                                                      // natural condition (nullopt: natural end)
    std::vector<JointMode> jointModes;            // bezier-spline only: empty (every joint a corner) or one per
                                                  // joint, k + 1 for k patches
    bool operator==(const Curve&) const = default;
};

// The first reason the curve cannot be built, e.g. "bezier-spline needs 3k+1 points (k >= 1), got 5"; nullopt if valid.
std::optional<std::string> curveProblem(const Curve& c);
// The same first problem with its place in the curve apart (place "knots[3]", message "decreases: ..."), so that a
// loader can name the place in its own terms; place is empty when the problem is the whole curve's (curveProblem
// is then the message; otherwise "place: message").
struct CurveIssue {
    std::string place;
    std::string message;
};
std::optional<CurveIssue> curveIssue(const Curve& c);

struct Domain {
    double t0 = 0, t1 = 1;
};
Domain curveDomain(const Curve& c);     // see the document format: [0,1], [0,k], [0,n], or [xmin,xmax]
Point curveEval(const Curve& c, double t);
Point curveDeriv(const Curve& c, double t);
// The parameters of the joints between the curve's patches (patches.hpp), the ends included, ascending.
std::vector<double> curveJoints(const Curve& c);

std::vector<Point> curveTangents(const Curve& c); // hermite: resolved gradients per knot; empty otherwise
Point curveTangentAt(const Curve& c, size_t knot);  // hermite: one knot's resolved gradient in O(1) (knot < points.size())

// The exact Bezier form, piece by piece: piece j maps mu in [0,1] to t in [t0,t1]. A rational piece (NURBS) has
// one positive weight per control point: P(mu) = sum B_i(mu) w_i ctrl_i / sum B_i(mu) w_i; ctrl are then the
// projected points, and the piece lies in their convex hull.
struct BezierPiece {
    std::vector<Point> ctrl;
    double t0 = 0, t1 = 1;
    std::vector<double> weights{};  // empty: a polynomial piece
};
std::vector<BezierPiece> curveBezierPieces(const Curve& c);

std::vector<FlatVertex> sampleCurve(const Curve& c, int n);  // n >= 2 evenly spaced parameters, ends included

// Limits past which a curve is refused with a message rather than computed badly.
inline constexpr size_t kMaxPolynomialKnots = 64;     // degree 63: beyond, equispaced interpolation cannot be computed
                                                      // usefully (Lebesgue constant > 10^16)
inline constexpr size_t kMaxBezierPoints = 1025;      // degree 1024: binomials stay finite
inline constexpr int kMaxPolynomialBezierDegree = 20; // above it the Bezier form loses digits: sampled (patches.hpp)
inline constexpr int kMaxBSplineDegree = 20;          // the same limit for a bspline's Bezier pieces

// Flattening: every point of the curve lies within tol of the polyline segment that stands for it; vertices
// are on the curve with their parameter; the ends and every joint (curveJoints) are vertices. The patches'
// flattenings (PatchFlattener in patches.hpp) end to end, each joint once.
std::vector<FlatVertex> flattenCurve(const Curve& c, double tol);
// The same for the mapped curve (tol in mapped units, e.g. pixels); vertices are mapped points. With a clip box
// (mapped x, y), a patch provably outside it (every control point beyond one side) is its chord, not refined.
std::vector<FlatVertex> flattenCurveMapped(const Curve& c, double tol, const AxisMap& map,
                                           const std::optional<Box2>& clip = std::nullopt);
inline constexpr size_t kMaxSampledFlattenVertices = size_t(1) << 18;  // per curve, the sampled polynomial path

// In convert.cpp:
// The same shape as another kind, where an exact conversion exists; otherwise no curve and the reason, one line
// for a user ("cannot keep the shape as a hermite curve: a catmull-rom with alpha > 0 has ..."). Exact (to
// rounding) for: any kind to itself; bezier-spline <-> bspline of degree 3 (knots of multiplicity 3 one way, the
// Bezier pieces of the knot spans the other); a non-rational bspline of degree <= 3 (elevated pieces), a
// natural-cubic, a catmull-rom (any alpha) or a hermite -> bezier-spline; natural-cubic -> hermite (explicit
// gradients); catmull-rom alpha 0 -> hermite; any one-piece curve (a bezier) -> bspline of its degree with Bezier
// knots on its own domain; any cubic chain -> bspline (multiplicity 3), natural-cubic or catmull-rom where its
// pieces are exactly those of one; and the lecture's kinds among themselves as before. A closed curve stays closed
// where the target has a closed form that holds it, and becomes a chain whose last joint is its first otherwise.
struct ShapeConversion {
    std::optional<Curve> curve;
    std::string reason;  // why not, when curve is empty
};
ShapeConversion convertKeepingShape(const Curve& c, CurveKind target);
std::optional<Curve> convertKeepShape(const Curve& c, CurveKind target);  // convertKeepingShape(c, target).curve
// The same points read as another kind, counts adjusted minimally so the result is valid: where the target needs
// more points (a bezier-spline 3k + 1 >= 4, a bspline of degree 3 four, a quadratic or parabola three, any kind
// two), they are added on the last leg P[n-2] P[n-1], the k-th at 1 - 2^-k of the way (1/2, 3/4, ...), the last
// point staying last; a quadratic or parabola from more than three keeps P0, P[n/2] and P[n-1]. `change` says
// which, for a user ("added 2 points on the last leg, P0 to P1, at 1/2 and 3/4 of the way (P1 is now P3)");
// empty when the points are the curve's own.
struct KeptPoints {
    Curve curve;
    std::string change;
};
KeptPoints reinterpretKeepingPoints(const Curve& c, CurveKind target);
Curve reinterpretKeepPoints(const Curve& c, CurveKind target);  // reinterpretKeepingPoints(c, target).curve

}  // namespace splinelab
