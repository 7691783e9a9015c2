// Editing at scale (issue 5): one drag step and one pick in documents of 1,000 / 100,000 / 1,000,000 points
// (a Hermite spline of that many knots, a bezier-spline of that many control points; and the issue's
// 300,001-point chain), in a 1600 x 1000 view fitted to the document and zoomed in to about 200 knots.
//
//   DragStep      CPU: the editor's pointerMove (the point moves, the pick index follows) plus the stroke cache
//                 re-flattening the patches the move changed, at 0.25 px. No GL.
//   DragFrame     the whole frame headless (OSMesa, llvmpipe: the GPU is the CPU here): pointerMove, then
//                 Renderer::draw with the editor's edits (per-patch upload, markers and grid culled to the view)
//                 and glFinish. Zoomed view only: a fitted view of 10^6 points rasterises 10^6 markers.
//   Pick          PointIndex::pick at pixels on and near points, and PickScan, pickPoint's linear scan, for scale.
//   PickCurve     pickCurve at the same pixels: a click off the points.
//   Readout       one hover frame's cursor readout (cursorReadout: the pick, then the facts at t with the arc length
//                 from the start) at pixels on the curve; ReadoutWhole the same done as before the editor kept the
//                 arc-length table per curve version (piecedCurve and ArcLength of the whole curve every frame);
//                 ReadoutCompare what comparing the whole curve with the table's copy would cost per frame.
//   ReadoutEdit   a drag step of the knot or control point in the middle (pointerMove, as DragStep), then the
//                 readout at a pixel on the curve, its kept table refreshed in place by the step's edit;
//                 ReadoutEditWhole the same with the table made afresh (as for every version before the refresh).
//   InsertPoint, DeletePoint  an insertion or deletion in the middle and its undo, with the stroke cache's
//                 updates (see BM_Edit); InsertPointFullCopy the same insertion done as before splices.
// Run: see docs/editing-at-scale.md (the table there comes from one run of this program).
#include <benchmark/benchmark.h>

#include <glad/gl.h>

#include <cmath>
#include <memory>
#include <random>

#include "curves/arc_length.hpp"
#include "curves/patches.hpp"
#include "editor/edits/edits.hpp"
#include "editor/files/document_files.hpp"
#include "editor/model/curve_edits.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/model/picking.hpp"
#include "editor/readouts/cursor_readout.hpp"
#include "editor/tools/gestures.hpp"
#include "platform/offscreen_context.hpp"
#include "render/renderer.hpp"
#include "render/stroke_cache.hpp"

namespace splinelab {
namespace {

constexpr glm::ivec2 kWindow{1600, 1000};
enum Kind : int { kHermite = 0, kSpline = 1, kBSpline = 2, kNatural = 3, kCatmullRom = 4, kNurbs = 5, kOwnKnots = 6 };
const char* kKindNames[] = {"hermite", "spline", "bspline", "natural-cubic", "catmull-rom", "nurbs", "bspline-own-knots"};
enum ViewKind : int { kFit = 0, kZoomed = 1 };

// A long wave across [0, 1000] x [0, 600]: every point of the document in one fitted view.
Document makeDocument(Kind kind, int points) {
    std::mt19937_64 gen(42);
    std::uniform_real_distribution<double> jitter(-1, 1);
    Curve c;
    const CurveKind kinds[] = {CurveKind::Hermite, CurveKind::BezierSpline, CurveKind::BSpline, CurveKind::NaturalCubic,
                               CurveKind::CatmullRom, CurveKind::BSpline, CurveKind::BSpline};
    c.kind = kinds[kind];  // a bspline of degree 3 on the default (clamped uniform) knots
    c.name = "long";
    c.points.reserve(static_cast<size_t>(points));
    for (int i = 0; i < points; ++i) {
        const double x = 1000.0 * i / (points - 1);
        c.points.push_back(Point(x, 300 + 250 * std::sin(x * 0.05) + 5 * jitter(gen), 0.0));
    }
    if (kind == kNurbs)  // the same cubic with weights from 0.5 to 1.5: rational pieces
        for (int i = 0; i < points; ++i) c.weights.push_back(1.0 + 0.5 * std::sin(i * 0.7));
    if (kind == kOwnKnots) {  // clamped, uneven steps, every fourth interior knot doubled: some spans are empty
        c.knots.assign(4, 0.0);
        double u = 0;
        for (int v = 1; c.knots.size() < static_cast<size_t>(points); ++v) {
            u += 0.5 + 0.5 * (v % 3);
            for (int q = 0; q < (v % 4 == 0 ? 2 : 1) && c.knots.size() < static_cast<size_t>(points); ++q) c.knots.push_back(u);
        }
        c.knots.insert(c.knots.end(), 4, u + 1.0);
    }
    Document doc;
    doc.view = Box2{{0, 0}, {1000, 600}};
    doc.curves.push_back(std::move(c));
    return doc;
}

// One document at a time (a million points with its index and strokes is a few hundred MB).
struct Fixture {
    Kind kind = kHermite;
    int points = 0;
    EditorState state;
    StrokeCache cache;
    ViewTransform fit, zoomed;
};

Fixture& fixture(Kind kind, int points) {
    static std::unique_ptr<Fixture> f;
    if (!f || f->kind != kind || f->points != points) {
        f.reset();
        f = std::make_unique<Fixture>();
        f->kind = kind;
        f->points = points;
        f->state = makeEditorState(makeDocument(kind, points), "", kWindow);
        f->fit = f->state.view;
        // About 200 knots across the window, around the middle of the curve.
        const Point mid = f->state.doc.curves[0].points[static_cast<size_t>(points / 2)];
        f->zoomed = f->fit;
        f->zoomed.center = {mid.x, mid.y};
        f->zoomed.scale = kWindow.x / (200 * 1000.0 / points);
    }
    return *f;
}

void setView(Fixture& f, ViewKind v) {
    f.state.view = v == kFit ? f.fit : f.zoomed;
    f.state.viewFollowsDocument = false;
}

// Presses on a knot in the middle (knots only: in a fitted view of 10^6 points handles are everywhere).
void beginKnotDrag(Fixture& f) {
    EditorState& s = f.state;
    if (std::get_if<PointDrag>(&s.gesture)) pointerUp(s);
    const int i = f.kind == kSpline ? 3 * (f.points / 6) : f.points / 2;  // a joint of the spline
    const glm::dvec2 at = s.view.worldToPixel(s.doc.curves[0].points[static_cast<size_t>(i)]);
    const bool tangents = s.style.layers.tangents;
    s.style.layers.tangents = false;
    s.focus.selection.points.clear();
    pointerDown(s, at, Modifiers{});
    s.style.layers.tangents = tangents;
}

void BM_DragStep(benchmark::State& st) {
    Fixture& f = fixture(static_cast<Kind>(st.range(0)), static_cast<int>(st.range(1)));
    setView(f, static_cast<ViewKind>(st.range(2)));
    EditorState& s = f.state;
    f.cache.update(s.doc.curves, s.view, s.style.tolerancePx, &s.edits);  // what is in view, once
    s.edits.clear();
    beginKnotDrag(f);
    if (!std::get_if<PointDrag>(&s.gesture)) {
        st.SkipWithError("no knot under the pointer");
        return;
    }
    const glm::dvec2 start = std::get_if<PointDrag>(&s.gesture)->startPixel;
    long step = 0, patches = 0;
    for (auto _ : st) {
        ++step;
        pointerMove(s, start + glm::dvec2(std::fmod(step * 3.0, 40.0) - 20, std::fmod(step * 7.0, 30.0) - 15), Modifiers{});
        f.cache.update(s.doc.curves, s.view, s.style.tolerancePx, &s.edits);
        s.edits.clear();
        patches += f.cache.lastStats().patchesFlattened;
    }
    cancelDrag(s);
    f.cache.update(s.doc.curves, s.view, s.style.tolerancePx, &s.edits);
    s.edits.clear();
    st.counters["patches/step"] = static_cast<double>(patches) / std::max<long>(step, 1);
    st.counters["points"] = f.points;
}

OffscreenContext* glContext() {
    static std::unique_ptr<OffscreenContext> ctx;
    static bool tried = false;
    if (!tried) {
        tried = true;
        std::string error;
        ctx = OffscreenContext::create(error);
    }
    return ctx.get();
}

void BM_DragFrame(benchmark::State& st) {
    if (!glContext()) {
        st.SkipWithError("no OSMesa context");
        return;
    }
    Fixture& f = fixture(static_cast<Kind>(st.range(0)), static_cast<int>(st.range(1)));
    setView(f, static_cast<ViewKind>(st.range(2)));
    EditorState& s = f.state;
    std::string error;
    std::unique_ptr<Renderer> renderer = Renderer::create(error);
    ImageTarget image(kWindow.x, kWindow.y);
    s.edits.all();
    renderer->draw(s.doc.curves, s.view, s.style, s.focus, image.target(), &s.edits);
    s.edits.clear();
    beginKnotDrag(f);
    if (!std::get_if<PointDrag>(&s.gesture)) {
        st.SkipWithError("no knot under the pointer");
        return;
    }
    const glm::dvec2 start = std::get_if<PointDrag>(&s.gesture)->startPixel;
    long step = 0;
    double bytes = 0, patches = 0, markers = 0;
    for (auto _ : st) {
        ++step;
        pointerMove(s, start + glm::dvec2(std::fmod(step * 3.0, 40.0) - 20, std::fmod(step * 7.0, 30.0) - 15), Modifiers{});
        renderer->draw(s.doc.curves, s.view, s.style, s.focus, image.target(), &s.edits);
        s.edits.clear();
        glFinish();
        bytes += static_cast<double>(renderer->lastStats().bytesUploaded);
        patches += renderer->lastStats().patchesFlattened;
        markers += renderer->lastStats().markers;
    }
    cancelDrag(s);  // every point back where it was: the fixture's stroke cache stays true without these edits
    s.edits.clear();
    st.counters["upload B/step"] = bytes / std::max<long>(step, 1);
    st.counters["patches/step"] = patches / std::max<long>(step, 1);
    st.counters["markers"] = markers / std::max<long>(step, 1);
    st.counters["points"] = f.points;
}

// Pixels on points, on handles and near both: what a hover or a click asks.
std::vector<glm::dvec2> pickPixels(const EditorState& s) {
    std::mt19937_64 gen(7);
    const Curve& c = s.doc.curves[0];
    std::vector<glm::dvec2> out;
    const Box2 vis = s.view.visibleWorld();
    std::vector<int> inView;
    for (int i = 0; i < static_cast<int>(c.points.size()); i += std::max<int>(1, static_cast<int>(c.points.size()) / 100000)) {
        const Point& p = c.points[static_cast<size_t>(i)];
        if (p.x >= vis.min.x && p.x <= vis.max.x && p.y >= vis.min.y && p.y <= vis.max.y) inView.push_back(i);
    }
    std::uniform_int_distribution<size_t> pick(0, inView.size() - 1);
    std::uniform_real_distribution<double> off(-6, 6);
    for (int k = 0; k < 1024; ++k)
        out.push_back(s.view.worldToPixel(c.points[static_cast<size_t>(inView[pick(gen)])]) + glm::dvec2(off(gen), off(gen)));
    return out;
}

void BM_Pick(benchmark::State& st) {
    Fixture& f = fixture(static_cast<Kind>(st.range(0)), static_cast<int>(st.range(1)));
    setView(f, static_cast<ViewKind>(st.range(2)));
    const EditorState& s = f.state;
    const std::vector<glm::dvec2> pixels = pickPixels(s);
    PickOptions o = s.pick;
    o.preferredCurve = 0;
    size_t k = 0, hits = 0;
    for (auto _ : st) {
        const auto r = s.pickIndex.pick(s.doc.curves, s.view, pixels[k++ & 1023], o);
        hits += r.has_value();
        benchmark::DoNotOptimize(r);
    }
    st.counters["hit rate"] = static_cast<double>(hits) / std::max<size_t>(k, 1);
    st.counters["points"] = f.points;
    st.counters["index MB"] = static_cast<double>(s.pickIndex.memoryBytes()) / (1 << 20);
}

void BM_PickScan(benchmark::State& st) {
    Fixture& f = fixture(static_cast<Kind>(st.range(0)), static_cast<int>(st.range(1)));
    setView(f, kZoomed);
    const EditorState& s = f.state;
    const std::vector<glm::dvec2> pixels = pickPixels(s);
    PickOptions o = s.pick;
    o.preferredCurve = 0;
    size_t k = 0;
    for (auto _ : st) benchmark::DoNotOptimize(pickPoint(s.doc.curves, s.view, pixels[k++ & 1023], o));
    st.counters["points"] = f.points;
}

// A click off the points (select a curve, double-click to insert), at the same pixels as Pick: the editor's
// PointIndex::pickCurve (chunks whose bounds reach the pixel) and, as PickCurveSearch, pickCurve's search of every
// patch, which it must agree with (PointIndex tests).
template <bool kIndexed>
void BM_PickCurve(benchmark::State& st) {
    Fixture& f = fixture(static_cast<Kind>(st.range(0)), static_cast<int>(st.range(1)));
    setView(f, static_cast<ViewKind>(st.range(2)));
    const EditorState& s = f.state;
    const std::vector<glm::dvec2> pixels = pickPixels(s);
    size_t k = 0, hits = 0;
    for (auto _ : st) {
        const glm::dvec2 at = pixels[k++ & 1023];
        const auto r = kIndexed ? s.pickIndex.pickCurve(s.doc.curves, s.view, at, s.pick.radiusPx, 0)
                                : pickCurve(s.doc.curves, s.view, at, s.pick.radiusPx, 0);
        hits += r.has_value();
        benchmark::DoNotOptimize(r);
    }
    st.counters["hit rate"] = static_cast<double>(hits) / std::max<size_t>(k, 1);
    st.counters["points"] = f.points;
}

// Pixels on the curve (within 2 px) in the zoomed view: the curve at parameters about the middle of its domain.
std::vector<glm::dvec2> curvePixels(const EditorState& s, int points) {
    std::mt19937_64 gen(11);
    const Curve& c = s.doc.curves[0];
    const Domain d = curveDomain(c);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<glm::dvec2> out;
    for (int k = 0; k < 1024; ++k) {
        const double t = d.t0 + (d.t1 - d.t0) * (0.5 + u(gen) * 60.0 / points);
        out.push_back(s.view.worldToPixel(curveEval(c, t)) + glm::dvec2(2 * u(gen), 2 * u(gen)));
    }
    return out;
}

enum ReadoutKind : int { kReadoutCached = 0, kReadoutWhole = 1, kReadoutCompare = 2, kReadoutEdit = 3, kReadoutEditWhole = 4 };

void BM_Readout(benchmark::State& st) {
    Fixture& f = fixture(static_cast<Kind>(st.range(0)), static_cast<int>(st.range(1)));
    setView(f, kZoomed);
    EditorState& s = f.state;
    if (std::get_if<PointDrag>(&s.gesture)) pointerUp(s);
    const auto how = static_cast<ReadoutKind>(st.range(2));
    const std::vector<glm::dvec2> pixels = curvePixels(s, f.points);
    if (how == kReadoutEdit || how == kReadoutEditWhole) {
        beginKnotDrag(f);
        if (!std::get_if<PointDrag>(&s.gesture)) {
            st.SkipWithError("no knot under the pointer");
            return;
        }
    }
    s.readoutLengths.of(s.doc.curves, 0);  // the table of this version, made once (as the first hover frame would)
    const int builds = s.readoutLengths.builds();
    size_t k = 0, hits = 0;
    for (auto _ : st) {
        s.cursorPixel = pixels[k++ & 1023];
        if (how == kReadoutEdit || how == kReadoutEditWhole) {
            const glm::dvec2 start = std::get_if<PointDrag>(&s.gesture)->startPixel;
            const double step = static_cast<double>(k);
            pointerMove(s, start + glm::dvec2(std::fmod(step * 3.0, 40.0) - 20, std::fmod(step * 7.0, 30.0) - 15), {});
            s.edits.clear();
            s.cursorPixel = pixels[k & 1023];
            if (how == kReadoutEditWhole) s.readoutLengths.clear();
            const auto r = cursorReadout(s);
            hits += r.has_value();
            benchmark::DoNotOptimize(r);
        } else if (how == kReadoutCached) {
            const auto r = cursorReadout(s);
            hits += r.has_value();
            benchmark::DoNotOptimize(r);
        } else if (how == kReadoutWhole) {
            const auto hit = s.pickIndex.pickCurve(s.doc.curves, s.view, *s.cursorPixel, s.pick.radiusPx, s.focus.selection.curve);
            if (!hit) continue;
            ++hits;
            const PiecedCurve pc = piecedCurve(s.doc.curves[static_cast<size_t>(hit->curve)]);
            benchmark::DoNotOptimize(curveFactsAt(pc, ArcLength(pc), hit->t));
        } else {
            const CurveLengthCache::Table& table = s.readoutLengths.of(s.doc.curves, 0);
            hits += table.curve == s.doc.curves[0];
        }
    }
    st.counters["hit rate"] = static_cast<double>(hits) / std::max<size_t>(k, 1);
    st.counters["tables made"] = s.readoutLengths.builds() - builds;
    if (how == kReadoutEdit || how == kReadoutEditWhole) {
        cancelDrag(s);
        s.edits.clear();
    }
    st.counters["points"] = f.points;
}

// An insertion (double-click on the curve) or deletion (Delete on a knot or joint) in the middle of the curve, in
// the zoomed view, then its undo, each followed by the stroke cache's update: the editor's whole cost of the edit
// and of taking it back. kFullCopy: the same insertion the way it was done before splices (insertPointAt on a
// copy, the curve replaced, both copies in the undo step, the index and chunks of the curve rebuilt).
// kDefaultGradients (hermite): the curve keeps no gradient array yet, so each insertion stores one (n entries) and
// its undo drops it; otherwise an earlier insertion (elsewhere, kept during the run) has stored it.
enum EditKind : int { kInsert = 0, kDelete = 1, kFullCopy = 2, kDefaultGradients = 3 };

void BM_Edit(benchmark::State& st) {
    Fixture& f = fixture(static_cast<Kind>(st.range(0)), static_cast<int>(st.range(1)));
    const auto edit = static_cast<EditKind>(st.range(2));
    setView(f, kZoomed);
    EditorState& s = f.state;
    if (std::get_if<PointDrag>(&s.gesture)) pointerUp(s);
    f.cache.update(s.doc.curves, s.view, s.style.tolerancePx, &s.edits);
    s.edits.clear();
    const double patches = static_cast<double>(patchCount(s.doc.curves[0]));
    const bool setup = f.kind == kHermite && edit != kDefaultGradients;
    if (setup) insertAt(s, 0, 0.5);  // the first knots' gradients frozen: the curve now stores its gradient array
    const double t = std::floor(patches / 2) + 0.37;
    const int joint = f.kind == kHermite ? f.points / 2 : 3 * (f.points / 6);
    long steps = 0;
    double flattened = 0;
    const std::size_t base = s.history.bytes();  // no redo step yet: what the edit's own step adds
    std::size_t stepBytes = 0;
    for (auto _ : st) {
        bool ok = false;
        if (edit == kDelete) {
            s.focus.selection.points = {PointRef{0, joint, false}};
            ok = deleteSelection(s);
        } else if (edit == kFullCopy) {
            CurveEditResult r = insertPointAt(s.doc.curves[0], t);
            ok = r.curve && replaceCurve(s, 0, std::move(*r.curve), "insert a point");
        } else {
            ok = insertAt(s, 0, t);
        }
        if (!ok) {
            st.SkipWithError("the edit was refused");
            break;
        }
        stepBytes = s.history.bytes() - base;  // the redo step of the last round is gone: this step alone
        f.cache.update(s.doc.curves, s.view, s.style.tolerancePx, &s.edits);
        s.edits.clear();
        flattened += f.cache.lastStats().patchesFlattened;
        undo(s);
        f.cache.update(s.doc.curves, s.view, s.style.tolerancePx, &s.edits);
        s.edits.clear();
        flattened += f.cache.lastStats().patchesFlattened;
        ++steps;
    }
    if (setup) undo(s);
    s.history.clear();
    f.cache.update(s.doc.curves, s.view, s.style.tolerancePx, &s.edits);
    s.edits.clear();
    st.counters["undo step B"] = static_cast<double>(stepBytes);
    st.counters["patches/edit+undo"] = flattened / std::max<long>(steps, 1);
    st.counters["points"] = f.points;
}

// Registered document by document, so each document is built once.
void registerAll() {
    struct Doc {
        Kind kind;
        int points;
    };
    const Doc docs[] = {{kHermite, 1000},  {kHermite, 100000}, {kHermite, 1000000}, {kSpline, 1000},
                        {kSpline, 100000}, {kSpline, 300001},  {kSpline, 1000000}};
    // The spline families (issue 12): a drag re-flattens the p + 1 segments of a bspline control point, the four of
    // a catmull-rom knot, and those of a natural cubic that moved by more than the tolerance.
    // A natural cubic's step is local too (a windowed solve of the knots within 40 of the moved one): 10^6 shows it.
    // NURBS and a bspline with its own knots (empty spans among them) likewise, and their curve pick by chunks.
    for (Kind kind : {kBSpline, kNurbs, kOwnKnots, kNatural, kCatmullRom})
        for (int points : {1000, 100000, 1000000}) {
            if (points == 1000000 && kind != kNatural) continue;
            const std::string name = kKindNames[kind];
            for (int v : {kFit, kZoomed})
                benchmark::RegisterBenchmark(("DragStep/" + name + (v == kFit ? "/fit" : "/zoomed")).c_str(), BM_DragStep)
                    ->Args({kind, points, v})->Unit(benchmark::kMicrosecond);
            benchmark::RegisterBenchmark(("DragFrame/" + name + "/zoomed").c_str(), BM_DragFrame)
                ->Args({kind, points, kZoomed})->Unit(benchmark::kMicrosecond)->MinTime(0.5);
            if (kind == kBSpline && points != 1000000)
                for (int how : {kReadoutCached, kReadoutWhole, kReadoutCompare, kReadoutEdit, kReadoutEditWhole}) {
                    const char* what[] = {"Readout", "ReadoutWhole", "ReadoutCompare", "ReadoutEdit", "ReadoutEditWhole"};
                    benchmark::RegisterBenchmark((std::string(what[how]) + "/" + name + "/zoomed").c_str(), BM_Readout)
                        ->Args({kind, points, how})->Unit(benchmark::kMicrosecond);
                }
            if (kind == kNurbs || kind == kOwnKnots) {
                benchmark::RegisterBenchmark(("PickCurve/" + name + "/zoomed").c_str(), BM_PickCurve<true>)
                    ->Args({kind, points, kZoomed})->Unit(benchmark::kMicrosecond);
                benchmark::RegisterBenchmark(("PickCurveSearch/" + name + "/zoomed").c_str(), BM_PickCurve<false>)
                    ->Args({kind, points, kZoomed})->Unit(benchmark::kMicrosecond);
            }
        }
    for (const Doc& d : docs) {
        const char* name = kKindNames[d.kind];
        for (int v : {kFit, kZoomed}) {
            const std::string view = v == kFit ? "fit" : "zoomed";
            benchmark::RegisterBenchmark(("DragStep/" + std::string(name) + "/" + view).c_str(), BM_DragStep)
                ->Args({d.kind, d.points, v})->Unit(benchmark::kMicrosecond);
            benchmark::RegisterBenchmark(("Pick/" + std::string(name) + "/" + view).c_str(), BM_Pick)
                ->Args({d.kind, d.points, v})->Unit(benchmark::kMicrosecond);
            benchmark::RegisterBenchmark(("PickCurve/" + std::string(name) + "/" + view).c_str(), BM_PickCurve<true>)
                ->Args({d.kind, d.points, v})->Unit(benchmark::kMicrosecond);
            benchmark::RegisterBenchmark(("PickCurveSearch/" + std::string(name) + "/" + view).c_str(), BM_PickCurve<false>)
                ->Args({d.kind, d.points, v})->Unit(benchmark::kMicrosecond);
            // A fitted frame draws every point of the document: its markers at one per pixel (kMarkerDetailLimit).
            benchmark::RegisterBenchmark(("DragFrame/" + std::string(name) + "/" + view).c_str(), BM_DragFrame)
                ->Args({d.kind, d.points, v})->Unit(benchmark::kMicrosecond)->MinTime(0.5);
        }
        if (d.points != 1000000 && d.kind == kHermite)
            for (int how : {kReadoutCached, kReadoutWhole, kReadoutCompare, kReadoutEdit, kReadoutEditWhole}) {
                const char* what[] = {"Readout", "ReadoutWhole", "ReadoutCompare", "ReadoutEdit", "ReadoutEditWhole"};
                benchmark::RegisterBenchmark((std::string(what[how]) + "/" + name + "/zoomed").c_str(), BM_Readout)
                    ->Args({d.kind, d.points, how})->Unit(benchmark::kMicrosecond);
            }
        benchmark::RegisterBenchmark(("PickScan/" + std::string(name) + "/zoomed").c_str(), BM_PickScan)
            ->Args({d.kind, d.points})->Unit(benchmark::kMicrosecond)->MinTime(0.2);
        if (d.points != 1000 && d.points != 1000000) continue;
        for (int e : {kInsert, kDelete, kFullCopy, kDefaultGradients}) {
            if (e == kDefaultGradients && d.kind != kHermite) continue;
            const char* what[] = {"InsertPoint", "DeletePoint", "InsertPointFullCopy", "InsertPointDefaultGradients"};
            benchmark::RegisterBenchmark((std::string(what[e]) + "/" + name + "/zoomed").c_str(), BM_Edit)
                ->Args({d.kind, d.points, e})->Unit(benchmark::kMicrosecond);
        }
    }
}

}  // namespace
}  // namespace splinelab

int main(int argc, char** argv) {
    splinelab::registerAll();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
