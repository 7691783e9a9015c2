// A curve of any kind of the lecture, and what every kind can do: validate, evaluate, sample, flatten,
// give its exact Bezier form, and convert to another kind.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "curves/flatten.hpp"
#include "curves/point.hpp"

namespace splinelab {

enum class CurveKind { Bezier, BezierSpline, Hermite, Quadratic, Parabola, Polynomial };

inline constexpr CurveKind kAllKinds[] = {CurveKind::Bezier,    CurveKind::BezierSpline, CurveKind::Hermite,
                                          CurveKind::Quadratic, CurveKind::Parabola,     CurveKind::Polynomial};

std::string_view kindName(CurveKind k);                       // "bezier", "bezier-spline", "hermite", ...
std::optional<CurveKind> kindFromName(std::string_view name);
bool isInterpolating(CurveKind k);                            // passes through its points (hermite, quadratic, parabola, polynomial)

struct Curve {
    std::string name;
    CurveKind kind = CurveKind::Bezier;
    int dim = 2;                                  // 2 or 3; 2D curves keep z = 0
    std::vector<Point> points;                    // knots or control points
    std::vector<std::optional<Point>> tangents;   // hermite only: empty, or one per knot (nullopt: default)
    bool closed = false;                          // hermite only
    bool hidden = false;                          // editor state, saved with the document
    bool operator==(const Curve&) const = default;
};

// The first reason the curve cannot be built, e.g. "bezier-spline needs 3k+1 points (k >= 1), got 5"; nullopt if valid.
std::optional<std::string> curveProblem(const Curve& c);

struct Domain {
    double t0 = 0, t1 = 1;
};
Domain curveDomain(const Curve& c);     // see the document format: [0,1], [0,k], [0,n], or [xmin,xmax]
Point curveEval(const Curve& c, double t);
Point curveDeriv(const Curve& c, double t);
std::vector<double> curveJoints(const Curve& c);  // parameters of the ends and every knot / patch joint, ascending

std::vector<Point> curveTangents(const Curve& c); // hermite: resolved gradients per knot; empty otherwise

// The exact Bezier form, piece by piece: piece j maps mu in [0,1] to t in [t0,t1].
struct BezierPiece {
    std::vector<Point> ctrl;
    double t0 = 0, t1 = 1;
};
std::vector<BezierPiece> curveBezierPieces(const Curve& c);

std::vector<FlatVertex> sampleCurve(const Curve& c, int n);  // n >= 2 evenly spaced parameters, ends included
std::vector<FlatVertex> flattenCurve(const Curve& c, double tol);

// The same shape as another kind, where an exact conversion exists (nullopt otherwise, with no change).
std::optional<Curve> convertKeepShape(const Curve& c, CurveKind target);
// The same points read as another kind (counts adjusted minimally so the result is valid).
Curve reinterpretKeepPoints(const Curve& c, CurveKind target);

}  // namespace splinelab
