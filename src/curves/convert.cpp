// Conversions between kinds: the same shape in another kind where an exact one exists (degree reduction and
// elevation, the Hermite and Bezier-chain forms), or the same points read as another kind.
#include <algorithm>
#include <cmath>

#include "curves/bezier.hpp"
#include "curves/curve.hpp"
#include "curves/hermite.hpp"
#include "curves/interpolate.hpp"

namespace splinelab {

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
        case CurveKind::NaturalCubic:
        case CurveKind::CatmullRom:
            while (pts.size() < 2) midpointAppend();
            break;
        case CurveKind::BSpline:
            while (pts.size() < 4) midpointAppend();  // degree 3 needs 4 control points
            break;
    }
    Curve r = withPoints(c, target, std::move(pts));
    if (target == CurveKind::Parabola) r.dim = 2;
    if (target == CurveKind::Parabola)
        for (Point& p : r.points) p.z = 0.0;
    return r;
}

}  // namespace splinelab
