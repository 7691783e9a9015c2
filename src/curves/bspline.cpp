// B-splines and NURBS: the knot vector in use, Cox-de Boor, de Boor's scheme (every level), Boehm's insertion and
// the Bezier pieces, all on homogeneous points (w P, w) so that one code path serves both.
#include "curves/bspline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/vec4.hpp>

namespace splinelab {
namespace {

using HPoint = glm::dvec4;  // (w x, w y, w z, w)

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string idx(const char* key, size_t i) { return std::string(key) + "[" + std::to_string(i) + "]"; }

// The knots and homogeneous points of a valid bspline without copying either: the default and periodic knot
// vectors are computed on demand, so evaluating a 10^6-point curve costs O(p^2 + log m), not O(m).
struct Basis {
    const Curve& c;
    int p;
    size_t m;
    bool closed;

    explicit Basis(const Curve& curve)
        : c(curve), p(curve.degree), m(curve.points.size()), closed(curve.closed) {}
    size_t count() const { return closed ? m + static_cast<size_t>(p) : m; }  // basis functions N_0..N_(count-1)
    double knot(size_t i) const {
        if (closed) return static_cast<double>(i) - p;
        if (!c.knots.empty()) return c.knots[i];
        const double k = static_cast<double>(i) - p;
        return std::clamp(k, 0.0, static_cast<double>(m) - p);
    }
    HPoint point(size_t i) const {
        const size_t j = closed ? i % m : i;
        const double w = c.weights.empty() ? 1.0 : c.weights[j];
        const Point& q = c.points[j];
        return HPoint(w * q.x, w * q.y, w * q.z, w);
    }
    double t0() const { return knot(static_cast<size_t>(p)); }
    double t1() const { return knot(count()); }
    // The non-empty span after s (s + 1 ... count - 1), or count when there is none.
    size_t nextSpan(size_t s) const {
        size_t k = s + 1;
        while (k < count() && !(knot(k) < knot(k + 1))) ++k;
        return k;
    }
    size_t firstSpan() const { return nextSpan(static_cast<size_t>(p) - 1); }
    size_t span(double t) const {
        t = std::clamp(t, t0(), t1());
        // The largest s in [p, count - 1] with knot(s) <= t.
        size_t lo = static_cast<size_t>(p), hi = count() - 1;
        while (lo < hi) {
            const size_t mid = lo + (hi - lo + 1) / 2;
            if (knot(mid) <= t) lo = mid;
            else hi = mid - 1;
        }
        while (lo > static_cast<size_t>(p) && !(knot(lo) < knot(lo + 1))) --lo;  // the end: the last non-empty span
        return lo;
    }
    // de Boor's scheme in span s with argument x[r - 1] at level r (all equal: the point at t; u_s and u_(s+1):
    // the Bezier points). d[j] holds P_(s-p+j) and is overwritten level by level; every denominator
    // u_(i+p+1-r) - u_i >= u_(s+1) - u_s > 0.
    void scheme(size_t s, const double* x, int levels, HPoint* d, std::vector<std::vector<HPoint>>* all = nullptr) const {
        for (int j = 0; j <= p; ++j) d[j] = point(s - static_cast<size_t>(p) + static_cast<size_t>(j));
        if (all) all->assign(1, std::vector<HPoint>(d, d + p + 1));
        for (int r = 1; r <= levels; ++r) {
            for (int j = p; j >= r; --j) {
                const size_t i = s - static_cast<size_t>(p) + static_cast<size_t>(j);
                const double ui = knot(i);
                const double a = (x[r - 1] - ui) / (knot(i + static_cast<size_t>(p + 1 - r)) - ui);
                d[j] = (1.0 - a) * d[j - 1] + a * d[j];
            }
            if (all) all->emplace_back(d + r, d + p + 1);
        }
    }
};

Point project(const HPoint& h) { return Point(h.x, h.y, h.z) / h.w; }

HPoint pointInSpan(const Basis& b, size_t s, double t) {
    HPoint d[kMaxBSplineDegree + 1];
    double x[kMaxBSplineDegree];
    std::fill(x, x + b.p, t);
    b.scheme(s, x, b.p, d);
    return d[b.p];
}

// The homogeneous piece of span s into h[0..p]: b_k = blossom(u_s^(p-k), u_(s+1)^k), and the joint once: the value
// at u_(s+1) as the next span computes it (the first span's start, closed).
void spanBezierInto(const Basis& b, size_t s, HPoint* h) {
    const int p = b.p;
    HPoint d[kMaxBSplineDegree + 1];
    double x[kMaxBSplineDegree];
    const double us = b.knot(s), ue = b.knot(s + 1);
    for (int k = 0; k < p; ++k) {
        for (int r = 0; r < p; ++r) x[r] = r < p - k ? us : ue;
        b.scheme(s, x, p, d);
        h[k] = d[p];
    }
    const size_t next = b.nextSpan(s);
    if (next < b.count()) h[p] = pointInSpan(b, next, b.knot(next));
    else if (b.closed) h[p] = pointInSpan(b, b.firstSpan(), b.t0());
    else {
        std::fill(x, x + p, ue);
        b.scheme(s, x, p, d);
        h[p] = d[p];
    }
}

void pieceOfSpanInto(const Basis& b, size_t s, std::vector<Point>& ctrl, std::vector<double>* weights) {
    HPoint h[kMaxBSplineDegree + 1];
    spanBezierInto(b, s, h);
    const size_t n = static_cast<size_t>(b.p) + 1;
    ctrl.resize(n);
    for (size_t k = 0; k < n; ++k) ctrl[k] = project(h[k]);
    if (!weights) return;
    weights->clear();
    if (!b.c.weights.empty())
        for (size_t k = 0; k < n; ++k) weights->push_back(h[k].w);
}

BezierPiece pieceOfSpan(const Basis& b, size_t s) {
    BezierPiece piece;
    pieceOfSpanInto(b, s, piece.ctrl, &piece.weights);
    piece.t0 = b.knot(s);
    piece.t1 = b.knot(s + 1);
    return piece;
}

}  // namespace

static std::optional<std::string> bsplineMessage(const Curve& c, std::string& place);

std::vector<double> clampedUniformKnots(size_t m, int p) {
    std::vector<double> u(m + static_cast<size_t>(p) + 1);
    for (size_t i = 0; i < u.size(); ++i)
        u[i] = std::clamp(static_cast<double>(i) - p, 0.0, static_cast<double>(m) - p);
    return u;
}

std::vector<double> bsplineKnots(const Curve& c) {
    if (!c.closed && !c.knots.empty()) return c.knots;
    const Basis b(c);
    std::vector<double> u(b.count() + static_cast<size_t>(b.p) + 1);
    for (size_t i = 0; i < u.size(); ++i) u[i] = b.knot(i);
    return u;
}

double coxDeBoor(std::span<const double> u, size_t i, int p, double t) {
    if (p == 0) return u[i] <= t && t < u[i + 1] ? 1.0 : 0.0;
    double r = 0.0;
    const double dl = u[i + static_cast<size_t>(p)] - u[i];
    const double dr = u[i + static_cast<size_t>(p) + 1] - u[i + 1];
    if (dl > 0) r += (t - u[i]) / dl * coxDeBoor(u, i, p - 1, t);
    if (dr > 0) r += (u[i + static_cast<size_t>(p) + 1] - t) / dr * coxDeBoor(u, i + 1, p - 1, t);
    return r;
}

// The checks in the order the document lists them.
std::optional<CurveIssue> bsplineIssue(const Curve& c) {
    std::string place;
    auto m = bsplineMessage(c, place);
    if (!m) return std::nullopt;
    return CurveIssue{place, *m};
}

static std::optional<std::string> bsplineMessage(const Curve& c, std::string& place) {
    const int p = c.degree;
    const size_t m = c.points.size();
    if (p < 1 || p > kMaxBSplineDegree) {
        place = "degree";
        return "expected an integer from 1 to " + std::to_string(kMaxBSplineDegree) + ", got " + std::to_string(p);
    }
    if (m < static_cast<size_t>(p) + 1) {
        place = "points";
        return "a bspline of degree " + std::to_string(p) + " needs at least " + std::to_string(p + 1) +
               " control points (degree + 1), got " + std::to_string(m);
    }
    if (c.closed && !c.knots.empty()) {
        place = "knots";
        return "a closed bspline is periodic uniform: knots are not allowed";
    }
    if (!c.knots.empty()) {
        const std::vector<double>& u = c.knots;
        const size_t want = m + static_cast<size_t>(p) + 1;
        if (u.size() != want) {
            place = "knots";
            return "expected " + std::to_string(want) + " values (points + degree + 1), got " + std::to_string(u.size());
        }
        for (size_t i = 0; i < u.size(); ++i) {
            if (!std::isfinite(u[i])) {
                place = idx("knots", i);
                return "not a finite number";
            }
            if (i > 0 && u[i] < u[i - 1]) {
                place = idx("knots", i);
                return "decreases: " + num(u[i]) + " after " + num(u[i - 1]) + " (knots are non-decreasing)";
            }
        }
        if (!(u[static_cast<size_t>(p)] < u[m])) {
            place = "knots";
            return "the domain [knots[" + std::to_string(p) + "], knots[" + std::to_string(m) + "]] is empty: both are " +
                   num(u[m]);
        }
        for (size_t i = 0; i < u.size();) {
            size_t j = i;
            while (j < u.size() && u[j] == u[i]) ++j;
            const size_t mult = j - i;
            const bool end = u[i] == u.front() || u[i] == u.back();
            if (end && mult > static_cast<size_t>(p) + 1) {
                place = idx("knots", i);
                return "the end value " + num(u[i]) + " is repeated " + std::to_string(mult) + " times; at most degree + 1 (" +
                       std::to_string(p + 1) + ")";
            }
            if (!end && mult > static_cast<size_t>(p)) {
                place = idx("knots", i);
                return "the interior knot " + num(u[i]) + " is repeated " + std::to_string(mult) + " times; at most the degree (" +
                       std::to_string(p) + ")";
            }
            i = j;
        }
    }
    if (!c.weights.empty()) {
        if (c.weights.size() != m) {
            place = "weights";
            return "expected one per control point (" + std::to_string(m) + "), got " + std::to_string(c.weights.size());
        }
        for (size_t i = 0; i < m; ++i) {
            if (!std::isfinite(c.weights[i])) {
                place = idx("weights", i);
                return "not a finite number";
            }
            if (!(c.weights[i] > 0)) {
                place = idx("weights", i);
                return "expected a positive weight, got " + num(c.weights[i]);
            }
        }
    }
    return std::nullopt;
}

Domain bsplineDomain(const Curve& c) {
    if (c.degree < 1 || c.points.size() < static_cast<size_t>(c.degree) + 1 ||
        (!c.knots.empty() && c.knots.size() != c.points.size() + static_cast<size_t>(c.degree) + 1))
        return {0.0, 1.0};
    const Basis b(c);
    return {b.t0(), b.t1()};
}

std::vector<double> bsplineJoints(const Curve& c) {
    const Basis b(c);
    std::vector<double> j{b.t0()};
    for (size_t s = b.firstSpan(); s < b.count(); s = b.nextSpan(s)) j.push_back(b.knot(s + 1));
    return j;
}

size_t bsplineSpan(const Curve& c, double t) { return Basis(c).span(t); }

std::vector<Domain> bsplinePointSupport(const Curve& c, size_t i) {
    const Basis b(c);
    const size_t p = static_cast<size_t>(b.p);
    std::vector<Domain> out;
    // N_k is non-zero on (u_k, u_(k+p+1)); of a closed curve, N_k and N_(k+m) act on P_(k mod m).
    for (size_t k = i; k < b.count(); k += b.closed ? b.m : b.count()) {
        const double lo = std::max(b.knot(k), b.t0()), hi = std::min(b.knot(k + p + 1), b.t1());
        if (!(lo < hi)) continue;
        if (!out.empty() && out.back().t1 >= lo) out.back().t1 = std::max(out.back().t1, hi);  // a short loop
        else out.push_back({lo, hi});
    }
    return out;
}

DeBoorLevels deBoorLevels(const Curve& c, double t) {
    const Basis b(c);
    DeBoorLevels out;
    out.span = b.span(t);
    t = std::clamp(t, b.t0(), b.t1());
    out.firstPoint = (out.span - static_cast<size_t>(b.p)) % b.m;
    HPoint d[kMaxBSplineDegree + 1];
    double x[kMaxBSplineDegree];
    std::fill(x, x + b.p, t);
    std::vector<std::vector<HPoint>> all;
    b.scheme(out.span, x, b.p, d, &all);
    for (const auto& level : all) {
        out.levels.emplace_back();
        out.weights.emplace_back();
        for (const HPoint& h : level) {
            out.levels.back().push_back(project(h));
            out.weights.back().push_back(h.w);
        }
    }
    return out;
}

BSplineBasis bsplineBasis(const Curve& c, double t) {
    const Basis b(c);
    BSplineBasis out;
    out.span = b.span(t);
    t = std::clamp(t, b.t0(), b.t1());
    out.firstPoint = (out.span - static_cast<size_t>(b.p)) % b.m;
    const size_t p = static_cast<size_t>(b.p), s = out.span;
    double left[kMaxBSplineDegree + 1], right[kMaxBSplineDegree + 1];
    out.values.assign(p + 1, 0.0);
    out.values[0] = 1.0;
    for (size_t j = 1; j <= p; ++j) {
        left[j] = t - b.knot(s + 1 - j);
        right[j] = b.knot(s + j) - t;
        double saved = 0.0;
        for (size_t r = 0; r < j; ++r) {  // the denominator is u_(s+r+1) - u_(s+r+1-j) >= u_(s+1) - u_s > 0
            const double temp = out.values[r] / (right[r + 1] + left[j - r]);
            out.values[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        out.values[j] = saved;
    }
    return out;
}

Point bsplineEval(const Curve& c, double t) {
    const Basis b(c);
    return project(pointInSpan(b, b.span(t), std::clamp(t, b.t0(), b.t1())));
}

Point bsplineDeriv(const Curve& c, double t) {
    const Basis b(c);
    const size_t s = b.span(t);
    t = std::clamp(t, b.t0(), b.t1());
    HPoint d[kMaxBSplineDegree + 1];
    double x[kMaxBSplineDegree];
    std::fill(x, x + b.p, t);
    // p - 1 levels leave d[p-1], d[p]: A(t) lies between them, A'(t) = p (d[p] - d[p-1]) / (u_(s+1) - u_s).
    b.scheme(s, x, b.p - 1, d);
    const double us = b.knot(s), ue = b.knot(s + 1);
    const HPoint dA = static_cast<double>(b.p) * (d[b.p] - d[b.p - 1]) / (ue - us);
    const double a = (t - us) / (ue - us);
    const HPoint A = (1.0 - a) * d[b.p - 1] + a * d[b.p];
    // C = A / w: C' = (A' - w' C) / w.
    const Point C = project(A);
    return (Point(dA.x, dA.y, dA.z) - dA.w * C) / A.w;
}

size_t bsplinePieceCount(const Curve& c) {
    const Basis b(c);
    if (b.closed || c.knots.empty()) return b.count() - static_cast<size_t>(b.p);  // every span non-empty
    size_t n = 0;
    for (size_t s = b.firstSpan(); s < b.count(); s = b.nextSpan(s)) ++n;
    return n;
}

BezierPiece bsplinePiece(const Curve& c, size_t i) {
    const Basis b(c);
    size_t s = static_cast<size_t>(b.p) + i;
    if (!b.closed && !c.knots.empty()) {
        s = b.firstSpan();
        for (size_t k = 0; k < i; ++k) s = b.nextSpan(s);
    }
    return pieceOfSpan(b, s);
}

void bsplineSpanPiece(const Curve& c, size_t s, std::vector<Point>& ctrl, std::vector<double>* weights) {
    pieceOfSpanInto(Basis(c), s, ctrl, weights);
}

BSplineSpans::BSplineSpans(const Curve& c) {
    const Basis b(c);
    first_ = b.firstSpan();
    if (b.closed || c.knots.empty()) {  // uniform: every span in the domain is non-empty
        count_ = b.count() > first_ ? b.count() - first_ : 0;
        return;
    }
    bool simple = true;
    for (size_t s = first_; s < b.count() && simple; ++s) simple = b.knot(s) < b.knot(s + 1);
    if (simple) {
        count_ = b.count() > first_ ? b.count() - first_ : 0;
        return;
    }
    for (size_t s = first_; s < b.count(); s = b.nextSpan(s)) table_.push_back(static_cast<std::uint32_t>(s));
    count_ = table_.size();
}

size_t BSplineSpans::pieceAtOrAfter(size_t s) const {
    if (table_.empty()) return s <= first_ ? 0 : std::min(s - first_, count_);
    return static_cast<size_t>(std::lower_bound(table_.begin(), table_.end(), s) - table_.begin());
}

std::vector<BezierPiece> bsplineBezierPieces(const Curve& c) {
    const Basis b(c);
    std::vector<BezierPiece> out;
    for (size_t s = b.firstSpan(); s < b.count(); s = b.nextSpan(s)) out.push_back(pieceOfSpan(b, s));
    return out;
}

std::optional<Curve> bsplineInsertKnot(const Curve& c, double u) {
    if (c.kind != CurveKind::BSpline || c.closed || bsplineIssue(c)) return std::nullopt;
    const Basis b(c);
    if (!(u >= b.t0() && u <= b.t1())) return std::nullopt;
    const std::vector<double> U = bsplineKnots(c);
    const int p = b.p;
    const auto mult = static_cast<int>(std::count(U.begin(), U.end(), u));
    if (mult >= p) return std::nullopt;
    // The span with u_k <= u < u_(k+1) (the last non-empty one at the end of the domain).
    const size_t k = b.span(u);
    // Q_i = (1 - a_i) P_(i-1) + a_i P_i for k-p+1 <= i <= k, a_i = (u - u_i) / (u_(i+p) - u_i); the others keep.
    std::vector<HPoint> Q;
    Q.reserve(b.m + 1);
    for (size_t i = 0; i <= b.m; ++i) {
        if (i + static_cast<size_t>(p) <= k) Q.push_back(b.point(i));
        else if (i > k) Q.push_back(b.point(i - 1));
        else {
            const double a = (u - U[i]) / (U[i + static_cast<size_t>(p)] - U[i]);
            Q.push_back((1.0 - a) * b.point(i - 1) + a * b.point(i));
        }
    }
    Curve r = c;
    r.knots = U;
    r.knots.insert(r.knots.begin() + static_cast<std::ptrdiff_t>(k) + 1, u);
    r.points.clear();
    r.weights.clear();
    for (const HPoint& q : Q) {
        r.points.push_back(project(q));
        if (!c.weights.empty()) r.weights.push_back(q.w);
    }
    if (r.dim == 2)
        for (Point& q : r.points) q.z = 0.0;
    return r;
}

}  // namespace splinelab
