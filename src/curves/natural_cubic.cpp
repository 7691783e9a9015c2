// The natural (and clamped, and periodic) cubic spline through knots at unit spacing: its tridiagonal system, solved
// whole or, for one knot of a long curve, on a window whose error is below rounding.
#include "curves/natural_cubic.hpp"

#include <algorithm>
#include <cmath>

#include "curves/kind_facts.hpp"

namespace splinelab {
namespace {

inline constexpr long kWindow = static_cast<long>(kNaturalCubicWindow);  // half-width of the one-knot solve
inline constexpr size_t kWholeSolveBelow = 4 * kWindow;  // shorter curves: the whole system, even for one knot

struct Row {
    double a = 0, b = 1, c = 0;  // coefficients of D_(i-1), D_i, D_(i+1)
    Point r{0.0};
};

// Thomas' algorithm on rows[0..n-1] (rows[0].a and rows[n-1].c ignored).
std::vector<Point> solveTridiagonal(std::vector<Row> rows) {
    const size_t n = rows.size();
    std::vector<Point> x(n);
    if (n == 0) return x;
    rows[0].c /= rows[0].b;
    rows[0].r /= rows[0].b;
    for (size_t i = 1; i < n; ++i) {
        const double den = rows[i].b - rows[i].a * rows[i - 1].c;
        rows[i].c /= den;
        rows[i].r = (rows[i].r - rows[i].a * rows[i - 1].r) / den;
    }
    x[n - 1] = rows[n - 1].r;
    for (size_t i = n - 1; i-- > 0;) x[i] = rows[i].r - rows[i].c * x[i + 1];
    return x;
}

// Every row D_(i-1) + 4 D_i + D_(i+1) = r_i with indices mod n (n >= 3): Sherman-Morrison on the tridiagonal part
// with the corners moved onto the diagonal (Numerical Recipes' cyclic solver, gamma = -b_0).
std::vector<Point> solveCyclic(const std::vector<Point>& r) {
    const size_t n = r.size();
    const double gamma = -4.0;
    std::vector<Row> rows(n);
    for (size_t i = 0; i < n; ++i) rows[i] = Row{1.0, 4.0, 1.0, r[i]};
    rows[0].b = 4.0 - gamma;
    rows[n - 1].b = 4.0 - 1.0 * 1.0 / gamma;
    const std::vector<Point> x = solveTridiagonal(rows);
    for (size_t i = 0; i < n; ++i) rows[i].r = Point(0.0);
    rows[0].r = Point(gamma);
    rows[n - 1].r = Point(1.0);
    const std::vector<Point> z = solveTridiagonal(rows);
    const Point fact = (x[0] + x[n - 1] / gamma) / (Point(1.0) + z[0] + z[n - 1] / gamma);
    std::vector<Point> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = x[i] - fact * z[i];
    return out;
}

// The rows of the knots lo..hi (global indices; wrapped mod n when closed). A row that is a true end gets its end
// condition; a cut (a window edge inside the curve) gets D = known[i] when known is given, else the central
// difference there.
std::vector<Point> solveRange(const Curve& c, long lo, long hi, const std::vector<Point>* known = nullptr) {
    const auto n = static_cast<long>(c.points.size());
    auto K = [&](long i) { return c.points[static_cast<size_t>(((i % n) + n) % n)]; };
    std::vector<Row> rows;
    rows.reserve(static_cast<size_t>(hi - lo + 1));
    for (long i = lo; i <= hi; ++i) {
        Row row{1.0, 4.0, 1.0, 3.0 * (K(i + 1) - K(i - 1))};
        const bool first = !c.closed && i == 0, last = !c.closed && i == n - 1;
        if (first && c.endTangents[0]) row = Row{0.0, 1.0, 0.0, *c.endTangents[0]};
        else if (first) row = Row{0.0, 2.0, 1.0, 3.0 * (K(1) - K(0))};
        else if (last && c.endTangents[1]) row = Row{0.0, 1.0, 0.0, *c.endTangents[1]};
        else if (last) row = Row{1.0, 2.0, 0.0, 3.0 * (K(n - 1) - K(n - 2))};
        else if ((i == lo || i == hi) && known) row = Row{0.0, 1.0, 0.0, (*known)[static_cast<size_t>(((i % n) + n) % n)]};
        else if (i == lo || i == hi) row = Row{0.0, 1.0, 0.0, 0.5 * (K(i + 1) - K(i - 1))};
        rows.push_back(row);
    }
    return solveTridiagonal(std::move(rows));
}

}  // namespace

std::optional<CurveIssue> naturalCubicIssue(const Curve& c) {
    const size_t n = c.points.size();
    if (const PointCount& count = kindFacts(CurveKind::NaturalCubic).count; !count.allows(n))
        return CurveIssue{"points", std::string(count.rule) + ", got " + std::to_string(n)};
    if (c.closed && n < 3) return CurveIssue{"points", "a closed natural-cubic needs at least 3 knots, got " + std::to_string(n)};
    if (c.closed && (c.endTangents[0] || c.endTangents[1]))
        return CurveIssue{"end_tangents", "a closed natural-cubic has no ends"};
    for (size_t k = 0; k < 2; ++k)
        if (c.endTangents[k] && !isPointOfDim(*c.endTangents[k], c.dim))
            return CurveIssue{"end_tangents[" + std::to_string(k) + "]", "not a finite " + std::to_string(c.dim) + "D vector"};
    return std::nullopt;
}

std::vector<Point> naturalCubicDerivatives(std::span<const Point> knots, const std::array<std::optional<Point>, 2>& ends,
                                           bool closed) {
    const size_t n = knots.size();
    if (n < 2) return std::vector<Point>(n, Point(0.0));
    if (closed && n >= 3) {
        std::vector<Point> r(n);
        for (size_t i = 0; i < n; ++i) r[i] = 3.0 * (knots[(i + 1) % n] - knots[(i + n - 1) % n]);
        return solveCyclic(r);
    }
    Curve c;
    c.points.assign(knots.begin(), knots.end());
    c.endTangents = ends;
    return solveRange(c, 0, static_cast<long>(n) - 1);
}

Point naturalCubicDerivativeAt(const Curve& c, size_t i) {
    const size_t n = c.points.size();
    if (n < kWholeSolveBelow) return naturalCubicDerivatives(c.points, c.endTangents, c.closed)[i];
    const long li = static_cast<long>(i), ln = static_cast<long>(n);
    long lo = li - kWindow, hi = li + kWindow;
    if (!c.closed) {
        lo = std::max(lo, 0L);
        hi = std::min(hi, ln - 1);
    }
    return solveRange(c, lo, hi)[static_cast<size_t>(li - lo)];
}

NaturalCubicRows naturalCubicRowsMovedBy(const Curve& c, size_t first, size_t last) {
    const auto n = static_cast<long>(c.points.size());
    NaturalCubicRows rows{static_cast<long>(first) - 1 - kWindow, static_cast<long>(last) + 1 + kWindow, false};
    if (c.closed) {
        rows.whole = rows.hi - rows.lo + 1 >= n;  // round the whole loop (the cuts would meet)
    } else {
        rows.lo = std::max(rows.lo, 0L);
        rows.hi = std::min(rows.hi, n - 1);
        rows.whole = rows.lo == 0 && rows.hi == n - 1;
    }
    if (rows.whole) rows = {0, n - 1, true};
    return rows;
}

void updateNaturalCubicDerivatives(const Curve& c, size_t first, size_t last, std::vector<Point>& D) {
    const auto n = static_cast<long>(c.points.size());
    const NaturalCubicRows rows = naturalCubicRowsMovedBy(c, first, last);
    if (rows.whole) {
        D = naturalCubicDerivatives(c.points, c.endTangents, c.closed);
        return;
    }
    // An open curve's window that reaches an end has its end row there, not a cut: solveRange tells them apart.
    const std::vector<Point> x = solveRange(c, rows.lo, rows.hi, &D);
    for (long i = rows.lo; i <= rows.hi; ++i) D[static_cast<size_t>(((i % n) + n) % n)] = x[static_cast<size_t>(i - rows.lo)];
}

size_t naturalCubicPieceCount(const Curve& c) {
    const size_t n = c.points.size();
    if (n < 2) return 0;
    return c.closed ? n : n - 1;
}

std::array<Point, 4> naturalCubicPiece(const Curve& c, size_t i) {
    const size_t n = c.points.size(), j = (i + 1) % n;
    const Point& a = c.points[i];
    const Point& b = c.points[j];
    return {a, a + naturalCubicDerivativeAt(c, i) / 3.0, b - naturalCubicDerivativeAt(c, j) / 3.0, b};
}

std::array<Point, 4> naturalCubicPieceFrom(const Curve& c, std::span<const Point> D, size_t i) {
    const size_t j = (i + 1) % c.points.size();
    return {c.points[i], c.points[i] + D[i] / 3.0, c.points[j] - D[j] / 3.0, c.points[j]};
}

std::vector<BezierPiece> naturalCubicBezierPieces(const Curve& c) {
    const size_t count = naturalCubicPieceCount(c);
    const std::vector<Point> D = naturalCubicDerivatives(c.points, c.endTangents, c.closed);
    std::vector<BezierPiece> out;
    out.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        const std::array<Point, 4> q = naturalCubicPieceFrom(c, D, i);
        out.push_back({{q.begin(), q.end()}, static_cast<double>(i), static_cast<double>(i + 1), {}});
    }
    return out;
}

}  // namespace splinelab
