// What every kind of curve is: its name, validation, domain, evaluation, derivative and sampling (its patches are in
// patches.cpp, the conversions between kinds in convert.cpp).
#include "curves/curve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "curves/bezier.hpp"
#include "curves/bspline.hpp"
#include "curves/catmull_rom.hpp"
#include "curves/cubic.hpp"
#include "curves/hermite.hpp"
#include "curves/interpolate.hpp"
#include "curves/kind_facts.hpp"
#include "curves/patches.hpp"
#include "curves/natural_cubic.hpp"
#include "curves/rational.hpp"

namespace splinelab {

std::string_view kindName(CurveKind k) { return kindFacts(k).name; }

std::optional<CurveKind> kindFromName(std::string_view name) {
    for (const KindFacts& f : allKindFacts())
        if (f.name == name) return f.kind;
    return std::nullopt;
}

bool isInterpolating(CurveKind k) { return kindFacts(k).group == CurveGroup::Interpolating; }

bool isPointOfDim(const Point& p, int dim) { return isFinitePoint(p) && (dim != 2 || p.z == 0.0); }

namespace {

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// The spline families' own rules (their files hold them), then the fields that belong to one kind only.
std::optional<CurveIssue> familyIssue(const Curve& c) {
    if (const auto rules = kindFacts(c.kind).ownRules)
        if (auto i = rules(c)) return i;
    // The fields of the keys one kind owns, set on another kind.
    const auto foreign = [&](const char* key, bool set) -> std::optional<CurveIssue> {
        if (!set || keyOwner(key) == c.kind) return std::nullopt;
        return CurveIssue{key, keyRefusal(key)};
    };
    for (auto i : {foreign("degree", c.degree != 3), foreign("knots", !c.knots.empty()),
                   foreign("weights", !c.weights.empty()), foreign("alpha", c.alpha != 0.5),
                   foreign("end_tangents", c.endTangents[0] || c.endTangents[1])})
        if (i) return i;
    return std::nullopt;
}

// The count rule in this layer's words: " needs at least 2 points", " needs 3k+1 points (k >= 1)".
std::string countRuleText(const PointCount& r) {
    if (r.max == r.min) return " needs exactly " + std::to_string(r.min) + " points";
    if (r.step > 1)
        return " needs " + std::to_string(r.step) + "k+" + std::to_string(r.min % r.step) + " points (k >= " +
               std::to_string(r.min / r.step) + ")";
    return " needs at least " + std::to_string(r.min) + " points";
}

std::string joined(const CurveIssue& i) { return i.place.empty() ? i.message : i.place + ": " + i.message; }

// A bspline whose sizes let it be evaluated at all (the full check, knot by knot, is curveProblem's): evaluation
// of a long curve must not cost O(m) per point.
bool bsplineEvaluable(const Curve& c) {
    const size_t m = c.points.size();
    const auto p = static_cast<size_t>(c.degree);
    return c.degree >= 1 && c.degree <= kMaxBSplineDegree && m >= p + 1 &&
           (c.knots.empty() || (!c.closed && c.knots.size() == m + p + 1)) && (c.weights.empty() || c.weights.size() == m);
}

}  // namespace

std::optional<std::string> curveProblem(const Curve& c) {
    const size_t n = c.points.size();
    const std::string kind(kindName(c.kind));
    if (c.dim != 2 && c.dim != 3) return "dimension must be 2 or 3, got " + std::to_string(c.dim);
    for (size_t i = 0; i < n; ++i) {
        if (!isFinitePoint(c.points[i])) return "points[" + std::to_string(i) + "]: not a finite number";
        if (c.dim == 2 && c.points[i].z != 0.0) return "points[" + std::to_string(i) + "]: a 2D point has z = 0";
    }
    const KindFacts& facts = kindFacts(c.kind);
    if (!facts.ownRules && !facts.count.allows(n)) return kind + countRuleText(facts.count) + ", got " + std::to_string(n);
    if (c.kind == CurveKind::Polynomial && n > kMaxPolynomialKnots)
        return "polynomial through more than " + std::to_string(kMaxPolynomialKnots) + " knots (got " +
               std::to_string(n) + "): at equispaced knots its values cannot be computed to any useful "
               "accuracy; use hermite or bezier-spline";
    if (c.kind == CurveKind::Bezier && n > kMaxBezierPoints)
        return "bezier of more than " + std::to_string(kMaxBezierPoints) + " points (got " + std::to_string(n) +
               "); use bezier-spline";
    if (c.kind == CurveKind::Parabola) {
        if (c.dim != 2) return "parabola is y = a2 x^2 + a1 x + a0: its points must be 2D";
        for (size_t i = 0; i < 3; ++i)
            for (size_t j = i + 1; j < 3; ++j)
                if (c.points[i].x == c.points[j].x)
                    return "parabola needs 3 points of distinct x; points " + std::to_string(i) + " and " +
                           std::to_string(j) + " share x = " + fmt(c.points[i].x);
        if (!parabolaThrough(c.points[0], c.points[1], c.points[2]))
            return "parabola through these points overflows (x too close together)";
    }
    if (c.kind != CurveKind::Hermite) {
        if (!c.tangents.empty()) return "tangents apply to hermite curves only";
        if (c.closed && !facts.closable) return "closed applies to " + closableKindList() + " curves only";
    } else if (!c.tangents.empty()) {
        if (c.tangents.size() != n)
            return "tangents: expected one per knot (" + std::to_string(n) + "), got " + std::to_string(c.tangents.size());
        for (size_t i = 0; i < n; ++i)
            if (c.tangents[i] && !isPointOfDim(*c.tangents[i], c.dim))
                return "tangents[" + std::to_string(i) + "]: not a finite " + std::to_string(c.dim) + "D vector";
    }
    if (!c.jointModes.empty()) {
        if (c.kind != CurveKind::BezierSpline) return "joints (handle modes) apply to bezier-spline curves only";
        if (c.jointModes.size() != (n - 1) / 3 + 1)
            return "joints: expected one mode per joint (" + std::to_string((n - 1) / 3 + 1) + "), got " +
                   std::to_string(c.jointModes.size());
    }
    if (auto i = familyIssue(c)) return joined(*i);
    return std::nullopt;
}

std::optional<CurveIssue> curveIssue(const Curve& c) {
    const std::optional<std::string> problem = curveProblem(c);
    if (!problem) return std::nullopt;
    if (auto i = familyIssue(c); i && joined(*i) == *problem) return i;
    return CurveIssue{"", *problem};
}

Domain curveDomain(const Curve& c) {
    switch (c.kind) {
        case CurveKind::BezierSpline:
        case CurveKind::Hermite: return {0.0, static_cast<double>(std::max<size_t>(1, patchCount(c)))};
        case CurveKind::BSpline: return bsplineEvaluable(c) ? bsplineDomain(c) : Domain{};
        case CurveKind::NaturalCubic: return {0.0, static_cast<double>(std::max<size_t>(1, naturalCubicPieceCount(c)))};
        case CurveKind::CatmullRom: return {0.0, static_cast<double>(std::max<size_t>(1, catmullRomPieceCount(c)))};
        case CurveKind::Parabola: {
            if (c.points.size() < 3) return {0.0, 1.0};
            const double x0 = c.points[0].x, x1 = c.points[1].x, x2 = c.points[2].x;
            return {std::min({x0, x1, x2}), std::max({x0, x1, x2})};
        }
        case CurveKind::Bezier:
        case CurveKind::Quadratic:
        case CurveKind::Polynomial: return {0.0, 1.0};
    }
    return {0.0, 1.0};
}

std::vector<Point> curveTangents(const Curve& c) {
    if (c.kind != CurveKind::Hermite) return {};
    return resolveTangents(c.points, c.tangents, c.closed);
}

// One knot's gradient, in O(1): evaluating a patch of a long spline must not resolve every gradient.
Point curveTangentAt(const Curve& c, size_t knot) {
    if (knot < c.tangents.size() && c.tangents[knot]) return *c.tangents[knot];
    return centralDifferenceTangent(c.points, knot, c.closed);
}

Point curveEval(const Curve& c, double t) {
    const size_t n = c.points.size();
    if (n == 0) return Point(0.0);
    switch (c.kind) {
        case CurveKind::Bezier: return bezierEval(c.points, t);
        case CurveKind::BezierSpline: {
            if (patchCount(c) == 0) break;
            const auto [j, mu] = unitPatchAt(t, patchCount(c));
            return bezierEval(std::span<const Point>(c.points).subspan(3 * j, 4), mu);
        }
        case CurveKind::Hermite: {
            if (patchCount(c) == 0) break;
            const auto [a, mu] = unitPatchAt(t, patchCount(c));
            const size_t b = (a + 1) % n;
            return hermitePatchCoeffs(c.points[a], curveTangentAt(c, a), c.points[b], curveTangentAt(c, b)).eval(mu);
        }
        case CurveKind::Quadratic:
            if (n != 3) break;
            return quadraticThrough(c.points[0], c.points[1], c.points[2]).eval(t);
        case CurveKind::Parabola: {
            if (n != 3) break;
            const auto p = parabolaThrough(c.points[0], c.points[1], c.points[2]);
            if (!p) break;
            return Point(t, p->eval(t), 0.0);
        }
        case CurveKind::Polynomial: return polynomialEval(c.points, t);
        case CurveKind::BSpline:
            if (!bsplineEvaluable(c)) break;
            return bsplineEval(c, t);
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: {
            if (n < 2) break;
            const PatchAt a = unitPatchAt(t, c.kind == CurveKind::NaturalCubic ? naturalCubicPieceCount(c) : catmullRomPieceCount(c));
            const std::array<Point, 4> q = c.kind == CurveKind::NaturalCubic ? naturalCubicPiece(c, a.index) : catmullRomPiece(c, a.index);
            return bezierEval(q, a.mu);
        }
    }
    return c.points[0];
}

Point curveDeriv(const Curve& c, double t) {
    const size_t n = c.points.size();
    if (n < 2) return Point(0.0);
    switch (c.kind) {
        case CurveKind::Bezier: return bezierDeriv(c.points, t);
        case CurveKind::BezierSpline: {
            if (patchCount(c) == 0) break;
            const auto [j, mu] = unitPatchAt(t, patchCount(c));
            return bezierDeriv(std::span<const Point>(c.points).subspan(3 * j, 4), mu);
        }
        case CurveKind::Hermite: {
            const auto [a, mu] = unitPatchAt(t, patchCount(c));
            const size_t b = (a + 1) % n;
            return hermitePatchCoeffs(c.points[a], curveTangentAt(c, a), c.points[b], curveTangentAt(c, b)).deriv(mu);
        }
        case CurveKind::Quadratic: {
            if (n != 3) break;
            const QuadraticCoeffs q = quadraticThrough(c.points[0], c.points[1], c.points[2]);
            return 2.0 * q.a2 * t + q.a1;
        }
        case CurveKind::Parabola: {
            if (n != 3) break;
            const auto p = parabolaThrough(c.points[0], c.points[1], c.points[2]);
            if (!p) break;
            return Point(1.0, p->deriv(t), 0.0);
        }
        case CurveKind::Polynomial: return polynomialDeriv(c.points, t);
        case CurveKind::BSpline:
            if (!bsplineEvaluable(c)) break;
            return bsplineDeriv(c, t);
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom: {
            const PatchAt a = unitPatchAt(t, c.kind == CurveKind::NaturalCubic ? naturalCubicPieceCount(c) : catmullRomPieceCount(c));
            const std::array<Point, 4> q = c.kind == CurveKind::NaturalCubic ? naturalCubicPiece(c, a.index) : catmullRomPiece(c, a.index);
            return bezierDeriv(q, a.mu);
        }
    }
    return Point(0.0);
}

std::vector<FlatVertex> sampleCurve(const Curve& c, int n) {
    std::vector<FlatVertex> out;
    if (n < 2 || c.points.empty()) return out;
    const Domain d = curveDomain(c);
    out.reserve(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double t = i == n - 1 ? d.t1 : d.t0 + (d.t1 - d.t0) * static_cast<double>(i) / (n - 1);
        out.push_back({curveEval(c, t), t});
    }
    return out;
}

}  // namespace splinelab
