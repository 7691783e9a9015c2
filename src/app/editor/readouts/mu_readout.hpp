// What the mu panel shows of a curve at mu, per kind, as numbers (every one from src/curves), and the edits of a
// bspline's knot vector that the panel's knot ruler and knot table make. No Dear ImGui here: tests read the same
// numbers the panel prints.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "curves/curve.hpp"
#include "curves/interpolate.hpp"
#include "editor/model/editor_state.hpp"

namespace splinelab {

// Which basis the panel shows: the weights that make the point at mu out of the curve's points.
enum class MuBasis {
    Bernstein,  // bezier, bezier-spline: B_i,n(mu) of the patch at mu, weighing its control points
    Hermite,    // hermite, natural-cubic, catmull-rom: h_0..h_3(mu) of the segment at mu, weighing
                // (P_j, P'_j, P_j+1, P'_j+1); with the matrix form a = H^-1 G
    Lagrange,   // polynomial: L_i(mu) of the nodes i/n, weighing the knots
    Quadratic,  // quadratic: P(mu) = a2 mu^2 + a1 mu + a0 (points)
    Parabola,   // parabola: y = a2 x^2 + a1 x + a0 (numbers)
    BSpline,    // bspline, NURBS: the p + 1 basis functions N_i,p(t) that are active at t
};

struct MuReadout {
    MuBasis basis = MuBasis::Bernstein;
    double t = 0;           // the curve parameter at mu (its kind's mu -> t: curveParameterAtMu)
    Point point;            // the curve there
    size_t patch = 0;       // Bernstein, Hermite: the patch (segment) at mu, of patchCount
    size_t patchCount = 0;
    double localMu = 0;     // Bernstein, Hermite: mu within that patch; Lagrange: the polynomial's own parameter
    int degree = 0;         // of the patch (Bernstein), of the polynomial (Lagrange), p (BSpline)
    std::vector<double> values;   // the basis at mu, in the order of geometry
    std::vector<Point> geometry;  // what the values weigh (Bernstein: control points; Hermite: P_j, P'_j, P_j+1,
                                  // P'_j+1; Lagrange: knots; BSpline: the active control points, projected)
    std::vector<size_t> indices;  // geometry[k] is the curve's point indices[k] (Bernstein, Lagrange, BSpline)
    std::array<Point, 4> coeffs{};  // Hermite: a0..a3 = H^-1 G; Quadratic: a0, a1, a2
    ParabolaCoeffs parabola{0, 0, 0};  // Parabola
    // BSpline
    std::vector<double> knots;     // the knot vector in use (bsplineKnots)
    size_t span = 0;               // u_span <= t < u_span+1
    size_t firstBasis = 0;         // values[k] is N_(firstBasis + k),p(t)
    std::vector<double> weights;   // NURBS: the active points' weights (empty: non-rational)
};

// What the panel shows; nullopt for an invalid curve.
std::optional<MuReadout> muReadout(const Curve& c, double mu);
// The magnitude of a set of numbers for formatForReading: their largest absolute value (coordinates included), 1 if
// all are zero.
double readingScale(std::span<const Point> pts);
double readingScale(std::span<const double> values);

// ---------------------------------------------------------------------------------------------------------
// The knot vector of an open bspline, edited
// ---------------------------------------------------------------------------------------------------------

// Knot i moved to u: u is kept between its neighbours' values (the vector stays non-decreasing), and the result must
// satisfy the document's rules (an interior value at most p times, an end value at most p + 1 times, a non-empty
// domain), else no knots and the reason. A closed (periodic uniform) bspline has no knots to move.
struct KnotMove {
    std::optional<std::vector<double>> knots;
    double value = 0;    // where knot i went (u, kept between its neighbours)
    std::string reason;  // why not, when knots is empty
};
KnotMove moveKnot(const Curve& c, size_t i, double u);

// A knot typed into the table: one undo step, refused with the reason in the status.
bool setKnot(EditorState& s, int curve, size_t i, double u);
// A knot dragged along the ruler: every step is applied at once with no history step, and the drag as a whole is
// one undo step when it ends (nothing when the knot came back). A step that moveKnot refuses leaves the knot at its
// last valid place and says why in the status.
struct KnotDrag {
    int curve = -1;
    size_t knot = 0;
    Curve before;
};
std::optional<KnotDrag> beginKnotDrag(const EditorState& s, int curve, size_t knot);
bool dragKnotTo(EditorState& s, const KnotDrag& d, double u);
bool endKnotDrag(EditorState& s, const KnotDrag& d);

}  // namespace splinelab
