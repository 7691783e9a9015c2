// Insertion and deletion as splices: after the edit, its undo and its redo, the document equals the one the
// full-copy edit (insertPointAt, deletePoints on a copy) makes, and the pick index and the stroke cache that
// followed the splice answer as ones built from scratch: the same picks, the same flattened strokes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "curves/patches.hpp"
#include "editor/edits/edits.hpp"
#include "editor/model/curve_edits.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/model/picking.hpp"
#include "editor/model/point_index.hpp"
#include "editor_test_support.hpp"
#include "render/stroke_cache.hpp"

namespace splinelab {
namespace {

using test::kH;
using test::kW;

// n points along a wave across the window (a closed curve comes back along a lower wave).
Curve wave(CurveKind kind, int n, bool closed = false) {
    Curve c;
    c.kind = kind;
    c.closed = closed;
    c.name = std::string(kindName(kind)) + (closed ? " closed " : " ") + std::to_string(n);
    for (int i = 0; i < n; ++i) {
        const double u = static_cast<double>(i) / (n - 1);
        if (!closed) c.points.push_back(Point(40 + 720 * u, 300 + 180 * std::sin(23 * u) + 17 * std::cos(61 * u), 0.0));
        else {
            const double a = 2 * 3.14159265358979 * i / n;
            c.points.push_back(Point(400 + 330 * std::cos(a) + 9 * std::sin(37 * a), 300 + 230 * std::sin(a), 0.0));
        }
    }
    return c;
}

struct Case {
    Curve curve;
    bool insert = true, erase = true;  // which edits the kind allows
};

std::vector<Case> cases() {
    std::vector<Case> out;
    for (int n : {10, 202}) {
        Curve h = wave(CurveKind::Hermite, n);
        out.push_back({h});
        h.tangents.assign(h.points.size(), std::nullopt);
        h.tangents[1] = Point(30, -20, 0);
        h.tangents[static_cast<size_t>(n / 2)] = Point(-10, 40, 0);
        out.push_back({h});
        out.push_back({wave(CurveKind::Hermite, n, true)});
        Curve s = wave(CurveKind::BezierSpline, n == 10 ? 10 : 301);
        out.push_back({s});
        s.jointModes.assign((s.points.size() - 1) / 3 + 1, JointMode::Corner);
        s.jointModes[1] = JointMode::Symmetric;
        out.push_back({s});
        out.push_back({wave(CurveKind::BSpline, n)});
        out.push_back({wave(CurveKind::BSpline, n, true), false, true});  // a closed bspline refuses insertion
        out.push_back({wave(CurveKind::NaturalCubic, n)});
        out.push_back({wave(CurveKind::NaturalCubic, n, true)});
        out.push_back({wave(CurveKind::CatmullRom, n)});
        out.push_back({wave(CurveKind::CatmullRom, n, true)});
    }
    out.push_back({wave(CurveKind::Bezier, 4)});  // a cubic splits into a bezier-spline: a kind change
    out.push_back({wave(CurveKind::Bezier, 7)});
    out.push_back({wave(CurveKind::Polynomial, 8)});
    return out;
}

bool sameSegment(const StrokeSegment& a, const StrokeSegment& b) {
    return a.a == b.a && a.b == b.b && a.s0 == b.s0;
}

// Every segment of curve i in the cache, chunk after chunk (the view fits the whole curve: every chunk is built).
std::vector<StrokeSegment> strokesOf(const StrokeCache& cache, int i) {
    std::vector<StrokeSegment> out;
    for (const StrokeChunk& k : cache.curve(i).chunks) {
        EXPECT_TRUE(k.built || !k.inView);
        if (k.inView) out.insert(out.end(), k.segments.begin(), k.segments.end());
    }
    return out;
}

// The incremental caches of s against ones built now from s.doc, at pixels all over the window.
void expectCachesAsFromScratch(EditorState& s, StrokeCache& cache, const std::string& where) {
    SCOPED_TRACE(where);
    cache.update(s.doc.curves, s.view, s.style.tolerancePx, &s.edits);
    s.edits.clear();
    StrokeCache fresh;
    fresh.update(s.doc.curves, s.view, s.style.tolerancePx, nullptr);
    for (int i = 0; i < static_cast<int>(s.doc.curves.size()); ++i) {
        const auto a = strokesOf(cache, i), b = strokesOf(fresh, i);
        ASSERT_EQ(a.size(), b.size());
        for (size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(sameSegment(a[k], b[k])) << "segment " << k;
        int points = 0;
        for (const StrokeChunk& k : cache.curve(i).chunks) {
            EXPECT_EQ(k.firstPoint, points);
            points += k.pointCount;
        }
        EXPECT_EQ(points, static_cast<int>(s.doc.curves[static_cast<size_t>(i)].points.size()));
    }
    PointIndex scratch;
    scratch.rebuild(s.doc.curves);
    PickOptions o = s.pick;
    o.handles = true;
    for (int y = 3; y < kH; y += 17)
        for (int x = 2; x < kW; x += 17) {
            const glm::dvec2 p(x, y);
            const auto got = s.pickIndex.pick(s.doc.curves, s.view, p, o), want = pickPoint(s.doc.curves, s.view, p, o);
            ASSERT_EQ(got.has_value(), want.has_value()) << x << "," << y;
            if (got) {
                ASSERT_TRUE(*got == *want) << x << "," << y;
            }
            ASSERT_EQ(scratch.pick(s.doc.curves, s.view, p, o).has_value(), want.has_value());
            if (x % 51 != 2 || y % 51 != 3) continue;
            const auto hit = s.pickIndex.pickCurve(s.doc.curves, s.view, p, s.pick.radiusPx);
            const auto ref = pickCurve(s.doc.curves, s.view, p, s.pick.radiusPx);
            ASSERT_EQ(hit.has_value(), ref.has_value()) << x << "," << y;
            if (hit) {
                EXPECT_EQ(hit->curve, ref->curve);
                EXPECT_NEAR(hit->distancePx, ref->distancePx, 1e-9);
            }
        }
}

// After an edit (done: "inserted", "deleted") that made curve ci `edited` out of `before`: the document holds
// edited, undo gives before back and redo edited again, and after each the pick index and the stroke cache answer
// as fresh ones.
void expectEditUndoRedo(EditorState& s, StrokeCache& cache, size_t ci, const Curve& before, const Curve& edited,
                        const std::string& where, const char* done) {
    ASSERT_TRUE(s.doc.curves[ci] == edited) << where;
    expectCachesAsFromScratch(s, cache, where + " " + done);
    ASSERT_TRUE(undo(s));
    ASSERT_TRUE(s.doc.curves[ci] == before) << where;
    expectCachesAsFromScratch(s, cache, where + " undone");
    ASSERT_TRUE(redo(s));
    ASSERT_TRUE(s.doc.curves[ci] == edited) << where;
    expectCachesAsFromScratch(s, cache, where + " redone");
}

// Parameters near the start, in the middle and near the end of the curve's domain, off its joints.
std::vector<double> insertParameters(const Curve& c) {
    const Domain d = curveDomain(c);
    const double w = d.t1 - d.t0;
    const double step = w / std::max<size_t>(1, patchCount(c));
    return {d.t0 + 0.37 * step, d.t0 + 0.5 * w + 0.41 * step, d.t1 - 0.29 * step};
}

std::vector<int> deleteIndices(const Curve& c) {
    const int n = static_cast<int>(c.points.size());
    const int mid = c.kind == CurveKind::BezierSpline ? 3 * ((n - 1) / 6) : n / 2;
    return {0, mid, n - 1};
}

TEST(Splice, InsertUndoRedoEqualTheFullCopyEditAndAFreshIndexAndCache) {
    for (const Case& k : cases()) {
        if (!k.insert) continue;
        for (double t : insertParameters(k.curve)) {
            const std::string where = k.curve.name + " t " + std::to_string(t);
            EditorState s = test::stateWith({wave(CurveKind::Hermite, 5), k.curve});
            StrokeCache cache;
            expectCachesAsFromScratch(s, cache, where + " before");
            const CurveEditResult full = insertPointAt(k.curve, t);
            ASSERT_TRUE(full.curve) << where << ": " << full.message;
            ASSERT_TRUE(insertAt(s, 1, t)) << where;
            EXPECT_EQ(s.status.text.substr(0, 8), full.shapeChange ? std::string("new knot") : full.message.substr(0, 8));
            ASSERT_NO_FATAL_FAILURE(expectEditUndoRedo(s, cache, 1, k.curve, *full.curve, where, "inserted"));
        }
    }
}

TEST(Splice, DeleteUndoRedoEqualTheFullCopyEditAndAFreshIndexAndCache) {
    for (const Case& k : cases()) {
        if (!k.erase) continue;
        for (int i : deleteIndices(k.curve)) {
            const std::string where = k.curve.name + " point " + std::to_string(i);
            const int which[] = {i};
            const CurveEditResult full = deletePoints(k.curve, which, {});
            EditorState s = test::stateWith({k.curve, wave(CurveKind::BezierSpline, 7)});
            StrokeCache cache;
            expectCachesAsFromScratch(s, cache, where + " before");
            s.focus.selection.points = {PointRef{0, i, false}};
            ASSERT_EQ(deleteSelection(s), full.curve.has_value()) << where << ": " << s.status.text;
            if (!full.curve) {
                EXPECT_TRUE(s.doc.curves[0] == k.curve);
                continue;
            }
            ASSERT_NO_FATAL_FAILURE(expectEditUndoRedo(s, cache, 0, k.curve, *full.curve, where, "deleted"));
        }
    }
}

// Many edits in a row on long chains, some while zoomed in (chunks out of view are not flattened), the caches
// following each: chunks grow, shrink, merge and split, and still draw and pick as fresh ones.
TEST(Splice, ManyEditsInARowOnLongChains) {
    for (CurveKind kind : {CurveKind::Hermite, CurveKind::BezierSpline}) {
        Curve c = wave(kind, kind == CurveKind::Hermite ? 1500 : 1501);
        EditorState s = test::stateWith({c});
        StrokeCache cache;
        expectCachesAsFromScratch(s, cache, "start");
        std::mt19937 rng(7);
        const ViewTransform fitted = s.view;
        for (int step = 0; step < 40; ++step) {
            const Curve& now = s.doc.curves[0];
            if (step % 20 == 10) {  // zoom in on the start: most chunks leave the view
                s.view.scale *= 8;
                s.view.center = {60, 300};
                s.viewFollowsDocument = false;
            } else if (step % 20 == 15) {
                s.view = fitted;
            }
            const int r = static_cast<int>(rng() % 4);
            if (r == 0 && step > 4) {
                ASSERT_TRUE(undo(s));
            } else if (r == 1) {
                const int n = static_cast<int>(now.points.size());
                int i = static_cast<int>(rng() % static_cast<unsigned>(n));
                if (kind == CurveKind::BezierSpline) i -= i % 3;
                s.focus.selection.points = {PointRef{0, i, false}};
                ASSERT_TRUE(deleteSelection(s)) << s.status.text;
            } else {
                // Insertions crowd one place (a chunk grows past twice its size and is cut again).
                const double t = step % 3 ? 100.5 + 0.001 * step : std::uniform_real_distribution<double>(0, 1)(rng) *
                                                                       static_cast<double>(patchCount(now));
                if (!insertAt(s, 0, t)) continue;
            }
            if (s.view == fitted) {
                expectCachesAsFromScratch(s, cache, "step " + std::to_string(step));
                // Only the patches around the splice were flattened (a chunk cut again flattens its 256).
                const StrokeCacheStats& st = cache.lastStats();
                if (step % 20 != 15) {
                    EXPECT_LE(st.patchesFlattened, 2 * kPatchesPerChunk) << step;
                    if (st.chunksBuilt == 0) {
                        EXPECT_LE(st.patchesFlattened, 12) << step;
                    }
                }
            } else {
                cache.update(s.doc.curves, s.view, s.style.tolerancePx, &s.edits);
                s.edits.clear();
            }
        }
        s.view = fitted;
        expectCachesAsFromScratch(s, cache, "end");
    }
}

// The direct splice of a long chain is the full-copy edit, wherever it falls.
TEST(Splice, DirectSplicesOfLongChainsAreTheFullCopyEdits) {
    std::mt19937 rng(3);
    for (bool closed : {false, true}) {
        Curve h = wave(CurveKind::Hermite, 120, closed);
        Curve s = wave(CurveKind::BezierSpline, 121);
        s.jointModes.assign(41, JointMode::Smooth);
        const Curve bare = wave(CurveKind::BezierSpline, 121);  // no modes: a split allocates them, undo drops them
        for (const Curve& c : {h, s, bare}) {
            if (closed && c.kind == CurveKind::BezierSpline) continue;
            const double end = static_cast<double>(patchCount(c));
            for (int k = 0; k < 200; ++k) {
                const double t = k == 0 ? 0.5 : k == 1 ? end - 0.5 : std::uniform_real_distribution<double>(0, end)(rng);
                const CurveSpliceResult r = insertSpliceAt(c, t);
                const CurveEditResult full = insertPointAt(c, t);
                ASSERT_EQ(r.splice.has_value(), full.curve.has_value()) << t;
                if (!r.splice) continue;
                Curve spliced = c;
                applySplice(spliced, *r.splice, true);
                ASSERT_TRUE(spliced == *full.curve) << c.name << " t " << t;
                EXPECT_EQ(r.newIndex, full.newIndex);
                EXPECT_EQ(r.shapeChange, full.shapeChange);
                applySplice(spliced, *r.splice, false);
                ASSERT_TRUE(spliced == c);
            }
            for (int i = 0; i < static_cast<int>(c.points.size()); ++i) {
                const int which[] = {i};
                const CurveSpliceResult r = deleteSplice(c, which, {});
                const CurveEditResult full = deletePoints(c, which, {});
                ASSERT_EQ(r.splice.has_value(), full.curve.has_value()) << i;
                if (!r.splice) continue;
                Curve spliced = c;
                applySplice(spliced, *r.splice, true);
                ASSERT_TRUE(spliced == *full.curve) << c.name << " point " << i;
            }
        }
    }
}

// The last explicit gradient deleted: the curve goes back to having none (as deletePoints leaves it), and undo
// brings the array back.
TEST(Splice, DeletingTheLastExplicitGradientDropsTheArray) {
    Curve c = wave(CurveKind::Hermite, 100);
    c.tangents.assign(100, std::nullopt);
    c.tangents[40] = Point(5, 5, 0);
    EditorState s = test::stateWith({c});
    s.focus.selection.points = {PointRef{0, 40, false}};
    ASSERT_TRUE(deleteSelection(s));
    EXPECT_TRUE(s.doc.curves[0].tangents.empty());
    ASSERT_TRUE(undo(s));
    EXPECT_TRUE(s.doc.curves[0] == c);
}

// One insertion into a chain of 100,000 points keeps a few hundred bytes in the history, not two copies of the
// curve (2.4 MB of points each).
TEST(Splice, TheUndoStepOfOneInsertionHoldsOnlyWhatChanged) {
    for (CurveKind kind : {CurveKind::Hermite, CurveKind::BezierSpline}) {
        EditorState s = test::stateWith({wave(kind, 100'000 + (kind == CurveKind::BezierSpline ? 1 : 0))});
        const size_t before = s.history.bytes();
        ASSERT_TRUE(insertAt(s, 0, static_cast<double>(patchCount(s.doc.curves[0]) / 2) + 0.5));
        EXPECT_LT(s.history.bytes() - before, 1024u) << kindName(kind);
        s.focus.selection.points = {PointRef{0, 30'000, false}};
        ASSERT_TRUE(deleteSelection(s));
        EXPECT_LT(s.history.bytes() - before, 2048u) << kindName(kind);
    }
}

}  // namespace
}  // namespace splinelab
