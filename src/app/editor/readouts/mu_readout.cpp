// The mu panel's numbers per kind, asked of src/curves, and the knot vector's edits (one undo step each).
#include "editor/readouts/mu_readout.hpp"

#include <algorithm>
#include <cmath>

#include "curves/bezier.hpp"
#include "curves/bspline.hpp"
#include "curves/catmull_rom.hpp"
#include "curves/hermite.hpp"
#include "curves/kind_facts.hpp"
#include "curves/natural_cubic.hpp"
#include "curves/patches.hpp"
#include "io/number_format.hpp"
#include "render/scene_geometry.hpp"
#include "editor/edits/edits.hpp"

namespace splinelab {

namespace {

// The segment of a hermite, natural-cubic or catmull-rom curve at t: its ends and their derivatives in t.
void hermiteSegment(const Curve& c, double t, MuReadout& r) {
    const CurvePatches patches(c);
    const PatchAt at = patches.at(t);
    r.patch = at.index;
    r.patchCount = patches.count();
    r.localMu = at.mu;
    const size_t n = c.points.size(), j = at.index, k = (j + 1) % n;
    Point d0(0.0), d1(0.0);
    switch (c.kind) {
        case CurveKind::Hermite:
            d0 = curveTangentAt(c, j);
            d1 = curveTangentAt(c, k);
            break;
        case CurveKind::NaturalCubic:
            d0 = naturalCubicDerivativeAt(c, j);
            d1 = naturalCubicDerivativeAt(c, k);
            break;
        case CurveKind::CatmullRom: {
            const std::array<Point, 2> d = catmullRomEndDerivatives(c, j);
            d0 = d[0];
            d1 = d[1];
            break;
        }
        // Not cubic Hermite segments: muReadout does not ask.
        case CurveKind::Bezier:
        case CurveKind::BezierSpline:
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
        case CurveKind::Polynomial:
        case CurveKind::BSpline: break;
    }
    r.geometry = {c.points[j], d0, c.points[k], d1};
    r.indices = {j, j, k, k};
    const std::array<double, 4> h = hermiteBasis(at.mu);
    r.values.assign(h.begin(), h.end());
    const CubicCoeffs a = hermitePatchCoeffs(r.geometry[0], r.geometry[1], r.geometry[2], r.geometry[3]);
    r.coeffs = {a.a0, a.a1, a.a2, a.a3};
}

}  // namespace

std::optional<MuReadout> muReadout(const Curve& c, double mu) {
    if (curveProblem(c) || c.points.empty()) return std::nullopt;
    MuReadout r;
    r.t = curveParameterAtMu(c, mu);
    r.point = curveEval(c, r.t);
    switch (c.kind) {
        case CurveKind::Bezier:
        case CurveKind::BezierSpline: {
            r.basis = MuBasis::Bernstein;
            const CurvePatches patches(c);
            const PatchAt at = patches.atConstructionMu(std::clamp(std::isnan(mu) ? 0.0 : mu, 0.0, 1.0));
            r.patch = at.index;
            r.patchCount = patches.count();
            r.localMu = at.mu;
            r.geometry = patches.patch(at.index).ctrl;
            r.degree = static_cast<int>(r.geometry.size()) - 1;
            r.values = bernsteinWeights(r.degree, at.mu);
            const size_t first = 3 * at.index;  // patch j of a bezier-spline starts at point 3j; a bezier is patch 0
            for (size_t i = 0; i < r.geometry.size(); ++i) r.indices.push_back(first + i);
            break;
        }
        case CurveKind::Hermite:
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom:
            r.basis = MuBasis::Hermite;
            r.degree = 3;
            hermiteSegment(c, r.t, r);
            break;
        case CurveKind::Polynomial:
            r.basis = MuBasis::Lagrange;
            r.degree = static_cast<int>(c.points.size()) - 1;
            r.localMu = r.t;
            r.values = lagrangeBasis(r.degree, r.t);
            r.geometry = c.points;
            for (size_t i = 0; i < c.points.size(); ++i) r.indices.push_back(i);
            break;
        case CurveKind::Quadratic: {
            r.basis = MuBasis::Quadratic;
            r.degree = 2;
            const QuadraticCoeffs q = quadraticThrough(c.points[0], c.points[1], c.points[2]);
            r.coeffs = {q.a0, q.a1, q.a2, Point(0.0)};
            r.geometry = {c.points[0], c.points[1], c.points[2]};
            break;
        }
        case CurveKind::Parabola: {
            r.basis = MuBasis::Parabola;
            r.degree = 2;
            const std::optional<ParabolaCoeffs> p = parabolaThrough(c.points[0], c.points[1], c.points[2]);
            if (!p) return std::nullopt;
            r.parabola = *p;
            r.geometry = {c.points[0], c.points[1], c.points[2]};
            break;
        }
        case CurveKind::BSpline: {
            r.basis = MuBasis::BSpline;
            r.degree = c.degree;
            r.knots = bsplineKnots(c);
            const BSplineBasis b = bsplineBasis(c, r.t);
            r.span = b.span;
            r.firstBasis = b.span - static_cast<size_t>(c.degree);
            r.values = b.values;
            const size_t m = c.points.size();
            for (size_t k = 0; k < b.values.size(); ++k) {
                const size_t i = (b.firstPoint + k) % m;
                r.indices.push_back(i);
                r.geometry.push_back(c.points[i]);
                if (!c.weights.empty()) r.weights.push_back(c.weights[i]);
            }
            break;
        }
    }
    return r;
}

double readingScale(std::span<const Point> pts) {
    double s = 0;
    for (const Point& p : pts) s = std::max({s, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return std::isfinite(s) && s > 0 ? s : 1.0;
}

double readingScale(std::span<const double> values) {
    double s = 0;
    for (double v : values) s = std::max(s, std::abs(v));
    return std::isfinite(s) && s > 0 ? s : 1.0;
}

// ---------------------------------------------------------------------------------------------------------
// The knot vector of an open bspline, edited
// ---------------------------------------------------------------------------------------------------------

KnotMove moveKnot(const Curve& c, size_t i, double u) {
    KnotMove r;
    if (!hasKnotVector(c.kind)) {
        r.reason = "only a bspline has a knot vector";
        return r;
    }
    if (c.closed) {
        r.reason = "a closed bspline's knots are the periodic uniform ones: open it to edit them";
        return r;
    }
    std::vector<double> knots = bsplineKnots(c);
    if (i >= knots.size()) {
        r.reason = "no knot " + std::to_string(i);
        return r;
    }
    if (!std::isfinite(u)) {
        r.reason = "a knot must be a finite number";
        return r;
    }
    if (i > 0) u = std::max(u, knots[i - 1]);
    if (i + 1 < knots.size()) u = std::min(u, knots[i + 1]);
    r.value = u;
    knots[i] = u;
    Curve moved = c;
    moved.knots = knots;
    if (const std::optional<CurveIssue> issue = bsplineIssue(moved)) {
        r.reason = "knot " + std::to_string(i) + " cannot go to " + formatShortest(u) + ": " + issue->message;
        return r;
    }
    r.knots = std::move(knots);
    return r;
}

bool setKnot(EditorState& s, int curve, size_t i, double u) {
    if (curve < 0 || curve >= static_cast<int>(s.doc.curves.size())) return false;
    const Curve& c = s.doc.curves[static_cast<size_t>(curve)];
    KnotMove m = moveKnot(c, i, u);
    if (!m.knots) {
        setStatus(s, m.reason, true);
        return false;
    }
    Curve after = c;
    after.knots = std::move(*m.knots);
    if (after == c) return false;
    if (!replaceCurve(s, curve, std::move(after), "edit a knot")) return false;
    setStatus(s, "knot " + std::to_string(i) + " = " + formatShortest(m.value));
    return true;
}

std::optional<KnotDrag> beginKnotDrag(const EditorState& s, int curve, size_t knot) {
    if (curve < 0 || curve >= static_cast<int>(s.doc.curves.size())) return std::nullopt;
    const Curve& c = s.doc.curves[static_cast<size_t>(curve)];
    if (!hasKnotVector(c.kind) || c.closed || curveProblem(c) || knot >= bsplineKnots(c).size()) return std::nullopt;
    return KnotDrag{curve, knot, c};
}

bool dragKnotTo(EditorState& s, const KnotDrag& d, double u) {
    if (d.curve < 0 || d.curve >= static_cast<int>(s.doc.curves.size())) return false;
    Curve& c = s.doc.curves[static_cast<size_t>(d.curve)];
    if (!hasKnotVector(c.kind)) return false;
    KnotMove m = moveKnot(c, d.knot, u);
    if (!m.knots) {
        setStatus(s, m.reason, true);
        return false;
    }
    if (*m.knots == bsplineKnots(c)) return false;
    c.knots = std::move(*m.knots);
    noteEdit(s, {SceneEdit::Kind::Curve, d.curve, 0, -1});
    setStatus(s, "knot " + std::to_string(d.knot) + " = " + formatForReading(m.value, readingScale(c.knots), 5));
    return true;
}

bool endKnotDrag(EditorState& s, const KnotDrag& d) {
    if (d.curve < 0 || d.curve >= static_cast<int>(s.doc.curves.size())) return false;
    Curve& c = s.doc.curves[static_cast<size_t>(d.curve)];
    if (!hasKnotVector(c.kind) || c == d.before) return false;
    Curve after = c;
    if (d.before.knots.empty() && after.knots == bsplineKnots(d.before)) after.knots.clear();  // back to the default
    c = d.before;  // the step is recorded from where the drag began
    noteEdit(s, {SceneEdit::Kind::Curve, d.curve, 0, -1});
    return replaceCurve(s, d.curve, std::move(after), "drag a knot");
}

}  // namespace splinelab
