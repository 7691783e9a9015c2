// A bspline's patches one at a time (CurvePatches over BSplineSpans): for its own knots with repeated (empty) spans,
// unclamped ends and weights, every patch is bsplineBezierPieces' piece and the Cox-de Boor sum on its span, and
// patchesTouchedBy names exactly the patches a moved control point (or weight) changes.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "curves/bezier.hpp"
#include "curves/bspline.hpp"
#include "curves/patches.hpp"
#include "test_support.hpp"

using namespace splinelab;
using splinelab::test::basisTableLD;
using splinelab::test::bernsteinLD;
using splinelab::test::dist;

namespace {

struct Case {
    const char* name;
    Curve c;
};

Curve bspline(size_t m, int p, std::vector<double> knots, bool rational, bool closed, std::mt19937& rng) {
    std::uniform_real_distribution<double> U(-100, 100), W(0.25, 4.0);
    Curve c;
    c.kind = CurveKind::BSpline;
    c.dim = 2;
    c.degree = p;
    c.closed = closed;
    for (size_t i = 0; i < m; ++i) c.points.push_back(Point(U(rng), U(rng), 0.0));
    if (rational)
        for (size_t i = 0; i < m; ++i) c.weights.push_back(W(rng));
    c.knots = std::move(knots);
    return c;
}

// The curves: default, closed and custom knot vectors (interior knots repeated up to p times, so that spans are
// empty; ends clamped, partly clamped, or not at all), each polynomial and rational.
std::vector<Case> cases() {
    std::mt19937 rng(17);
    std::vector<Case> out;
    for (int rational = 0; rational < 2; ++rational) {
        const bool r = rational == 1;
        out.push_back({r ? "nurbs default cubic" : "default cubic", bspline(9, 3, {}, r, false, rng)});
        out.push_back({r ? "nurbs default quadratic" : "default quadratic", bspline(6, 2, {}, r, false, rng)});
        out.push_back({r ? "nurbs closed cubic" : "closed cubic", bspline(7, 3, {}, r, true, rng)});
        out.push_back({r ? "nurbs closed, m = p + 1" : "closed, m = p + 1", bspline(4, 3, {}, r, true, rng)});
        // m = 10, p = 3: 14 knots; a double knot, a triple (full multiplicity) knot.
        out.push_back({r ? "nurbs repeated knots" : "repeated knots",
                       bspline(10, 3, {0, 0, 0, 0, 0.5, 1.5, 1.5, 2, 3, 3, 3, 4.25, 4.25, 4.25}, r, false, rng)});
        // Unclamped: spans below p and above m are outside the domain [u_p, u_m] = [3, 9].
        out.push_back({r ? "nurbs unclamped" : "unclamped",
                       bspline(9, 3, {0, 1, 2, 3, 4, 5, 5, 6, 7, 8, 9, 10, 11}, r, false, rng)});
        // Partly clamped ends and an empty span next to each end of the domain.
        out.push_back({r ? "nurbs partly clamped" : "partly clamped",
                       bspline(8, 3, {0, 0, 1, 1, 2, 2, 2, 3, 4, 4, 5, 5}, r, false, rng)});
        // Degree 4 with a knot of multiplicity 4 and one of 2; degree 1 unclamped at its start.
        out.push_back({r ? "nurbs quartic" : "quartic",
                       bspline(11, 4, {0, 0, 0, 0, 0, 1, 2, 2, 2, 2, 3, 3.5, 3.5, 4, 4, 4}, r, false, rng)});
        out.push_back({r ? "nurbs linear" : "linear", bspline(5, 1, {-1, 0, 1, 2, 3.5, 4, 4}, r, false, rng)});
    }
    for (Case& k : out) EXPECT_FALSE(curveProblem(k.c).has_value()) << k.name << ": " << *curveProblem(k.c);
    return out;
}

// The knot vector and the basis functions' points and weights, periodic ones written out for a closed curve
// (u_i = i - p, i = 0 .. m + 2p; N_i uses P_(i mod m)), from the document's definition.
struct Unrolled {
    std::vector<double> u;
    std::vector<Point> P;
    std::vector<double> w;
};
Unrolled unrolled(const Curve& c) {
    const size_t m = c.points.size(), p = static_cast<size_t>(c.degree);
    Unrolled r;
    const size_t count = c.closed ? m + p : m;
    for (size_t i = 0; i < count; ++i) {
        r.P.push_back(c.points[i % m]);
        r.w.push_back(c.weights.empty() ? 1.0 : c.weights[i % m]);
    }
    if (c.closed)
        for (size_t i = 0; i < count + p + 1; ++i) r.u.push_back(static_cast<double>(i) - static_cast<double>(p));
    else if (c.knots.empty())
        for (size_t i = 0; i < m + p + 1; ++i)
            r.u.push_back(std::clamp(static_cast<double>(i) - static_cast<double>(p), 0.0, static_cast<double>(m - p)));
    else r.u = c.knots;
    return r;
}

// sum N_i,p(t) w_i P_i / sum N_i,p(t) w_i in long double.
Point coxDeBoorSum(const Unrolled& r, int p, double t) {
    const std::vector<long double> N = basisTableLD(r.u, p, t);
    long double x = 0, y = 0, W = 0;
    for (size_t i = 0; i < r.P.size(); ++i) {
        x += N[i] * r.w[i] * r.P[i].x;
        y += N[i] * r.w[i] * r.P[i].y;
        W += N[i] * r.w[i];
    }
    return Point(static_cast<double>(x / W), static_cast<double>(y / W), 0.0);
}

// sum B_k(mu) w_k Q_k / sum B_k(mu) w_k in long double (w = 1 when empty).
Point bezierSum(const std::vector<Point>& Q, const std::vector<double>& w, double mu) {
    const int n = static_cast<int>(Q.size()) - 1;
    long double x = 0, y = 0, W = 0;
    for (int k = 0; k <= n; ++k) {
        const long double b = bernsteinLD(n, k, mu) * (w.empty() ? 1.0L : w[static_cast<size_t>(k)]);
        x += b * Q[static_cast<size_t>(k)].x;
        y += b * Q[static_cast<size_t>(k)].y;
        W += b;
    }
    return Point(static_cast<double>(x / W), static_cast<double>(y / W), 0.0);
}

// Patches whose control points or weights differ between the two views of curves with the same knots.
std::set<size_t> changedPatches(const CurvePatches& a, const CurvePatches& b) {
    std::set<size_t> out;
    for (size_t j = 0; j < a.count(); ++j) {
        const BezierPiece x = a.patch(j), y = b.patch(j);
        if (!(x.ctrl == y.ctrl) || !(x.weights == y.weights)) out.insert(j);
    }
    return out;
}

std::set<size_t> named(const std::vector<PatchRange>& ranges) {
    std::set<size_t> out;
    for (const PatchRange& r : ranges)
        for (size_t j = r.first; j < r.last; ++j) out.insert(j);
    return out;
}

}  // namespace

TEST(BSplinePatches, EveryPatchIsTheBezierPieceAndTheCoxDeBoorSumOnItsSpan) {
    for (const Case& k : cases()) {
        const Curve& c = k.c;
        const int p = c.degree;
        const CurvePatches patches(c);
        const std::vector<BezierPiece> pieces = bsplineBezierPieces(c);
        ASSERT_EQ(patches.count(), pieces.size()) << k.name;
        ASSERT_EQ(patches.count(), patchCount(c)) << k.name;
        const Unrolled r = unrolled(c);
        std::vector<Point> scratch;
        std::vector<double> weights{42.0};
        for (size_t j = 0; j < patches.count(); ++j) {
            const BezierPiece piece = patches.patch(j);
            EXPECT_EQ(piece.ctrl, pieces[j].ctrl) << k.name << " patch " << j;
            EXPECT_EQ(piece.weights, pieces[j].weights) << k.name << " patch " << j;
            EXPECT_EQ(piece.t0, pieces[j].t0) << k.name << " patch " << j;
            EXPECT_EQ(piece.t1, pieces[j].t1) << k.name << " patch " << j;
            EXPECT_EQ(piece.weights.size(), c.weights.empty() ? 0u : static_cast<size_t>(p) + 1) << k.name;
            const std::span<const Point> P = patches.controls(j, scratch, &weights);
            EXPECT_EQ(std::vector<Point>(P.begin(), P.end()), piece.ctrl) << k.name << " patch " << j;
            EXPECT_EQ(weights, piece.weights) << k.name << " patch " << j;
            EXPECT_EQ(patches.degree(j), p);
            // The patch's knot span: non-empty, its interval, and the patches in the order of their spans.
            const size_t s = patches.knotSpan(j);
            EXPECT_EQ(r.u[s], piece.t0) << k.name << " patch " << j;
            EXPECT_EQ(r.u[s + 1], piece.t1) << k.name << " patch " << j;
            EXPECT_LT(piece.t0, piece.t1) << k.name << " patch " << j;
            if (j > 0) {
                EXPECT_EQ(pieces[j - 1].t1, piece.t0) << k.name << " patch " << j;
            }
            for (int q = 0; q <= 10; ++q) {
                const double mu = q < 10 ? q / 10.0 : 0.999;
                const double t = piece.t0 + mu * (piece.t1 - piece.t0);
                EXPECT_LT(dist(bezierSum(piece.ctrl, piece.weights, mu), coxDeBoorSum(r, p, t)), 1e-10)
                    << k.name << " patch " << j << " mu " << mu;
                const PatchAt at = patches.at(t);
                EXPECT_EQ(at.index, j) << k.name << " t " << t;
            }
        }
        // The domain ends where the patches do.
        const Domain d = curveDomain(c);
        EXPECT_EQ(patches.interval(0).t0, d.t0) << k.name;
        EXPECT_EQ(patches.interval(patches.count() - 1).t1, d.t1) << k.name;
    }
}

// Moving control point i (or scaling its weight) changes exactly the patches patchesTouchedBy names: the non-empty
// knot spans i .. i + p (mod m when closed), found here by comparing every patch before and after.
TEST(BSplinePatches, TouchedByIsExactlyThePatchesAMovedPointChanges) {
    for (const Case& k : cases()) {
        const Curve& c = k.c;
        const CurvePatches before(c);
        const size_t m = c.points.size();
        for (size_t i = 0; i < m; ++i) {
            const std::set<size_t> rule = named(patchesTouchedBy(c, i, i));
            EXPECT_EQ(named(patchesTouchedBy(before, i, i)), rule) << k.name << " point " << i;
            Curve moved = c;
            moved.points[i] += Point(7.5, -3.25, 0);
            EXPECT_EQ(changedPatches(before, CurvePatches(moved)), rule) << k.name << " point " << i;
            if (!c.weights.empty()) {
                Curve heavier = c;
                heavier.weights[i] *= 1.75;
                EXPECT_EQ(changedPatches(before, CurvePatches(heavier)), rule) << k.name << " weight " << i;
            }
            // A run of points: the union of what each changes.
            if (i + 2 < m) {
                std::set<size_t> run;
                for (size_t q = i; q <= i + 2; ++q)
                    for (size_t j : named(patchesTouchedBy(c, q, q))) run.insert(j);
                EXPECT_EQ(named(patchesTouchedBy(c, i, i + 2)), run) << k.name << " points " << i << ".." << i + 2;
                EXPECT_EQ(named(patchesTouchedBy(before, i, i + 2)), run) << k.name << " points " << i << ".." << i + 2;
            }
        }
    }
}

// Spans made once serve every later view of the curve while only its points and weights move.
TEST(BSplinePatches, SpansMadeOnceServeTheMovedCurve) {
    for (const Case& k : cases()) {
        const auto spans = std::make_shared<const BSplineSpans>(k.c);
        EXPECT_EQ(spans->count(), patchCount(k.c)) << k.name;
        Curve moved = k.c;
        for (Point& q : moved.points) q = Point(q.y, -q.x, 0.0);
        const CurvePatches fresh(moved), kept(moved, spans);
        ASSERT_EQ(kept.count(), fresh.count()) << k.name;
        for (size_t j = 0; j < fresh.count(); ++j) {
            EXPECT_EQ(kept.patch(j).ctrl, fresh.patch(j).ctrl) << k.name << " patch " << j;
            EXPECT_EQ(kept.interval(j).t0, fresh.interval(j).t0) << k.name << " patch " << j;
        }
    }
}
