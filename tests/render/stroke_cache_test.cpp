// The per-patch stroke cache (no GL): after random edits, followed or found by comparison, every chunk in view
// holds exactly the segments of a fresh flattening of the whole curve; a moved knot re-flattens only the patches
// the mathematics says it changes; chunks out of view are not flattened.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "curves/bezier.hpp"
#include "curves/natural_cubic.hpp"
#include "render/stroke_cache.hpp"

namespace splinelab {
namespace {

struct Rng {
    std::mt19937_64 gen;
    explicit Rng(std::uint64_t seed) : gen(seed) {}
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
    int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(gen); }
};

Curve wavyHermite(int knots, bool closed, Rng& r) {
    Curve c;
    c.kind = CurveKind::Hermite;
    c.closed = closed;
    for (int i = 0; i < knots; ++i)
        c.points.push_back(Point(i * 1000.0 / knots, 300 + 150 * std::sin(i * 0.37) + r.uniform(-20, 20), 0.0));
    return c;
}

Curve wavySpline(int patches, Rng& r) {
    Curve c;
    c.kind = CurveKind::BezierSpline;
    for (int i = 0; i <= 3 * patches; ++i)
        c.points.push_back(Point(i * 1000.0 / (3 * patches), 300 + r.uniform(-150, 150), 0.0));
    return c;
}

// Every chunk in view against the fresh flattening of its patches (the whole curve flattened at once).
void expectMatchesFreshFlattening(const StrokeCache& cache, std::span<const Curve> curves, const ViewTransform& view,
                                  double tol, const std::string& context) {
    ASSERT_EQ(cache.size(), curves.size()) << context;
    for (size_t i = 0; i < curves.size(); ++i) {
        const CurveStrokes& cs = cache.curve(static_cast<int>(i));
        if (curves[i].hidden || !cs.valid) continue;
        const PixelPolyline fresh = flattenToPixels(curves[i], view, tol);
        const std::vector<StrokeSegment> all = strokeSegments(fresh.points);
        for (const StrokeChunk& k : cs.chunks) {
            const bool shouldShow = !cs.piecewise || boundsInView(k.lo, k.hi, view, kCullMarginPx);
            ASSERT_EQ(k.inView, shouldShow) << context;
            if (!k.inView) continue;
            ASSERT_TRUE(k.built) << context;
            size_t from = 0, to = all.size();
            if (cs.piecewise) {
                from = static_cast<size_t>(fresh.pieceStart[static_cast<size_t>(k.firstPatch)]);
                const int end = k.firstPatch + k.patchCount;
                to = end < cs.patches ? static_cast<size_t>(fresh.pieceStart[static_cast<size_t>(end)]) : all.size();
            }
            ASSERT_EQ(k.segments.size(), to - from) << context << ", curve " << i << ", chunk at patch " << k.firstPatch;
            for (size_t s = 0; s < k.segments.size(); ++s) {
                ASSERT_EQ(k.segments[s].a, all[from + s].a) << context << ", segment " << s;
                ASSERT_EQ(k.segments[s].b, all[from + s].b) << context << ", segment " << s;
            }
        }
        // Bounds hold every control point of their patches, so culling never drops a visible piece.
        if (cs.piecewise) {
            const CurvePatches patches(curves[i]);  // once: a natural cubic's is a whole solve
            for (const StrokeChunk& k : cs.chunks)
                for (int p = k.firstPatch; p < k.firstPatch + k.patchCount; ++p)
                    for (const Point& q : patches.patch(static_cast<size_t>(p)).ctrl)
                        ASSERT_TRUE(q.x >= k.lo.x && q.x <= k.hi.x && q.y >= k.lo.y && q.y <= k.hi.y) << context;
        }
    }
}

// A knot of a central-difference Hermite spline reaches patches i-2..i+1; a spline's inner control point its
// patch, a joint the two patches it joins.
TEST(StrokeCache, AMoveFlattensOnlyThePatchesItChanges) {
    Rng r(11);
    std::vector<Curve> curves{wavyHermite(5000, false, r), wavySpline(3000, r)};
    const ViewTransform view = ViewTransform::fit(Box2{{0, 0}, {1000, 600}}, {1000, 600});
    StrokeCache cache;
    SceneEdits edits;
    edits.all();
    cache.update(curves, view, 0.25, &edits);
    EXPECT_EQ(cache.lastStats().patchesFlattened, 4999 + 3000);
    edits.clear();
    cache.update(curves, view, 0.25, &edits);
    EXPECT_EQ(cache.lastStats().patchesFlattened, 0);

    curves[0].points[2500].y += 7;
    edits.points(0, 2500, 2500);
    cache.update(curves, view, 0.25, &edits);
    EXPECT_EQ(cache.lastStats().patchesFlattened, 4);  // 2498, 2499, 2500, 2501
    edits.clear();

    curves[0].points[0].y += 7;  // an end: its one-sided gradient and knot 1's central difference
    edits.points(0, 0, 0);
    cache.update(curves, view, 0.25, &edits);
    EXPECT_EQ(cache.lastStats().patchesFlattened, 2);
    edits.clear();

    curves[1].points[301].y += 7;  // inside patch 100
    edits.points(1, 301, 301);
    cache.update(curves, view, 0.25, &edits);
    EXPECT_EQ(cache.lastStats().patchesFlattened, 1);
    edits.clear();

    curves[1].points[300].y += 7;  // the joint of patches 99 and 100
    edits.points(1, 300, 300);
    cache.update(curves, view, 0.25, &edits);
    EXPECT_EQ(cache.lastStats().patchesFlattened, 2);
    expectMatchesFreshFlattening(cache, curves, view, 0.25, "after the moves");
}

// A control point of a bspline of uniform knots is in the support of p + 1 basis functions, knot spans i .. i + p,
// which are segments i - p .. i of the domain; a catmull-rom knot is used by the segments i - 2 .. i + 1 (each
// segment by its four knots j - 1 .. j + 2). A drag in a long one re-flattens only those, and the strokes stay
// those of a fresh flattening.
TEST(StrokeCache, ADragInALongBSplineOrCatmullRomFlattensOnlyItsSegments) {
    struct Case {
        CurveKind kind;
        int degree;
        bool closed;
    };
    const Case cases[] = {{CurveKind::BSpline, 3, false}, {CurveKind::BSpline, 2, false}, {CurveKind::BSpline, 5, false},
                          {CurveKind::BSpline, 3, true},  {CurveKind::CatmullRom, 3, false}, {CurveKind::CatmullRom, 3, true}};
    const ViewTransform view = ViewTransform::fit(Box2{{0, 0}, {1000, 600}}, {1000, 600});
    for (const Case& k : cases) {
        Rng r(13);
        const int n = 3000;
        Curve c;
        c.kind = k.kind;
        c.degree = k.degree;
        c.closed = k.closed;
        for (int i = 0; i < n; ++i) c.points.push_back(Point(20 + i * 960.0 / n, 300 + 150 * std::sin(i * 0.37) + r.uniform(-20, 20), 0.0));
        std::vector<Curve> curves{c};
        StrokeCache cache;
        SceneEdits edits;
        edits.all();
        cache.update(curves, view, 0.25, &edits);
        ASSERT_TRUE(cache.curve(0).piecewise);
        const int segments = k.kind == CurveKind::BSpline ? (k.closed ? n : n - k.degree) : (k.closed ? n : n - 1);
        for (int step = 0; step < 24; ++step) {
            const int i = step < 4 ? (step % 2 ? n - 1 - step / 2 : step / 2) : r.integer(0, n - 1);  // the ends too
            curves[0].points[static_cast<size_t>(i)].y += r.uniform(-9, 9);
            edits.clear();
            edits.points(0, i, i);
            cache.update(curves, view, 0.25, &edits);
            const int lo = k.kind == CurveKind::BSpline ? i - k.degree : i - 2, hi = k.kind == CurveKind::BSpline ? i : i + 1;
            const int expected = k.closed ? hi - lo + 1 : std::min(hi, segments - 1) - std::max(lo, 0) + 1;
            EXPECT_EQ(cache.lastStats().patchesFlattened, expected) << kindName(k.kind) << " point " << i;
        }
        expectMatchesFreshFlattening(cache, curves, view, 0.25, std::string(kindName(k.kind)) + " after the drag");
    }
}

// A NURBS and a bspline with its own knots (interior knots repeated, so that some spans are empty): control point i
// reaches the non-empty knot spans among i .. i + p, one patch each, counted here from the knot vector. A drag
// re-flattens only those, the strokes stay those of a fresh flattening, and every point's marker lies in the
// bounds of the one chunk that draws it.
TEST(StrokeCache, ADragInALongNurbsOrCustomKnotBSplineFlattensOnlyItsSpans) {
    struct Case {
        const char* name;
        int degree;
        bool closed, rational, ownKnots;
    };
    const Case cases[] = {{"nurbs", 3, false, true, false},
                          {"closed nurbs", 3, true, true, false},
                          {"own knots", 3, false, false, true},
                          {"nurbs with own knots", 4, false, true, true}};
    const ViewTransform view = ViewTransform::fit(Box2{{0, 0}, {1000, 600}}, {1000, 600});
    for (const Case& k : cases) {
        Rng r(29);
        const int n = 3000, p = k.degree;
        Curve c;
        c.kind = CurveKind::BSpline;
        c.degree = p;
        c.closed = k.closed;
        for (int i = 0; i < n; ++i) c.points.push_back(Point(20 + i * 960.0 / n, 300 + 150 * std::sin(i * 0.37) + r.uniform(-20, 20), 0.0));
        if (k.rational)
            for (int i = 0; i < n; ++i) c.weights.push_back(r.uniform(0.3, 3.0));
        if (k.ownKnots) {  // clamped; every third interior value doubled, every seventh repeated p times
            c.knots.assign(static_cast<size_t>(p) + 1, 0.0);
            double x = 0;
            for (int v = 1; c.knots.size() < static_cast<size_t>(n); ++v) {
                x += r.uniform(0.5, 2.0);
                const int repeat = v % 7 == 0 ? p : v % 3 == 0 ? 2 : 1;
                for (int q = 0; q < repeat && c.knots.size() < static_cast<size_t>(n); ++q) c.knots.push_back(x);
            }
            c.knots.insert(c.knots.end(), static_cast<size_t>(p) + 1, x + 1.0);
        }
        ASSERT_FALSE(curveProblem(c).has_value()) << k.name << ": " << *curveProblem(c);
        // The knot vector in use and its non-empty spans in the domain (knot spans p .. count - 1).
        const size_t count = k.closed ? static_cast<size_t>(n + p) : static_cast<size_t>(n);
        std::vector<double> u = c.knots;
        if (u.empty())
            for (size_t i = 0; i < count + static_cast<size_t>(p) + 1; ++i)
                u.push_back(k.closed ? static_cast<double>(i) - p : std::clamp(static_cast<double>(i) - p, 0.0, static_cast<double>(n - p)));
        auto nonEmpty = [&](size_t s) { return s >= static_cast<size_t>(p) && s < count && u[s] < u[s + 1]; };
        int segments = 0;
        for (size_t s = 0; s < count; ++s) segments += nonEmpty(s) ? 1 : 0;
        std::vector<Curve> curves{c};
        StrokeCache cache;
        SceneEdits edits;
        edits.all();
        cache.update(curves, view, 0.25, &edits);
        ASSERT_TRUE(cache.curve(0).piecewise) << k.name;
        ASSERT_EQ(cache.curve(0).patches, segments) << k.name;
        for (int step = 0; step < 24; ++step) {
            const int i = step < 4 ? (step % 2 ? n - 1 - step / 2 : step / 2) : r.integer(0, n - 1);  // the ends too
            curves[0].points[static_cast<size_t>(i)].y += r.uniform(-9, 9);
            if (k.rational && step % 3 == 0) curves[0].weights[static_cast<size_t>(i)] *= r.uniform(0.5, 2.0);
            edits.clear();
            edits.points(0, i, i);
            cache.update(curves, view, 0.25, &edits);
            // Spans i .. i + p; closed, spans j with j - p = i - p .. i modulo n (every span non-empty): p + 1 of them.
            int expected = 0;
            if (k.closed) expected = p + 1;
            else
                for (size_t s = static_cast<size_t>(i); s <= static_cast<size_t>(i + p); ++s) expected += nonEmpty(s) ? 1 : 0;
            EXPECT_EQ(cache.lastStats().patchesFlattened, expected) << k.name << " point " << i;
        }
        expectMatchesFreshFlattening(cache, curves, view, 0.25, std::string(k.name) + " after the drag");
        const CurveStrokes& cs = cache.curve(0);
        int next = 0;
        for (const StrokeChunk& ch : cs.chunks) {
            EXPECT_EQ(ch.firstPoint, next) << k.name;
            next = ch.firstPoint + ch.pointCount;
            for (int q = ch.firstPoint; q < next; ++q) {
                const Point& P = curves[0].points[static_cast<size_t>(q)];
                EXPECT_TRUE(P.x >= ch.lo.x && P.x <= ch.hi.x && P.y >= ch.lo.y && P.y <= ch.hi.y) << k.name << " point " << q;
            }
        }
        EXPECT_EQ(next, n) << k.name;
    }
}

// A natural cubic's knot moves every patch, by amounts that decay about 0.268 a knot away: a drag re-flattens the
// patches whose control points moved by more than the tolerance since they were flattened, a handful, and every
// patch left as it was lies within the tolerance of the exact new curve (its control points did not move farther,
// and a Bezier is a convex combination of them), checked against the patches of a fresh solve.
TEST(StrokeCache, ADragInALongNaturalCubicFlattensWhatMovedByMoreThanTheTolerance) {
    const ViewTransform view = ViewTransform::fit(Box2{{0, 0}, {1000, 600}}, {1000, 600});
    const double tol = 0.25;
    for (bool closed : {false, true}) {
        Rng r(14);
        const int n = 3000;
        Curve c;
        c.kind = CurveKind::NaturalCubic;
        c.closed = closed;
        for (int i = 0; i < n; ++i) c.points.push_back(Point(20 + i * 960.0 / n, 300 + 150 * std::sin(i * 0.37) + r.uniform(-20, 20), 0.0));
        std::vector<Curve> curves{c};
        StrokeCache cache;
        SceneEdits edits;
        edits.all();
        cache.update(curves, view, tol, &edits);
        ASSERT_TRUE(cache.curve(0).piecewise);
        // The strokes as each patch was flattened, to compare with the exact patches.
        const int i = n / 2;
        int most = 0;
        for (int step = 1; step <= 30; ++step) {
            curves[0].points[static_cast<size_t>(i)].y = c.points[static_cast<size_t>(i)].y + 3.0 * step;  // a drag up
            edits.clear();
            edits.points(0, i, i);
            cache.update(curves, view, tol, &edits);
            most = std::max(most, cache.lastStats().patchesFlattened);
        }
        // 3 px a step decays below 0.25 px within two knots either side; the drift of farther patches adds up
        // until it passes the tolerance, and then they are flattened again: a few more.
        EXPECT_LE(most, 16) << (closed ? "closed" : "open");
        EXPECT_GE(most, 2);
        const CurvePatches exact(curves[0]);
        const AxisMap map = view.toPixels();
        const CurveStrokes& cs = cache.curve(0);
        for (const StrokeChunk& k : cs.chunks) {
            ASSERT_TRUE(k.built);
            for (int p = k.firstPatch; p < k.firstPatch + k.patchCount; ++p) {
                // Each stroke vertex of patch p is within tol of the patch as flattened; that patch's control
                // points are within tol of the exact ones: the vertex is within 2 tol of the exact curve.
                const std::size_t local = static_cast<std::size_t>(p - k.firstPatch);
                const std::size_t from = local ? k.patchEnd[local - 1] : 0, to = k.patchEnd[local];
                const BezierPiece piece = exact.patch(static_cast<std::size_t>(p));
                double polygon = 0;  // samples 1/8 px apart at most along the patch
                for (std::size_t q = 1; q < piece.ctrl.size(); ++q)
                    polygon += glm::length(map.apply(piece.ctrl[q]) - map.apply(piece.ctrl[q - 1]));
                const int samples = 16 + static_cast<int>(8 * polygon);
                for (std::size_t sIdx = from; sIdx < to; ++sIdx) {
                    const glm::dvec2 a(k.segments[sIdx].a);
                    double best = 1e300;
                    for (int u = 0; u <= samples; ++u) {
                        const Point q = map.apply(bezierEval(piece.ctrl, u / double(samples)));
                        const glm::dvec2 pq(q.x, q.y);
                        best = std::min(best, glm::length(pq - a));
                    }
                    ASSERT_LE(best, 2 * tol + 0.02) << "patch " << p;
                }
            }
        }
    }
}

// Drags in a long natural cubic (open, clamped, closed; followed by edits or found by comparison): one knot or a
// run, near the ends and inside, two runs in one step, near each other or round a closed curve's seam. Each step
// flattens no more than the patches the moved knots' windows hold, and afterwards the strokes are those of the
// exact curve, a whole solve of the knots as they are: every patch was last flattened from control points within
// the tolerance of the exact ones, and every patch last flattened from the exact ones holds exactly the segments
// of a freshly built cache. Then an edit that is not a point move (the end tangents, the closed flag, an inserted
// knot) solves again whole: every segment is a fresh flattening's.
TEST(StrokeCache, NaturalCubicDragsKeepTheStrokesOfTheExactCurve) {
    const ViewTransform view = ViewTransform::fit(Box2{{0, 0}, {1000, 600}}, {1000, 600});
    const AxisMap map = view.toPixels();
    const double tol = 0.25;
    enum class Ends { Natural, Clamped, Closed };
    for (Ends ends : {Ends::Natural, Ends::Clamped, Ends::Closed})
        for (bool followed : {true, false}) {
            const std::string name = std::string(ends == Ends::Natural ? "natural" : ends == Ends::Clamped ? "clamped" : "closed") +
                                     (followed ? ", followed" : ", compared");
            Rng r(31 + static_cast<int>(ends) + (followed ? 10 : 0));
            const int n = 3000;
            Curve c;
            c.kind = CurveKind::NaturalCubic;
            c.closed = ends == Ends::Closed;
            if (ends == Ends::Clamped) c.endTangents = {Point(30, 40, 0), Point(20, -50, 0)};
            for (int i = 0; i < n; ++i)
                c.points.push_back(Point(20 + i * 960.0 / n, 300 + 150 * std::sin(i * 0.37) + r.uniform(-20, 20), 0.0));
            std::vector<Curve> curves{c};
            StrokeCache cache;
            SceneEdits edits;
            edits.all();
            cache.update(curves, view, tol, followed ? &edits : nullptr);
            ASSERT_TRUE(cache.curve(0).piecewise) << name;
            const int window = static_cast<int>(kNaturalCubicWindow);
            int first = 0, last = 0;
            for (int step = 0; step < 120; ++step) {
                edits.clear();
                std::vector<std::pair<int, int>> runs;
                if (step % 6 != 0) {  // the same knots dragged on
                    runs.push_back({first, last});
                } else {
                    const int where = r.integer(0, 2), span = r.integer(0, 2) == 0 ? r.integer(2, 30) : 1;
                    first = where == 0 ? r.integer(0, 3) : where == 1 ? n - span - r.integer(0, 3) : r.integer(0, n - span);
                    last = first + span - 1;
                    runs.push_back({first, last});
                    if (r.integer(0, 2) == 0) {  // a second run: within two windows of the first, or anywhere
                        const int gap = r.integer(0, 1) ? r.integer(2, 2 * window + 6) : r.integer(0, n - 1);
                        const int a = (last + gap) % n;
                        if (a > last || c.closed) runs.push_back({a, std::min(a + r.integer(0, 3), n - 1)});
                    }
                }
                int patchesReached = 0;
                for (const auto& [a, b] : runs) {
                    for (int i = a; i <= b; ++i)
                        curves[0].points[static_cast<size_t>(i)] += Point(r.uniform(-4, 4), r.uniform(-4, 4), 0.0);
                    edits.points(0, a, b);
                    patchesReached += (b - a + 1) + 2 * window + 3;  // its window (merged runs: a few more)
                }
                cache.update(curves, view, tol, followed ? &edits : nullptr);
                EXPECT_LE(cache.lastStats().patchesFlattened, patchesReached) << name << ", step " << step;
            }
            // Against the exact curve.
            const CurvePatches exact(curves[0]);
            StrokeCache fresh;
            edits.all();
            fresh.update(curves, view, tol, &edits);
            const CurveStrokes& cs = cache.curve(0);
            const CurveStrokes& fs = fresh.curve(0);
            ASSERT_EQ(cs.chunks.size(), fs.chunks.size()) << name;
            int same = 0;
            for (size_t ki = 0; ki < cs.chunks.size(); ++ki) {
                const StrokeChunk& k = cs.chunks[ki];
                const StrokeChunk& f = fs.chunks[ki];
                ASSERT_TRUE(k.built && f.built) << name;
                for (int p = k.firstPatch; p < k.firstPatch + k.patchCount; ++p) {
                    const std::vector<Point> q = exact.patch(static_cast<size_t>(p)).ctrl;
                    double off = 0;  // pixels between the control points last flattened and the exact ones
                    for (size_t j = 0; j < 4; ++j)
                        off = std::max(off, glm::length(map.apply(cs.drawn[static_cast<size_t>(p)][j]) - map.apply(q[j])));
                    ASSERT_LE(off, tol + 1e-9) << name << ", patch " << p;
                    if (off > 1e-9) continue;
                    ++same;
                    const size_t local = static_cast<size_t>(p - k.firstPatch);
                    const size_t from = local ? k.patchEnd[local - 1] : 0, to = k.patchEnd[local];
                    const size_t ffrom = local ? f.patchEnd[local - 1] : 0, fto = f.patchEnd[local];
                    ASSERT_EQ(to - from, fto - ffrom) << name << ", patch " << p;
                    for (size_t s = 0; s < to - from; ++s) {
                        ASSERT_LT(glm::length(glm::dvec2(k.segments[from + s].a - f.segments[ffrom + s].a)), 1e-3) << name << ", patch " << p;
                        ASSERT_LT(glm::length(glm::dvec2(k.segments[from + s].b - f.segments[ffrom + s].b)), 1e-3) << name << ", patch " << p;
                    }
                }
            }
            EXPECT_GE(same, n / 2) << name;  // most patches never moved
            // An edit of another kind: solved whole again.
            if (c.closed) curves[0].closed = false;
            else curves[0].endTangents = ends == Ends::Clamped ? std::array<std::optional<Point>, 2>{} : std::array<std::optional<Point>, 2>{Point(-30, 10, 0), std::nullopt};
            edits.clear();
            edits.curve(0);
            cache.update(curves, view, tol, followed ? &edits : nullptr);
            expectMatchesFreshFlattening(cache, curves, view, tol, name + ", after another edit");
            // A knot inserted (a splice), then dragged: solved whole, then updated again.
            const int at = n / 3;
            curves[0].points.insert(curves[0].points.begin() + at, (curves[0].points[at - 1] + curves[0].points[at]) / 2.0);
            edits.clear();
            edits.spliced(0, at, 0, 1);
            cache.update(curves, view, tol, followed ? &edits : nullptr);
            expectMatchesFreshFlattening(cache, curves, view, tol, name + ", after an insertion");
            curves[0].points[static_cast<size_t>(at)].y += 0.01;  // below the tolerance everywhere: nothing to flatten
            edits.clear();
            edits.points(0, at, at);
            cache.update(curves, view, tol, followed ? &edits : nullptr);
            EXPECT_EQ(cache.lastStats().patchesFlattened, 0) << name;
            const std::vector<Point> whole = naturalCubicDerivatives(curves[0].points, curves[0].endTangents, curves[0].closed);
            ASSERT_EQ(cache.curve(0).derivatives.size(), whole.size()) << name;
            for (size_t i = 0; i < whole.size(); ++i)
                ASSERT_LT(glm::length(cache.curve(0).derivatives[i] - whole[i]), 1e-9) << name << ", knot " << i;
        }
}

TEST(StrokeCache, ZoomedInOnlyChunksInViewAreFlattened) {
    Rng r(12);
    std::vector<Curve> curves{wavyHermite(100000, false, r)};
    const ViewTransform fit = ViewTransform::fit(Box2{{0, 0}, {1000, 600}}, {1000, 600});
    const ViewTransform view = fit.zoomedAbout({500, 300}, 200);
    StrokeCache cache;
    SceneEdits edits;
    edits.all();
    cache.update(curves, view, 0.25, &edits);
    int inView = 0;
    for (const StrokeChunk& k : cache.curve(0).chunks) inView += k.inView;
    EXPECT_GE(inView, 1);
    EXPECT_LE(inView, 3);
    EXPECT_LE(cache.lastStats().patchesFlattened, 3 * kPatchesPerChunk);
    expectMatchesFreshFlattening(cache, curves, view, 0.25, "zoomed in");
}

// Random edits, each either followed (SceneEdits) or found by comparison; views and tolerances change too.
// Issue 24 (found by the edit property test): a bspline whose domain's first knot repeats (u_3 = u_4, a knot dragged
// onto its neighbour) has its first patch on span 4, whose control points start at 1; the first chunk then drew from
// point 1, and point 0, which bears on no patch, had no marker. Every point belongs to a chunk, in order, from 0.
TEST(StrokeCache, EveryBSplinePointIsInAChunkWhenTheDomainStartsWithARepeatedKnot) {
    Curve c;
    c.kind = CurveKind::BSpline;
    c.degree = 3;
    for (int i = 0; i < 8; ++i) c.points.push_back(Point(100 * i + 50, i % 2 ? 400 : 200, 0));
    c.knots = {0, 1, 2, 3, 3, 4, 5, 6, 7, 8, 9, 10};
    ASSERT_FALSE(curveProblem(c));
    const std::vector<Curve> curves{c};
    StrokeCache cache;
    cache.update(curves, ViewTransform::fit(Box2{{0, 0}, {1000, 600}}, {1000, 600}), 0.25, nullptr);
    int points = 0;
    for (const StrokeChunk& k : cache.curve(0).chunks) {
        EXPECT_EQ(k.firstPoint, points);
        points += k.pointCount;
    }
    EXPECT_EQ(points, 8);
}

TEST(StrokeCache, MatchesAFreshFlatteningAfterRandomEdits) {
    for (bool followed : {true, false}) {
        Rng r(followed ? 21 : 22);
        std::vector<Curve> curves{wavyHermite(1500, false, r), wavyHermite(700, true, r), wavySpline(900, r)};
        Curve small;
        small.kind = CurveKind::Bezier;
        small.points = {Point(10, 10, 0), Point(500, 590, 0), Point(990, 10, 0)};
        curves.push_back(small);
        ViewTransform view = ViewTransform::fit(Box2{{0, 0}, {1000, 600}}, {1000, 600});
        double tol = 0.25;
        StrokeCache cache;
        SceneEdits edits;
        edits.all();
        cache.update(curves, view, tol, followed ? &edits : nullptr);
        edits.clear();
        for (int step = 0; step < 300; ++step) {
            const int what = r.integer(0, 9);
            const int ci = r.integer(0, static_cast<int>(curves.size()) - 1);
            Curve& c = curves[static_cast<size_t>(ci)];
            const int n = static_cast<int>(c.points.size());
            if (what <= 4) {  // move a few neighbouring points
                const int first = r.integer(0, n - 1), last = std::min(n - 1, first + r.integer(0, 3));
                for (int i = first; i <= last; ++i) c.points[static_cast<size_t>(i)] += Point(r.uniform(-30, 30), r.uniform(-30, 30), 0.0);
                edits.points(ci, first, last);
            } else if (what == 5 && c.kind == CurveKind::Hermite) {  // an explicit gradient
                const int i = r.integer(0, n - 1);
                if (c.tangents.empty()) c.tangents.assign(c.points.size(), std::nullopt);
                c.tangents[static_cast<size_t>(i)] = Point(r.uniform(-80, 80), r.uniform(-80, 80), 0.0);
                edits.points(ci, i, i);
            } else if (what == 6) {  // the view moves
                view = r.integer(0, 1) ? view.zoomedAbout({r.uniform(0, 1000), r.uniform(0, 600)}, r.uniform(0.5, 4))
                                       : view.panned({r.uniform(-300, 300), r.uniform(-200, 200)});
            } else if (what == 7 && c.kind == CurveKind::Hermite) {  // a knot inserted: the curve replaced
                const int i = r.integer(1, n - 1);
                c.points.insert(c.points.begin() + i, (c.points[static_cast<size_t>(i - 1)] + c.points[static_cast<size_t>(i)]) / 2.0);
                if (!c.tangents.empty()) c.tangents.insert(c.tangents.begin() + i, std::nullopt);
                edits.curve(ci);
            } else if (what == 8) {  // a curve removed and one added
                const Curve moved = curves.back();
                curves.pop_back();
                edits.removed(static_cast<int>(curves.size()));
                curves.insert(curves.begin(), moved);
                edits.inserted(0);
            } else {
                tol = r.integer(0, 1) ? 0.25 : 0.5;
                c.hidden = r.integer(0, 5) == 0;
            }
            cache.update(curves, view, tol, followed ? &edits : nullptr);
            edits.clear();
            expectMatchesFreshFlattening(cache, curves, view, tol,
                                         std::string(followed ? "followed" : "compared") + ", step " + std::to_string(step));
        }
    }
}

}  // namespace
}  // namespace splinelab
