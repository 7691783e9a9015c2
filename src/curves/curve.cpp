// What every kind of curve can do: validation, evaluation, exact Bezier form, sampling, flattening, and
// conversions between kinds that keep the shape.
#include "curves/curve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "curves/bezier.hpp"
#include "curves/cubic.hpp"
#include "curves/hermite.hpp"
#include "curves/interpolate.hpp"

namespace splinelab {

std::string_view kindName(CurveKind k) {
    switch (k) {
        case CurveKind::Bezier: return "bezier";
        case CurveKind::BezierSpline: return "bezier-spline";
        case CurveKind::Hermite: return "hermite";
        case CurveKind::Quadratic: return "quadratic";
        case CurveKind::Parabola: return "parabola";
        case CurveKind::Polynomial: return "polynomial";
    }
    return "bezier";
}

std::optional<CurveKind> kindFromName(std::string_view name) {
    for (CurveKind k : kAllKinds)
        if (kindName(k) == name) return k;
    return std::nullopt;
}

bool isInterpolating(CurveKind k) { return k != CurveKind::Bezier && k != CurveKind::BezierSpline; }

namespace {

bool finite(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::array<size_t, 3> parabolaOrder(const Curve& c) {
    std::array<size_t, 3> idx{0, 1, 2};
    std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return c.points[a].x < c.points[b].x; });
    return idx;
}

}  // namespace

std::optional<std::string> curveProblem(const Curve& c) {
    const size_t n = c.points.size();
    const std::string kind(kindName(c.kind));
    if (c.dim != 2 && c.dim != 3) return "dimension must be 2 or 3, got " + std::to_string(c.dim);
    for (size_t i = 0; i < n; ++i) {
        if (!finite(c.points[i])) return "points[" + std::to_string(i) + "]: not a finite number";
        if (c.dim == 2 && c.points[i].z != 0.0) return "points[" + std::to_string(i) + "]: a 2D point has z = 0";
    }
    switch (c.kind) {
        case CurveKind::Bezier:
        case CurveKind::Polynomial:
        case CurveKind::Hermite:
            if (n < 2) return kind + " needs at least 2 points, got " + std::to_string(n);
            if (c.kind == CurveKind::Polynomial && n > kMaxPolynomialKnots)
                return "polynomial through more than " + std::to_string(kMaxPolynomialKnots) + " knots (got " +
                       std::to_string(n) + "): at equispaced knots its values cannot be computed to any useful "
                       "accuracy; use hermite or bezier-spline";
            if (c.kind == CurveKind::Bezier && n > kMaxBezierPoints)
                return "bezier of more than " + std::to_string(kMaxBezierPoints) + " points (got " + std::to_string(n) +
                       "); use bezier-spline";
            break;
        case CurveKind::BezierSpline:
            if (n < 4 || (n - 1) % 3 != 0) return kind + " needs 3k+1 points (k >= 1), got " + std::to_string(n);
            break;
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
            if (n != 3) return kind + " needs exactly 3 points, got " + std::to_string(n);
            break;
    }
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
        if (c.closed) return "closed applies to hermite curves only";
    } else if (!c.tangents.empty()) {
        if (c.tangents.size() != n)
            return "tangents: expected one per knot (" + std::to_string(n) + "), got " + std::to_string(c.tangents.size());
        for (size_t i = 0; i < n; ++i)
            if (c.tangents[i] && (!finite(*c.tangents[i]) || (c.dim == 2 && c.tangents[i]->z != 0.0)))
                return "tangents[" + std::to_string(i) + "]: not a finite " + std::to_string(c.dim) + "D vector";
    }
    return std::nullopt;
}

Domain curveDomain(const Curve& c) {
    const int n = static_cast<int>(c.points.size());
    switch (c.kind) {
        case CurveKind::BezierSpline: return {0.0, static_cast<double>(std::max(1, (n - 1) / 3))};
        case CurveKind::Hermite: return {0.0, static_cast<double>(std::max(1, hermitePatchCount(n, c.closed)))};
        case CurveKind::Parabola: {
            if (n < 3) return {0.0, 1.0};
            const auto idx = parabolaOrder(c);
            return {c.points[idx[0]].x, c.points[idx[2]].x};
        }
        default: return {0.0, 1.0};
    }
}

std::vector<Point> curveTangents(const Curve& c) {
    if (c.kind != CurveKind::Hermite) return {};
    return resolveTangents(c.points, c.tangents, c.closed);
}

namespace {

// One knot's gradient, in O(1): evaluating a patch of a long spline must not resolve every gradient.
Point tangentAt(const Curve& c, size_t i) {
    if (i < c.tangents.size() && c.tangents[i]) return *c.tangents[i];
    const std::span<const Point> K(c.points);
    const size_t n = K.size();
    if (c.closed) return (K[(i + 1) % n] - K[(i + n - 1) % n]) / 2.0;
    if (i == 0) return K[1] - K[0];
    if (i == n - 1) return K[n - 1] - K[n - 2];
    return (K[i + 1] - K[i - 1]) / 2.0;
}

// Patch index and local parameter for piecewise kinds with unit-length patches on [0, count].
std::pair<int, double> patchAt(double t, int count) {
    if (count <= 0) return {0, 0.0};
    t = std::clamp(t, 0.0, static_cast<double>(count));
    int j = static_cast<int>(std::floor(t));
    if (j >= count) j = count - 1;
    return {j, t - j};
}

}  // namespace

Point curveTangentAt(const Curve& c, size_t knot) { return tangentAt(c, knot); }

Point curveEval(const Curve& c, double t) {
    const size_t n = c.points.size();
    if (n == 0) return Point(0.0);
    switch (c.kind) {
        case CurveKind::Bezier: return bezierEval(c.points, t);
        case CurveKind::BezierSpline: {
            const auto [j, mu] = patchAt(t, static_cast<int>((n - 1) / 3));
            return bezierEval(std::span<const Point>(c.points).subspan(static_cast<size_t>(3 * j), 4), mu);
        }
        case CurveKind::Hermite: {
            const int count = hermitePatchCount(static_cast<int>(n), c.closed);
            if (count == 0) return c.points[0];
            const auto [j, mu] = patchAt(t, count);
            const size_t a = static_cast<size_t>(j), b = (a + 1) % n;
            return hermitePatchCoeffs(c.points[a], tangentAt(c, a), c.points[b], tangentAt(c, b)).eval(mu);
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
    }
    return c.points[0];
}

Point curveDeriv(const Curve& c, double t) {
    const size_t n = c.points.size();
    if (n < 2) return Point(0.0);
    switch (c.kind) {
        case CurveKind::Bezier: return bezierDeriv(c.points, t);
        case CurveKind::BezierSpline: {
            const auto [j, mu] = patchAt(t, static_cast<int>((n - 1) / 3));
            return bezierDeriv(std::span<const Point>(c.points).subspan(static_cast<size_t>(3 * j), 4), mu);
        }
        case CurveKind::Hermite: {
            const int count = hermitePatchCount(static_cast<int>(n), c.closed);
            const auto [j, mu] = patchAt(t, count);
            const size_t a = static_cast<size_t>(j), b = (a + 1) % n;
            return hermitePatchCoeffs(c.points[a], tangentAt(c, a), c.points[b], tangentAt(c, b)).deriv(mu);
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
    }
    return Point(0.0);
}

std::vector<double> curveJoints(const Curve& c) {
    std::vector<double> j;
    switch (c.kind) {
        case CurveKind::BezierSpline:
        case CurveKind::Hermite: {
            const Domain d = curveDomain(c);
            for (int i = 0; i <= static_cast<int>(d.t1); ++i) j.push_back(i);
            break;
        }
        case CurveKind::Parabola:
            if (c.points.size() == 3) {
                const auto idx = parabolaOrder(c);
                for (size_t i : idx) j.push_back(c.points[i].x);
            }
            break;
        case CurveKind::Quadratic: j = {0.0, 0.5, 1.0}; break;
        case CurveKind::Polynomial: {
            const int n = static_cast<int>(c.points.size()) - 1;
            for (int i = 0; i <= n; ++i) j.push_back(n > 0 ? static_cast<double>(i) / n : 0.0);
            break;
        }
        case CurveKind::Bezier: j = {0.0, 1.0}; break;
    }
    return j;
}

std::vector<BezierPiece> curveBezierPieces(const Curve& c) {
    std::vector<BezierPiece> pieces;
    const size_t n = c.points.size();
    if (curveProblem(c)) return pieces;
    switch (c.kind) {
        case CurveKind::Bezier: pieces.push_back({c.points, 0.0, 1.0}); break;
        case CurveKind::BezierSpline:
            for (size_t j = 0; 3 * j + 3 < n; ++j)
                pieces.push_back({{c.points.begin() + 3 * j, c.points.begin() + 3 * j + 4},
                                  static_cast<double>(j), static_cast<double>(j + 1)});
            break;
        case CurveKind::Hermite: {
            const std::vector<Point> chain = hermiteToBezierChain(c.points, curveTangents(c), c.closed);
            for (size_t j = 0; 3 * j + 3 < chain.size(); ++j)
                pieces.push_back({{chain.begin() + 3 * j, chain.begin() + 3 * j + 4}, static_cast<double>(j),
                                  static_cast<double>(j + 1)});
            break;
        }
        case CurveKind::Quadratic: {
            // Split at mu = 1/2 so that the middle knot is a joint (and a flattening vertex).
            const auto b = quadraticToBezier(c.points[0], c.points[1], c.points[2]);
            const BezierHalves h = bezierSplit(std::span<const Point>(b.data(), 3), 0.5);
            pieces.push_back({h.left, 0.0, 0.5});
            pieces.push_back({h.right, 0.5, 1.0});
            pieces[0].ctrl.back() = pieces[1].ctrl.front() = c.points[1];
            break;
        }
        case CurveKind::Parabola: {
            const auto p = parabolaThrough(c.points[0], c.points[1], c.points[2]);
            const auto idx = parabolaOrder(c);
            for (int s = 0; s < 2; ++s) {
                const Point& A = c.points[idx[static_cast<size_t>(s)]];
                const Point& B = c.points[idx[static_cast<size_t>(s) + 1]];
                auto b = parabolaToBezier(*p, A.x, B.x);
                b[0] = A;  // the knots themselves, exactly
                b[2] = B;
                pieces.push_back({{b.begin(), b.end()}, A.x, B.x});
            }
            break;
        }
        case CurveKind::Polynomial: {
            // One piece per knot interval, so that every knot is a joint.
            const std::vector<Point> B = polynomialToBezier(c.points);
            const size_t m = n - 1;
            for (size_t i = 0; i < m; ++i) {
                const double a = static_cast<double>(i) / m, b = static_cast<double>(i + 1) / m;
                BezierPiece piece{bezierSubsegment(B, a, b), a, b};
                piece.ctrl.front() = c.points[i];
                piece.ctrl.back() = c.points[i + 1];
                pieces.push_back(std::move(piece));
            }
            break;
        }
    }
    return pieces;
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

namespace {

double segDistance(const Point& p, const Point& a, const Point& b) {
    const Point ab = b - a;
    const double l2 = glm::dot(ab, ab);
    double s = l2 > 0 ? glm::dot(p - a, ab) / l2 : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    const Point d = p - (a + s * ab);
    return std::sqrt(glm::dot(d, d));
}

}  // namespace

bool allBeyondOneSide(std::span<const Point> pts, const Box2& box) {
    bool left = true, right = true, below = true, above = true;
    for (const Point& p : pts) {
        left = left && p.x < box.min.x;
        right = right && p.x > box.max.x;
        below = below && p.y < box.min.y;
        above = above && p.y > box.max.y;
    }
    return left || right || below || above;
}

namespace {

void flattenPolynomialSampled(const Curve& c, double tol, const AxisMap& map, const std::optional<Box2>& clip,
                              std::vector<FlatVertex>& out) {
    const size_t m = c.points.size() - 1;
    auto at = [&](double t) { return map.apply(polynomialEval(c.points, t)); };
    struct Span {
        double a, b;
        Point pa, pb;
        int depth;
    };
    out.push_back({map.apply(c.points[0]), 0.0});
    std::vector<Span> stack;
    for (size_t i = 0; i < m; ++i) {
        const double a = static_cast<double>(i) / m, b = static_cast<double>(i + 1) / m;
        stack.push_back({a, b, map.apply(c.points[i]), map.apply(c.points[i + 1]), 0});
        while (!stack.empty()) {
            const Span s = stack.back();
            stack.pop_back();
            bool ok = s.depth >= 40 || out.size() >= kMaxSampledFlattenVertices;
            if (!ok) {
                Point samples[17];
                samples[0] = s.pa;
                samples[16] = s.pb;
                for (int k = 1; k < 16; ++k) samples[k] = at(s.a + (s.b - s.a) * k / 16.0);
                ok = clip && allBeyondOneSide(samples, *clip);
                for (int k = 1; k < 16 && !ok; ++k)
                    if (segDistance(samples[k], s.pa, s.pb) > tol) break;
                    else if (k == 15) ok = true;
            }
            if (ok) {
                out.push_back({s.pb, s.b});
                continue;
            }
            const double mid = 0.5 * (s.a + s.b);
            const Point pm = at(mid);
            stack.push_back({mid, s.b, pm, s.pb, s.depth + 1});
            stack.push_back({s.a, mid, s.pa, pm, s.depth + 1});
        }
    }
}

}  // namespace

size_t chainPatchCount(const Curve& c) {
    const size_t n = c.points.size();
    if (c.kind == CurveKind::BezierSpline) return n >= 4 ? (n - 1) / 3 : 0;
    if (c.kind == CurveKind::Hermite) return static_cast<size_t>(hermitePatchCount(static_cast<int>(n), c.closed));
    return 0;
}

std::array<Point, 4> chainPatch(const Curve& c, size_t i) {
    if (c.kind == CurveKind::BezierSpline) return {c.points[3 * i], c.points[3 * i + 1], c.points[3 * i + 2], c.points[3 * i + 3]};
    const size_t a = i, b = (i + 1) % c.points.size();
    return {c.points[a], c.points[a] + tangentAt(c, a) / 3.0, c.points[b] - tangentAt(c, b) / 3.0, c.points[b]};
}

std::vector<FlatVertex> flattenCurveMapped(const Curve& c, double tol, const AxisMap& map,
                                           const std::optional<Box2>& clip) {
    std::vector<FlatVertex> out;
    if (curveProblem(c)) return out;
    if (c.kind == CurveKind::Polynomial && c.points.size() > static_cast<size_t>(kMaxPolynomialBezierDegree) + 1) {
        flattenPolynomialSampled(c, tol, map, clip, out);
        return out;
    }
    // Chains of cubics patch by patch with O(1) control points (curveBezierPieces' values): a million knots
    // need no million piece vectors.
    const bool chain = c.kind == CurveKind::BezierSpline || c.kind == CurveKind::Hermite;
    const std::vector<BezierPiece> pieces = chain ? std::vector<BezierPiece>{} : curveBezierPieces(c);
    const size_t count = chain ? chainPatchCount(c) : pieces.size();
    std::vector<Point> ctrl;
    for (size_t i = 0; i < count; ++i) {
        ctrl.clear();
        double t0 = static_cast<double>(i), t1 = static_cast<double>(i + 1);
        if (chain) {
            for (const Point& p : chainPatch(c, i)) ctrl.push_back(map.apply(p));
        } else {
            for (const Point& p : pieces[i].ctrl) ctrl.push_back(map.apply(p));
            t0 = pieces[i].t0;
            t1 = pieces[i].t1;
        }
        if (clip && allBeyondOneSide(ctrl, *clip)) {
            // Off screen: a chord (its ends are on the curve) is all that is needed to keep joints and parameters.
            if (i == 0) out.push_back({ctrl.front(), t0});
            out.push_back({ctrl.back(), t1});
            continue;
        }
        flattenBezier(ctrl, tol, t0, t1, out, i == 0);
    }
    if (c.kind == CurveKind::Polynomial)  // vertices on the barycentric form, not on its rounded Bezier form
        for (FlatVertex& v : out) v.p = map.apply(polynomialEval(c.points, v.t));
    return out;
}

std::vector<FlatVertex> flattenCurve(const Curve& c, double tol) { return flattenCurveMapped(c, tol, AxisMap{}); }

// ---------------------------------------------------------------------------------------------------------
// Conversions

namespace {

double pointScale(std::span<const Point> P) {
    double s = 0.0;
    for (const Point& p : P) s = std::max({s, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return std::max(s, 1e-300);
}

bool nearZero(const Point& v, double scale, double rel = 1e-10) {
    return std::abs(v.x) <= rel * scale && std::abs(v.y) <= rel * scale && std::abs(v.z) <= rel * scale;
}

// The single Bezier that the whole curve is, where it is one polynomial.
std::optional<std::vector<Point>> asSingleBezier(const Curve& c) {
    if (curveProblem(c)) return std::nullopt;
    switch (c.kind) {
        case CurveKind::Bezier: return c.points;
        case CurveKind::Quadratic: {
            const auto b = quadraticToBezier(c.points[0], c.points[1], c.points[2]);
            return std::vector<Point>(b.begin(), b.end());
        }
        case CurveKind::Parabola: {
            const auto p = parabolaThrough(c.points[0], c.points[1], c.points[2]);
            const Domain d = curveDomain(c);
            const auto b = parabolaToBezier(*p, d.t0, d.t1);
            return std::vector<Point>(b.begin(), b.end());
        }
        case CurveKind::Polynomial: return polynomialToBezier(c.points);
        case CurveKind::BezierSpline:
            if (c.points.size() == 4) return c.points;
            return std::nullopt;
        case CurveKind::Hermite:
            if (c.points.size() == 2 && !c.closed) return hermiteToBezierChain(c.points, curveTangents(c), false);
            return std::nullopt;
    }
    return std::nullopt;
}

// Lowers the degree while the top forward difference vanishes (the curve is then exactly of lower degree).
std::vector<Point> reduceDegreeWhileExact(std::vector<Point> P, size_t minPoints) {
    const double scale = pointScale(P);
    while (P.size() > minPoints && P.size() > 2) {
        const size_t n = P.size() - 1;
        // n-th forward difference: sum (-1)^(n-i) C(n,i) P_i.
        Point d(0.0);
        for (size_t i = 0; i <= n; ++i)
            d += (((n - i) % 2) ? -1.0 : 1.0) * binomial(static_cast<int>(n), static_cast<int>(i)) * P[i];
        if (!nearZero(d, scale * std::pow(2.0, static_cast<double>(n)))) break;
        // P_i = (i/n) Q_{i-1} + (1 - i/n) Q_i; solve from both ends and meet in the middle for stability.
        std::vector<Point> Q(n);
        const double nd = static_cast<double>(n);
        Q[0] = P[0];
        Q[n - 1] = P[n];
        const size_t half = n / 2;
        for (size_t i = 1; i < half; ++i) Q[i] = (P[i] - (i / nd) * Q[i - 1]) / (1.0 - i / nd);
        for (size_t i = n - 1; i-- > half;) Q[i] = (P[i + 1] - (1.0 - (i + 1) / nd) * Q[i + 1]) / ((i + 1) / nd);
        if (half >= 1 && half < n - 1) Q[half] = (P[half] - (half / nd) * Q[half - 1]) / (1.0 - half / nd);
        P = std::move(Q);
    }
    return P;
}

std::vector<Point> elevateTo(std::vector<Point> P, size_t points) {
    while (P.size() < points) P = bezierElevate(P);
    return P;
}

std::optional<std::vector<Point>> asCubicChain(const Curve& c) {
    if (curveProblem(c)) return std::nullopt;
    if (c.kind == CurveKind::BezierSpline) return c.points;
    if (c.kind == CurveKind::Hermite) return hermiteToBezierChain(c.points, curveTangents(c), c.closed);
    auto single = asSingleBezier(c);
    if (!single) return std::nullopt;
    std::vector<Point> P = reduceDegreeWhileExact(*single, 2);
    if (P.size() > 4) return std::nullopt;
    return elevateTo(std::move(P), 4);
}

Curve withPoints(const Curve& c, CurveKind kind, std::vector<Point> pts) {
    Curve r;
    r.name = c.name;
    r.kind = kind;
    r.dim = c.dim;
    r.hidden = c.hidden;
    r.points = std::move(pts);
    if (r.dim == 2)
        for (Point& p : r.points) p.z = 0.0;
    return r;
}

// Explicit tangents only where they differ from the default ones, so documents stay clean.
void setHermiteTangents(Curve& h, const std::vector<Point>& tangents) {
    const std::vector<Point> def = centralDifferenceTangents(h.points, h.closed);
    const double scale = pointScale(h.points) + pointScale(tangents);
    h.tangents.assign(h.points.size(), std::nullopt);
    bool any = false;
    for (size_t i = 0; i < tangents.size(); ++i)
        if (!nearZero(tangents[i] - def[i], scale, 1e-13)) {
            h.tangents[i] = tangents[i];
            if (h.dim == 2) h.tangents[i]->z = 0.0;
            any = true;
        }
    if (!any) h.tangents.clear();
}

}  // namespace

std::optional<Curve> convertKeepShape(const Curve& c, CurveKind target) {
    if (curveProblem(c)) return std::nullopt;
    if (target == c.kind) return c;
    switch (target) {
        case CurveKind::Bezier: {
            auto single = asSingleBezier(c);
            if (!single) return std::nullopt;
            return withPoints(c, target, reduceDegreeWhileExact(*single, 2));
        }
        case CurveKind::Polynomial: {
            auto single = asSingleBezier(c);
            if (!single) return std::nullopt;
            return withPoints(c, target, bezierToPolynomialKnots(reduceDegreeWhileExact(*single, 2)));
        }
        case CurveKind::Quadratic: {
            auto single = asSingleBezier(c);
            if (!single) return std::nullopt;
            std::vector<Point> P = elevateTo(reduceDegreeWhileExact(*single, 3), 3);
            if (P.size() != 3) return std::nullopt;
            const auto q = bezierToQuadratic({P[0], P[1], P[2]});
            return withPoints(c, target, {q[0], q[1], q[2]});
        }
        case CurveKind::Parabola: {
            if (c.dim != 2) return std::nullopt;
            auto single = asSingleBezier(c);
            if (!single) return std::nullopt;
            std::vector<Point> P = elevateTo(reduceDegreeWhileExact(*single, 3), 3);
            if (P.size() != 3) return std::nullopt;
            // y must be a function of x: x linear in mu and not constant.
            const double scale = pointScale(P);
            if (std::abs(P[1].x - 0.5 * (P[0].x + P[2].x)) > 1e-12 * scale || P[0].x == P[2].x) return std::nullopt;
            const auto q = bezierToQuadratic({P[0], P[1], P[2]});
            Curve r = withPoints(c, target, {q[0], q[1], q[2]});
            if (curveProblem(r)) return std::nullopt;
            return r;
        }
        case CurveKind::BezierSpline: {
            auto chain = asCubicChain(c);
            if (!chain) return std::nullopt;
            return withPoints(c, target, std::move(*chain));
        }
        case CurveKind::Hermite: {
            if (c.kind == CurveKind::Quadratic || c.kind == CurveKind::Parabola) {
                // Keep all three knots: two patches on mu in [0, 1/2] and [1/2, 1]; per patch the gradient is
                // half of dP/dmu. Cubic Hermite reproduces a quadratic exactly.
                auto single = asSingleBezier(c);
                const std::vector<Point>& B = *single;
                const Point m = bezierEval(B, 0.5);
                const std::vector<Point> d = bezierDerivative(B);
                Curve r = withPoints(c, target, {B[0], m, B[2]});
                setHermiteTangents(r, {0.5 * bezierEval(d, 0.0), 0.5 * bezierEval(d, 0.5), 0.5 * bezierEval(d, 1.0)});
                return r;
            }
            auto chain = asCubicChain(c);
            if (!chain) return std::nullopt;
            auto h = bezierChainToHermite(*chain);
            if (!h) return std::nullopt;
            Curve r = withPoints(c, target, std::move(h->knots));
            r.closed = h->closed;
            setHermiteTangents(r, h->tangents);
            return r;
        }
    }
    return std::nullopt;
}

Curve reinterpretKeepPoints(const Curve& c, CurveKind target) {
    std::vector<Point> pts = c.points;
    auto midpointAppend = [&pts]() {
        if (pts.empty()) pts.push_back(Point(0.0));
        if (pts.size() == 1) pts.push_back(pts[0] + Point(1.0, 0.0, 0.0));
        const Point a = pts[pts.size() - 2], b = pts.back();
        pts.back() = 0.5 * (a + b);
        pts.push_back(b);
    };
    switch (target) {
        case CurveKind::Bezier:
        case CurveKind::Polynomial:
        case CurveKind::Hermite:
            while (pts.size() < 2) midpointAppend();
            break;
        case CurveKind::BezierSpline:
            while (pts.size() < 4 || (pts.size() - 1) % 3 != 0) midpointAppend();
            break;
        case CurveKind::Quadratic:
        case CurveKind::Parabola:
            while (pts.size() < 3) midpointAppend();
            if (pts.size() > 3) pts = {pts.front(), pts[pts.size() / 2], pts.back()};
            break;
    }
    Curve r = withPoints(c, target, std::move(pts));
    if (target == CurveKind::Parabola) r.dim = 2;
    if (target == CurveKind::Parabola)
        for (Point& p : r.points) p.z = 0.0;
    return r;
}

}  // namespace splinelab
