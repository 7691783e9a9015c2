// The per-patch stroke cache: edits mark the patches they change (with central differences a knot reaches the
// patches i-2..i+1), a frame flattens in pixel space only the stale patches of chunks in view, and the chunks'
// segments are spliced so the backend re-uploads only what moved.
#include "render/stroke_cache.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "curves/hermite.hpp"
#include "curves/kind_facts.hpp"
#include "curves/natural_cubic.hpp"
#include "curves/patches.hpp"

namespace splinelab {

namespace {

// The natural cubic: its patches come from one global solve, whose derivatives the cache keeps and updates in a
// window around the moved knots (updateNaturalCubicDerivatives), so that a drag redraws a few patches.
bool keepsDerivatives(CurveKind k) { return k == CurveKind::NaturalCubic; }

// Chunks hold patches of a curve whose patches are local (hasLocalPatches) or kept; another kind is one chunk,
// flattened whole.
bool chunked(const Curve& c) { return hasLocalPatches(c) || keepsDerivatives(c.kind); }
int patchCountOf(const Curve& c) { return chunked(c) ? static_cast<int>(patchCount(c)) : 1; }

// The points whose markers (and control polygon edges) chunk [p0, p1) of `patches` draws: each point in one chunk.
std::pair<int, int> chunkPoints(const Curve& c, const CurvePatches& cp, int p0, int p1, int patches) {
    const bool last = p1 == patches;
    if (c.kind == CurveKind::BezierSpline) return {3 * p0, 3 * p1 + (last ? 1 : 0) - 3 * p0};
    if (hasKnotVector(c.kind)) {  // patch j (knot span s) uses control points s - p .. s: the last chunk takes the rest
        auto firstPoint = [&](int j) { return static_cast<int>(cp.knotSpan(static_cast<std::size_t>(j))) - c.degree; };
        // and the first chunk the points before: where the domain's first knot repeats (u_p = u_p+1), the first patch's
        // span is past p, and the points before it bear on no patch but are still drawn.
        const int a = p0 == 0 ? 0 : firstPoint(p0);
        return {a, (last ? static_cast<int>(c.points.size()) : firstPoint(p1)) - a};
    }
    return {p0, p1 + (last && !c.closed ? 1 : 0) - p0};  // knot j starts patch j
}

}  // namespace

bool boundsInView(glm::dvec2 lo, glm::dvec2 hi, const ViewTransform& view, double marginPx) {
    if (!(lo.x <= hi.x && lo.y <= hi.y)) return false;
    const glm::dvec2 a = view.worldToPixel(lo), b = view.worldToPixel(hi);
    const glm::dvec2 pmin = glm::min(a, b), pmax = glm::max(a, b);
    const glm::dvec2 c0 = glm::dvec2(view.origin), c1 = c0 + glm::dvec2(view.size);  // the canvas
    return pmax.x >= c0.x - marginPx && pmin.x <= c1.x + marginPx && pmax.y >= c0.y - marginPx && pmin.y <= c1.y + marginPx;
}

// ---------------------------------------------------------------------------------------------------------
// Following edits

void StrokeCache::computeBounds(CurveStrokes& cs, StrokeChunk& k, const Curve& c) {
    glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    auto add = [&](const Point& p) {
        lo = glm::min(lo, glm::dvec2(p.x, p.y));
        hi = glm::max(hi, glm::dvec2(p.x, p.y));
    };
    const CurvePatches& patches = patchesOf(cs, c);
    std::vector<Point>& scratch = controlScratch_;
    for (int p = k.firstPatch; p < k.firstPatch + k.patchCount; ++p)
        for (const Point& q : patches.controls(static_cast<std::size_t>(p), scratch)) add(q);
    if (hasKnotVector(c.kind)) {  // its markers and polygon, to the point that joins the next chunk
        const int end = std::min(k.firstPoint + k.pointCount + 1, static_cast<int>(c.points.size()));
        for (int i = k.firstPoint; i < end; ++i) add(c.points[static_cast<std::size_t>(i)]);
    }
    if (hasGradientHandles(c.kind))  // the whole gradient line of every knot the chunk draws: both handles
        for (int i = k.firstPoint; i < k.firstPoint + k.pointCount; ++i) {
            const Point& knot = c.points[static_cast<std::size_t>(i)];
            const Point g = curveTangentAt(c, static_cast<std::size_t>(i));
            add(hermiteHandle(knot, g));
            add(hermiteHandle(knot, -g));
        }
    k.lo = lo;
    k.hi = hi;
    if (!k.built && keepsDerivatives(c.kind))  // what its bounds hold, to compare later moves with
        for (int p = k.firstPatch; p < k.firstPatch + k.patchCount; ++p)
            noteDrawn(cs, patches, p);
}

const CurvePatches& StrokeCache::patchesOf(const CurveStrokes& cs, const Curve& c) {
    const bool kept = keepsDerivatives(c.kind) && cs.derivatives.size() == c.points.size();
    const std::vector<Point>* derivatives = kept ? &cs.derivatives : nullptr;
    if (!patches_ || patchesCurve_ != &c || patchesDerivatives_ != derivatives || patchesGeneration_ != generation_) {
        if (kept) patches_.emplace(c, derivatives);  // O(1): a view of the kept derivatives
        else patches_.emplace(c, cs.spans);          // a bspline's spans, kept since its reset: O(1)
        patchesCurve_ = &c;
        patchesDerivatives_ = derivatives;
        patchesGeneration_ = generation_;
    }
    return *patches_;
}

void StrokeCache::noteDrawn(CurveStrokes& cs, const CurvePatches& patches, int patch) {
    if (!keepsDerivatives(cs.kind) || static_cast<std::size_t>(patch) >= cs.drawn.size()) return;
    const std::span<const Point> q = patches.controls(static_cast<std::size_t>(patch), controlScratch_);
    std::copy(q.begin(), q.end(), cs.drawn[static_cast<std::size_t>(patch)].begin());
}

void StrokeCache::markMovedPatches(CurveStrokes& cs, const Curve& c) {
    // Runs whose windows come near each other are one move: an update keeps the old derivatives at its cuts,
    // right (to rounding) only when no other moved knot lies within a window's width of them.
    std::vector<std::pair<int, int>>& runs = cs.movedKnots;
    std::sort(runs.begin(), runs.end());
    const int reach = 2 * static_cast<int>(kNaturalCubicWindow) + 3;
    std::vector<std::pair<int, int>> moves;
    for (const auto& r : runs)
        if (!moves.empty() && r.first <= moves.back().second + reach) moves.back().second = std::max(moves.back().second, r.second);
        else moves.push_back(r);
    runs.clear();
    const int n = static_cast<int>(c.points.size());
    if (c.closed && moves.size() > 1 && moves.front().first + n <= moves.back().second + reach)  // near round the seam
        moves = {{moves.front().first, moves.back().second}};
    for (const auto& [first, last] : moves)
        updateNaturalCubicDerivatives(c, static_cast<std::size_t>(first), static_cast<std::size_t>(last), cs.derivatives);
    // Beyond the windows no patch moved; inside them, those that moved by more than the tolerance are flattened
    // again, and every chunk reached takes its bounds again.
    const CurvePatches& patches = patchesOf(cs, c);
    const double limit = tolPx_ / view_.scale;  // world units: the tolerance in pixels at this view
    for (const auto& [first, last] : moves)
        for (const PatchRange& r : patchesTouchedBy(c, static_cast<std::size_t>(first), static_cast<std::size_t>(last)))
            for (std::size_t p = r.first; p < r.last; ++p) {
                const std::size_t ki = chunkOfPatch(cs, static_cast<int>(p));
                StrokeChunk& k = cs.chunks[ki];
                k.boundsStale = true;
                if (cs.touched.empty() || cs.touched.back() != static_cast<int>(ki)) cs.touched.push_back(static_cast<int>(ki));
                const std::span<const Point> q = patches.controls(p, controlScratch_);
                const std::array<Point, 4>& was = cs.drawn[p];
                // A Bezier's points are convex combinations of its control points: none moved farther than they did.
                double moved = 0;
                for (std::size_t i = 0; i < 4; ++i) moved = std::max(moved, glm::length(glm::dvec2(q[i].x - was[i].x, q[i].y - was[i].y)));
                if (moved > limit && k.built) k.stale.push_back(static_cast<int>(p));
            }
}

void StrokeCache::reset(CurveStrokes& cs, const Curve& c) {
    const std::uint32_t handle = cs.backendHandle;
    cs = CurveStrokes{};
    cs.backendHandle = handle;
    cs.valid = !curveProblem(c);
    cs.kind = c.kind;
    cs.closed = c.closed;
    cs.points = c.points.size();
    cs.piecewise = cs.valid && chunked(c);
    cs.patches = cs.valid ? patchCountOf(c) : 0;
    cs.relayout = true;
    if (!cs.valid) return;
    if (hasKnotVector(c.kind)) {  // its knot spans, for every later step that only moves points
        cs.spans = std::make_shared<const BSplineSpans>(c);
        cs.degree = c.degree;
        cs.knotCount = c.knots.size();
        cs.weightCount = c.weights.size();
    }
    if (cs.piecewise && keepsDerivatives(c.kind)) {
        cs.drawn.assign(static_cast<std::size_t>(cs.patches), {});
        cs.derivatives = naturalCubicDerivatives(c.points, c.endTangents, c.closed);  // the one whole solve
    }
    if (!cs.piecewise) {
        StrokeChunk k;
        k.patchCount = cs.patches;
        k.pointCount = static_cast<int>(c.points.size());
        cs.chunks.push_back(std::move(k));
        return;
    }
    for (int p0 = 0; p0 < cs.patches; p0 += kPatchesPerChunk) {
        StrokeChunk k;
        k.firstPatch = p0;
        k.patchCount = std::min(kPatchesPerChunk, cs.patches - p0);
        std::tie(k.firstPoint, k.pointCount) = chunkPoints(c, patchesOf(cs, c), p0, p0 + k.patchCount, cs.patches);
        computeBounds(cs, k, c);
        cs.chunks.push_back(std::move(k));
    }
}

void StrokeCache::markPoints(CurveStrokes& cs, const Curve& c, int first, int last) {
    const int n = static_cast<int>(c.points.size());
    if (!cs.valid || cs.kind != c.kind || cs.closed != c.closed || cs.points != c.points.size()) return reset(cs, c);
    if (hasKnotVector(c.kind) &&  // knots, degree and weights change by a curve edit; a stray one starts again
        (cs.degree != c.degree || cs.knotCount != c.knots.size() || cs.weightCount != c.weights.size()))
        return reset(cs, c);
    first = std::max(first, 0);
    last = std::min(last, n - 1);
    if (first > last) return;
    for (int i = first; i <= last; ++i) {  // a point that makes the curve invalid: it draws nothing now
        const auto s = static_cast<std::size_t>(i);
        if (!isPointOfDim(c.points[s], c.dim)) return reset(cs, c);
        if (s < c.tangents.size() && c.tangents[s] && !isPointOfDim(*c.tangents[s], c.dim)) return reset(cs, c);
    }
    if (!c.tangents.empty() && c.tangents.size() != c.points.size()) return reset(cs, c);
    if (!cs.piecewise) {
        cs.chunks[0].built = false;
        cs.touched.push_back(0);
        return;
    }
    if (keepsDerivatives(c.kind)) {  // the windows of the moved knots: see markMovedPatches
        cs.movedKnots.push_back({first, last});
        return;
    }
    std::vector<int> patches;
    const std::vector<PatchRange> touched =
        hasKnotVector(c.kind)  // its spans: O(log m), not a scan of its knots
            ? patchesTouchedBy(patchesOf(cs, c), static_cast<size_t>(first), static_cast<size_t>(last))
            : patchesTouchedBy(c, static_cast<size_t>(first), static_cast<size_t>(last));
    for (const PatchRange& r : touched)
        for (size_t p = r.first; p < r.last; ++p) patches.push_back(static_cast<int>(p));
    for (int p : patches) {
        const std::size_t ki = chunkOfPatch(cs, p);
        StrokeChunk& k = cs.chunks[ki];
        k.boundsStale = true;
        if (k.built) k.stale.push_back(p);
        if (cs.touched.empty() || cs.touched.back() != static_cast<int>(ki)) cs.touched.push_back(static_cast<int>(ki));
    }
}

std::size_t StrokeCache::chunkOfPatch(const CurveStrokes& cs, int patch) {
    const auto it = std::upper_bound(cs.chunks.begin(), cs.chunks.end(), patch,
                                     [](int p, const StrokeChunk& k) { return p < k.firstPatch; });
    return it == cs.chunks.begin() ? 0 : static_cast<std::size_t>(it - cs.chunks.begin()) - 1;
}

namespace {
// Removes patches [a, b) (local) of a chunk and inserts `count` new ones at a with no segments yet.
void replacePatches(StrokeChunk& k, std::size_t a, std::size_t b, std::size_t count) {
    k.patchCount = k.patchCount - static_cast<int>(b - a) + static_cast<int>(count);
    if (!k.built) return;
    const std::size_t from = a ? k.patchEnd[a - 1] : 0, to = b ? k.patchEnd[b - 1] : 0;
    k.segments.erase(k.segments.begin() + static_cast<std::ptrdiff_t>(from), k.segments.begin() + static_cast<std::ptrdiff_t>(to));
    k.patchEnd.erase(k.patchEnd.begin() + static_cast<std::ptrdiff_t>(a), k.patchEnd.begin() + static_cast<std::ptrdiff_t>(b));
    for (std::size_t q = a; q < k.patchEnd.size(); ++q) k.patchEnd[q] -= static_cast<std::uint32_t>(to - from);
    k.patchEnd.insert(k.patchEnd.begin() + static_cast<std::ptrdiff_t>(a), count, static_cast<std::uint32_t>(from));
    if (k.dirtyFrom >= k.dirtyTo) k.dirtyFrom = from, k.dirtyTo = k.segments.size();
    else k.dirtyFrom = std::min(k.dirtyFrom, from), k.dirtyTo = std::max(k.dirtyTo, k.segments.size());
}
}  // namespace

void StrokeCache::splicePoints(CurveStrokes& cs, const Curve& c, int first, int removed, int inserted) {
    const std::size_t n = c.points.size();
    // The unit local chains; a bspline's spans move with its knots.
    const bool spliceable = hasLocalPatches(c) && !hasKnotVector(c.kind);
    if (!spliceable || !cs.valid || !cs.piecewise || cs.kind != c.kind || cs.closed != c.closed || first < 0 || removed < 0 ||
        inserted < 0 || cs.points + static_cast<std::size_t>(inserted) != n + static_cast<std::size_t>(removed) ||
        cs.chunks.empty())
        return reset(cs, c);
    // A valid chain spliced with finite points stays valid when its counts fit the kind.
    for (std::size_t i = static_cast<std::size_t>(first); i < static_cast<std::size_t>(first + inserted); ++i) {
        if (!isPointOfDim(c.points[i], c.dim)) return reset(cs, c);
        if (i < c.tangents.size() && c.tangents[i] && !isPointOfDim(*c.tangents[i], c.dim)) return reset(cs, c);
    }
    if (!c.tangents.empty() && c.tangents.size() != n) return reset(cs, c);
    if (!kindFacts(c.kind).count.allows(n)) return reset(cs, c);
    const int patches = static_cast<int>(patchCount(c));
    if (patches < 1) return reset(cs, c);
    const std::size_t lo = first == 0 ? 0 : static_cast<std::size_t>(first) - 1;
    const std::size_t hi = std::min(static_cast<std::size_t>(first + inserted), n - 1);
    const std::vector<PatchRange> touched = patchesTouchedBy(c, lo, hi);
    const int delta = patches - cs.patches;
    if (touched.size() != 1) return reset(cs, c);  // round the seam of a closed curve
    const int na = static_cast<int>(touched[0].first), nb = static_cast<int>(touched[0].last), ob = nb - delta;
    if (ob < na || ob > cs.patches) return reset(cs, c);
    // The host: the chunk holding old patch na (or, when no old patch is replaced, the one ending there).
    const std::size_t host = chunkOfPatch(cs, na < ob ? na : std::max(na - 1, 0));
    bool relayout = false;
    for (std::size_t ki = host; ki < cs.chunks.size(); ++ki) {
        StrokeChunk& k = cs.chunks[ki];
        const int s = k.firstPatch, e = k.firstPatch + k.patchCount;
        if (ki != host && s >= ob) break;
        const int a = std::max(na, s), b = std::min(ob, e);
        const std::size_t la = static_cast<std::size_t>(std::max(a - s, 0)), lb = static_cast<std::size_t>(std::max(b - s, 0));
        replacePatches(k, la, std::max(la, lb), ki == host ? static_cast<std::size_t>(nb - na) : 0);
        k.boundsStale = true;
    }
    // Stale patches named in the old numbering, and the chunks' places, follow; emptied chunks go.
    std::vector<StrokeChunk> kept;
    int at = 0;
    for (std::size_t ki = 0; ki < cs.chunks.size(); ++ki) {
        StrokeChunk& k = cs.chunks[ki];
        if (ki >= host) {
            std::vector<int> stale;
            for (int p : k.stale)
                if (p < na) stale.push_back(p);
                else if (p >= ob) stale.push_back(p + delta);
            if (ki == host && k.built)
                for (int p = na; p < nb; ++p) stale.push_back(p);
            k.stale = std::move(stale);
        }
        if (k.patchCount == 0) {
            relayout = true;
            continue;
        }
        k.firstPatch = at;
        at += k.patchCount;
        if (k.patchCount > 2 * kPatchesPerChunk) {  // grown past twice the size: cut again, flattened afresh
            for (int p0 = k.firstPatch; p0 < at; p0 += kPatchesPerChunk) {
                StrokeChunk piece;
                piece.firstPatch = p0;
                piece.patchCount = std::min(kPatchesPerChunk, at - p0);
                piece.boundsStale = true;
                kept.push_back(std::move(piece));
            }
            relayout = true;
            continue;
        }
        kept.push_back(std::move(k));
    }
    cs.chunks = std::move(kept);
    for (StrokeChunk& k : cs.chunks)
        std::tie(k.firstPoint, k.pointCount) = chunkPoints(c, patchesOf(cs, c), k.firstPatch, k.firstPatch + k.patchCount, patches);
    cs.points = n;
    cs.patches = patches;
    if (relayout) {
        cs.relayout = true;
        cs.scanAll = true;
    }
    for (std::size_t ki = 0; ki < cs.chunks.size(); ++ki)
        if (cs.chunks[ki].boundsStale) cs.touched.push_back(static_cast<int>(ki));
    markPoints(cs, c, static_cast<int>(lo), static_cast<int>(hi));
}

void StrokeCache::release(CurveStrokes& cs) {
    if (cs.backendHandle) released_.push_back(cs.backendHandle);
    cs.backendHandle = 0;
}

void StrokeCache::applyEdits(std::span<const Curve> curves, const SceneEdits& edits) {
    // First the indices (edits name curves as they were numbered then); the data is read afterwards, from the
    // curves as they are now.
    for (const SceneEdit& e : edits.entries()) {
        const int count = static_cast<int>(curves_.size());
        switch (e.kind) {
            case SceneEdit::Kind::All:
                for (CurveStrokes& cs : curves_) release(cs);
                curves_.assign(curves.size(), CurveStrokes{});
                break;
            case SceneEdit::Kind::Inserted:
                if (e.curve >= 0 && e.curve <= count) curves_.insert(curves_.begin() + e.curve, CurveStrokes{});
                else {
                    for (CurveStrokes& cs : curves_) release(cs);
                    curves_.assign(curves.size(), CurveStrokes{});
                }
                break;
            case SceneEdit::Kind::Removed:
                if (e.curve >= 0 && e.curve < count) {
                    release(curves_[static_cast<std::size_t>(e.curve)]);
                    curves_.erase(curves_.begin() + e.curve);
                }
                break;
            case SceneEdit::Kind::Curve:
                if (e.curve >= 0 && e.curve < count) curves_[static_cast<std::size_t>(e.curve)].needsReset = true;
                break;
            case SceneEdit::Kind::Points:
                if (e.curve >= 0 && e.curve < count) {
                    CurveStrokes& cs = curves_[static_cast<std::size_t>(e.curve)];
                    if (cs.pending.size() >= 64) cs.needsReset = true;
                    else cs.pending.push_back({e.first, e.last});
                }
                break;
            case SceneEdit::Kind::Spliced:
                if (e.curve >= 0 && e.curve < count) {
                    CurveStrokes& cs = curves_[static_cast<std::size_t>(e.curve)];
                    // Point edits named before the splice are in the old numbering: start again then.
                    if (cs.splice || !cs.pending.empty()) cs.needsReset = true;
                    else cs.splice = e;
                }
                break;
        }
    }
    if (curves_.size() != curves.size()) {  // edits that do not add up: start again
        for (CurveStrokes& cs : curves_) release(cs);
        curves_.assign(curves.size(), CurveStrokes{});
    }
    for (std::size_t i = 0; i < curves.size(); ++i) {
        CurveStrokes& cs = curves_[i];
        if (cs.needsReset || !cs.seen) {
            reset(cs, curves[i]);
        } else {
            if (cs.splice) splicePoints(cs, curves[i], cs.splice->first, cs.splice->last - cs.splice->first + 1, cs.splice->inserted);
            for (const auto& [first, last] : cs.pending) markPoints(cs, curves[i], first, last);
            if (!cs.movedKnots.empty() && cs.piecewise && keepsDerivatives(cs.kind)) markMovedPatches(cs, curves[i]);
        }
        cs.movedKnots.clear();
        cs.pending.clear();
        cs.splice.reset();
        cs.copy.reset();
    }
}

void StrokeCache::compareWithCopies(std::span<const Curve> curves) {
    while (curves_.size() > curves.size()) {
        release(curves_.back());
        curves_.pop_back();
    }
    curves_.resize(curves.size());
    for (std::size_t i = 0; i < curves.size(); ++i) {
        CurveStrokes& cs = curves_[i];
        const Curve& c = curves[i];
        if (cs.seen && cs.copy && *cs.copy == c) continue;
        const bool sameShape = cs.seen && cs.copy && cs.copy->kind == c.kind && cs.copy->closed == c.closed &&
                               cs.copy->dim == c.dim && cs.copy->points.size() == c.points.size() &&
                               cs.copy->tangents.size() == c.tangents.size() && cs.copy->degree == c.degree &&
                               cs.copy->knots == c.knots && cs.copy->weights == c.weights && cs.copy->alpha == c.alpha &&
                               cs.copy->endTangents == c.endTangents;
        if (!sameShape) {
            reset(cs, c);
        } else {
            // Runs of points (or gradients) that differ, as the edits would have named them.
            const int n = static_cast<int>(c.points.size());
            int runStart = -1;
            for (int p = 0; p <= n; ++p) {
                const auto s = static_cast<std::size_t>(p);
                const bool differs = p < n && (cs.copy->points[s] != c.points[s] ||
                                               (s < c.tangents.size() && cs.copy->tangents[s] != c.tangents[s]));
                if (differs && runStart < 0) runStart = p;
                if (!differs && runStart >= 0) {
                    markPoints(cs, c, runStart, p - 1);
                    runStart = -1;
                }
            }
            if (!cs.movedKnots.empty() && cs.piecewise && keepsDerivatives(cs.kind)) markMovedPatches(cs, c);
            cs.movedKnots.clear();
        }
        cs.copy = c;
    }
}

// ---------------------------------------------------------------------------------------------------------
// Flattening what is in view

void StrokeCache::flattenPatch(PatchFlattener& flattener, int patch, std::vector<StrokeSegment>& out) {
    const std::span<const FlatVertex> flat = flattener.flatten(static_cast<std::size_t>(patch)).vertices;
    double s = 0;  // lengths from the patch's start: curves are solid, so no later patch depends on them
    for (std::size_t i = 1; i < flat.size(); ++i) {
        const glm::dvec2 a(flat[i - 1].p.x, flat[i - 1].p.y), b(flat[i].p.x, flat[i].p.y);
        out.push_back({glm::vec2(a), glm::vec2(b), static_cast<float>(s)});
        s += glm::length(b - a);
    }
    ++stats_.patchesFlattened;
}

namespace {
void markDirty(StrokeChunk& k, std::size_t from, std::size_t to) {
    if (k.dirtyFrom >= k.dirtyTo) {
        k.dirtyFrom = from;
        k.dirtyTo = to;
    } else {
        k.dirtyFrom = std::min(k.dirtyFrom, from);
        k.dirtyTo = std::max(k.dirtyTo, to);
    }
}
}  // namespace

// Appends chunk k's segments to out (and, given patchEnd, where each patch's end up, counted from out's start).
int StrokeCache::flattenChunkInto(const StrokeChunk& k, const Curve& c, CurveStrokes& cs,
                                  std::vector<StrokeSegment>& out, std::vector<std::uint32_t>* patchEnd) {
    if (!cs.piecewise) {
        const PixelPolyline poly = flattenToPixels(c, view_, tolPx_);
        std::vector<StrokeSegment> segments = strokeSegments(poly.points);
        if (out.empty()) out = std::move(segments);
        else out.insert(out.end(), segments.begin(), segments.end());
        if (patchEnd) patchEnd->push_back(static_cast<std::uint32_t>(out.size()));
        stats_.patchesFlattened += std::max(1, cs.patches);
        return std::max(1, cs.patches);
    }
    const CurvePatches& patches = patchesOf(cs, c);
    PatchFlattener flattener(patches, flattening());
    for (int p = k.firstPatch; p < k.firstPatch + k.patchCount; ++p) {
        flattenPatch(flattener, p, out);
        noteDrawn(cs, patches, p);
        if (patchEnd) patchEnd->push_back(static_cast<std::uint32_t>(out.size()));
    }
    return k.patchCount;
}

int StrokeCache::flattenChunk(int i, int chunk, const Curve& c, std::vector<StrokeSegment>& out) {
    CurveStrokes& cs = curves_[static_cast<std::size_t>(i)];
    return flattenChunkInto(cs.chunks[static_cast<std::size_t>(chunk)], c, cs, out, nullptr);
}

void StrokeCache::setKeepSegments(bool keep) {
    if (keep == keep_) return;
    keep_ = keep;
    for (CurveStrokes& cs : curves_) {  // what is kept, or not, from now on: look at every chunk again
        cs.scanAll = true;
        for (StrokeChunk& k : cs.chunks) {
            k.built = false;
            k.stale.clear();
            std::vector<StrokeSegment>().swap(k.segments);
            std::vector<std::uint32_t>().swap(k.patchEnd);
        }
    }
}

void StrokeCache::rebuildChunk(StrokeChunk& k, const Curve& c, CurveStrokes& cs) {
    k.segments.clear();
    k.patchEnd.clear();
    k.stale.clear();
    flattenChunkInto(k, c, cs, k.segments, &k.patchEnd);
    k.segments.shrink_to_fit();  // a chunk is flattened whole rarely and kept long: no growth slack
    k.built = true;
    ++stats_.chunksBuilt;
    markDirty(k, 0, k.segments.size());
}

void StrokeCache::refreshStale(StrokeChunk& k, const Curve& c, CurveStrokes& cs) {
    std::sort(k.stale.begin(), k.stale.end());
    k.stale.erase(std::unique(k.stale.begin(), k.stale.end()), k.stale.end());
    const CurvePatches& patches = patchesOf(cs, c);
    PatchFlattener flattener(patches, flattening());
    for (int p : k.stale) {
        noteDrawn(cs, patches, p);
        const std::size_t local = static_cast<std::size_t>(p - k.firstPatch);
        const std::size_t begin = local ? k.patchEnd[local - 1] : 0, end = k.patchEnd[local];
        scratch_.clear();
        flattenPatch(flattener, p, scratch_);
        const std::ptrdiff_t delta = static_cast<std::ptrdiff_t>(scratch_.size()) - static_cast<std::ptrdiff_t>(end - begin);
        if (delta == 0) {
            std::copy(scratch_.begin(), scratch_.end(), k.segments.begin() + static_cast<std::ptrdiff_t>(begin));
            markDirty(k, begin, end);
            continue;
        }
        k.segments.erase(k.segments.begin() + static_cast<std::ptrdiff_t>(begin), k.segments.begin() + static_cast<std::ptrdiff_t>(end));
        k.segments.insert(k.segments.begin() + static_cast<std::ptrdiff_t>(begin), scratch_.begin(), scratch_.end());
        for (std::size_t q = local; q < k.patchEnd.size(); ++q)
            k.patchEnd[q] = static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(k.patchEnd[q]) + delta);
        markDirty(k, begin, k.segments.size());  // what follows moved
    }
    k.stale.clear();
}

void StrokeCache::build(CurveStrokes& cs, const Curve& c, bool hidden) {
    bool any = false;
    // After a drag step only the chunks it reached can have changed: a step costs the same in 10^3 or 10^6 points.
    if (hidden != cs.wasHidden) cs.scanAll = true;
    cs.wasHidden = hidden;
    std::vector<int>& touched = cs.touched;
    if (!cs.scanAll) {
        std::sort(touched.begin(), touched.end());
        touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    }
    const std::size_t count = cs.scanAll ? cs.chunks.size() : touched.size();
    for (std::size_t t = 0; t < count; ++t) {
        StrokeChunk& k = cs.chunks[cs.scanAll ? t : static_cast<std::size_t>(touched[t])];
        if (k.boundsStale) {
            computeBounds(cs, k, c);
            k.boundsStale = false;
        }
        k.inView = !hidden && cs.valid && (!cs.piecewise || boundsInView(k.lo, k.hi, view_, kCullMarginPx));
        if (hidden) continue;  // stale patches wait until the curve is shown
        if (!keep_) {  // the drawing flattens it (flattenChunk)
            k.stale.clear();
            continue;
        }
        if (!k.inView) {
            if (!k.stale.empty()) {  // out of sight: flattened afresh when it comes back
                k.built = false;
                k.stale.clear();
            }
            continue;
        }
        if (!k.built || 2 * k.stale.size() > static_cast<std::size_t>(k.patchCount)) {
            rebuildChunk(k, c, cs);
            any = true;
        } else if (!k.stale.empty()) {
            refreshStale(k, c, cs);
            any = true;
        }
    }
    if (any) ++stats_.curvesRebuilt;
    if (!hidden) {  // a hidden curve keeps its list until it is shown (then everything is looked at anyway)
        cs.scanAll = false;
        touched.clear();
    }
}

// ---------------------------------------------------------------------------------------------------------
// The frame

void StrokeCache::update(std::span<const Curve> curves, const ViewTransform& view, double tolPx, const SceneEdits* edits) {
    stats_ = {};
    ++generation_;
    if (!(view == view_) || tolPx != tolPx_) {
        view_ = view;
        tolPx_ = tolPx;
        // world -> pixel is per-axis affine (flattenToPixels' map, ViewTransform::toPixels).
        map_ = view.toPixels();
        const glm::dvec2 lo = glm::dvec2(view.origin), hi = lo + glm::dvec2(view.size);
        clip_ = Box2{lo - kCullMarginPx, hi + kCullMarginPx};
        for (CurveStrokes& cs : curves_) {
            cs.scanAll = true;
            for (StrokeChunk& k : cs.chunks) {
                k.built = false;
                k.stale.clear();
            }
        }
    }
    if (edits) applyEdits(curves, *edits);
    else compareWithCopies(curves);
    for (std::size_t i = 0; i < curves.size(); ++i) {
        curves_[i].seen = true;
        build(curves_[i], curves[i], curves[i].hidden);
    }
}

void StrokeCache::clear() {
    for (CurveStrokes& cs : curves_) release(cs);
    curves_.clear();
    tolPx_ = -1;
}

std::vector<std::uint32_t> StrokeCache::takeReleased() {
    std::vector<std::uint32_t> out;
    out.swap(released_);
    return out;
}

std::size_t StrokeCache::memoryBytes() const {
    std::size_t bytes = curves_.capacity() * sizeof(CurveStrokes);
    for (const CurveStrokes& cs : curves_) {
        bytes += cs.chunks.capacity() * sizeof(StrokeChunk);
        for (const StrokeChunk& k : cs.chunks)
            bytes += k.segments.capacity() * sizeof(StrokeSegment) + k.patchEnd.capacity() * 4 + k.stale.capacity() * 4;
        if (cs.copy) bytes += cs.copy->points.capacity() * sizeof(Point) + cs.copy->tangents.capacity() * sizeof(std::optional<Point>);
        bytes += cs.derivatives.capacity() * sizeof(Point) + cs.drawn.capacity() * sizeof(std::array<Point, 4>);
    }
    return bytes;
}

}  // namespace splinelab
