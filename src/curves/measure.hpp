// What a curve measures: arc length (and its inverse), the tight bounding box, extrema, inflections, the
// continuity of its joints and its largest curvature, for every kind through its exact Bezier pieces.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "curves/arc_length.hpp"
#include "curves/curve.hpp"
#include "curves/pieced_curve.hpp"
#include "curves/point.hpp"

namespace splinelab {

struct Bounds3 {
    Point min{0.0}, max{0.0};
};
// The tight axis-aligned box of the curve itself: its ends, every piece's ends and the roots of each coordinate's
// derivative. 2D curves have z = 0.
Bounds3 curveBounds(const PiecedCurve& pc);

struct Extremum {
    double t;
    int axis;      // 0 x, 1 y, 2 z
    bool maximum;  // a maximum of that coordinate (else a minimum)
    Point point;
};
// Local extrema of one coordinate strictly inside the domain: a root of its derivative where the sign changes, or a
// piece boundary where the one-sided derivatives have opposite signs. Sorted by t, then axis.
std::vector<Extremum> curveExtrema(const PiecedCurve& pc);

struct Inflection {
    double t;
    Point point;
};
// 2D only (empty in 3D): where the signed curvature changes sign, from the sign of C' x C'' (for a rational piece
// the determinant of the homogeneous point and its two derivatives, of the same sign). A piece whose C' x C'' is
// zero up to rounding (straight) has none.
std::vector<Inflection> curveInflections(const PiecedCurve& pc);

// Continuity of a joint: parametric Ck, the highest k up to the pieces' degree (at least 2: two lines meeting
// C1 are C2) at which the one-sided derivatives in t agree up to order k: orders 1 and 2 to kJointRelTol of the
// curve's bounding-box diagonal, higher orders to kJointRelTol of a bound on their terms; geometric G0..G2 (unit
// tangents agree to kJointRelTol; for G2 the curvature vectors too, to kJointRelTol of the larger), and Gk = Ck
// above that (Ck at non-zero speed is Gk). -1 when even the positions differ.
inline constexpr double kJointRelTol = 1e-9;
struct JointContinuity {
    double t;
    Point point;
    int parametric;  // 0 .. max(2, degree): a degree-4 bspline's simple knot is C3
    int geometric;   // 0, 1, 2, and the parametric class above 2
};
std::string continuityName(int parametric);  // "C0", "C1", "C2", "C3", ...; "none" for -1
std::string geometricName(int geometric);    // "G0", "G1", "G2", "G3", ...; "none" for -1
// Every interior joint of a jointed curve in order, and for a closed curve its closing knot first, at the start of
// the domain.
std::vector<JointContinuity> curveJointContinuity(const PiecedCurve& pc);

struct CurvatureMax {
    double curvature;  // max |curvature| over the domain (one-sided limits at joints)
    double t;
};
// nullopt at a cusp (the speed vanishes somewhere: the curvature is unbounded there). Candidates: the pieces'
// ends, the speed's stationary points, and the local maxima of 16 (or 4 x degree) + 1 samples per piece, each refined by golden
// section between its neighbouring samples.
std::optional<CurvatureMax> curveMaxCurvature(const PiecedCurve& pc);

// The signed curvature of the (x, y) projection at a jet: (x'y'' - y'x'') / |(x', y')|^3, positive where the curve
// turns counter-clockwise (y up). For a 2D curve its curvature; for a 3D curve that of the drawn projection. NaN
// where the projection's speed is zero.
double signedPlanarCurvature(const Jet& j);

// A curvature comb's samples (the projection's, as signedPlanarCurvature): each piece at perPiece + 1 evenly spaced
// mu, ends included, so that a joint has both one-sided values; when that would exceed maxSamples, maxSamples evenly
// spaced t over the whole domain instead. Samples at zero speed are left out. `run` numbers the unbroken runs (a
// piece each, or one run in the second case): a comb's envelope joins samples of the same run only.
struct CurvatureSample {
    double t;
    Point point;
    Point normal;      // the unit left normal (-y', x') / |(x', y')| of the projection
    double curvature;  // signed, as signedPlanarCurvature
    size_t run;
};
std::vector<CurvatureSample> curvatureCombSamples(const PiecedCurve& pc, int perPiece, size_t maxSamples);

// The curve at one parameter t (clamped to the domain), as the editor's readout shows it: the point, the unit
// tangent (zero where the speed vanishes), the curvature (2D: signed, positive where the curve turns left; 3D:
// |C' x C''| / |C'|^3; NaN where the speed vanishes) and the arc length from the start of the domain (`length`'s
// accuracy, kArcLengthRelTol). At a joint the values are those of the piece that starts there (the domain's end:
// of the last piece).
struct CurvePointFacts {
    double t = 0;
    Point point{0.0};
    Point tangent{0.0};
    double curvature = 0;
    double arcLength = 0;
};
CurvePointFacts curveFactsAt(const PiecedCurve& pc, const ArcLength& length, double t);

// Everything at once, as `splinelab measure` reports it.
struct CurveMeasurements {
    Domain domain;
    double length = 0;
    Bounds3 bounds;
    std::vector<Extremum> extrema;
    std::vector<Inflection> inflections;
    std::vector<JointContinuity> joints;
    std::optional<CurvatureMax> curvature;
};
CurveMeasurements measureCurve(const Curve& c);

}  // namespace splinelab
