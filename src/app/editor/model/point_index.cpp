// The pick index: per curve a uniform grid (about four entries per cell) whose cells live in an
// open-addressing hash table, each cell a doubly linked list through per-entry arrays, so that moving a point
// is O(1) and a pick visits the few cells under the pick radius.
#include "editor/model/point_index.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "curves/hermite.hpp"
#include "curves/kind_facts.hpp"
#include "curves/patches.hpp"

namespace splinelab {

namespace {

constexpr std::int64_t kCellLimit = std::int64_t(1) << 30;  // cell coordinates are clamped to +-2^30

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

bool finite2(glm::dvec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

// What the scan of pickPoint keeps: the smallest distance, ties to the later curve and within a curve to the
// later entry of its scan order (handles first, then points: a knot beats its own handle).
struct PointIndex::Best {
    double d2 = std::numeric_limits<double>::infinity();
    int curve = -1;
    std::int64_t rank = -1;
    std::optional<PointRef> ref;
    void offer(double dist2, int ci, std::int64_t r, const PointRef& p) {
        if (dist2 < d2 || (dist2 == d2 && (ci > curve || (ci == curve && r > rank)))) {
            d2 = dist2;
            curve = ci;
            rank = r;
            ref = p;
        }
    }
};

// ---------------------------------------------------------------------------------------------------------
// Cells and their table

std::int64_t PointIndex::cellCoord(double v, double inverseCell) {
    const double c = std::floor(v * inverseCell);
    if (!(c > -static_cast<double>(kCellLimit))) return -kCellLimit;  // also NaN
    if (c > static_cast<double>(kCellLimit)) return kCellLimit;
    return static_cast<std::int64_t>(c);
}

std::uint64_t PointIndex::cellKey(const Grid& g, glm::dvec2 p) {
    const auto x = static_cast<std::uint64_t>(cellCoord(p.x, g.inverseCell) + (std::int64_t(1) << 31));
    const auto y = static_cast<std::uint64_t>(cellCoord(p.y, g.inverseCell) + (std::int64_t(1) << 31));
    return (x << 32) | y;  // never ~0: both halves are below 2^32 - 1
}

const PointIndex::Slot* PointIndex::findSlot(const Grid& g, std::uint64_t key) {
    if (g.slots.empty()) return nullptr;
    const std::size_t mask = g.slots.size() - 1;
    for (std::size_t i = mix(key) & mask;; i = (i + 1) & mask) {
        const Slot& s = g.slots[i];
        if (s.key == key) return &s;
        if (s.key == ~std::uint64_t(0)) return nullptr;
    }
}

PointIndex::Slot* PointIndex::findSlot(Grid& g, std::uint64_t key, bool create) {
    if (create && (g.usedSlots + 1) * 2 > g.slots.size()) {
        std::size_t live = 0;
        for (const Slot& s : g.slots) live += s.key != ~std::uint64_t(0) && s.head != kNone;
        rehash(g, std::bit_ceil(std::max<std::size_t>(16, (live + 1) * 4)));
    }
    if (g.slots.empty()) return nullptr;
    const std::size_t mask = g.slots.size() - 1;
    for (std::size_t i = mix(key) & mask;; i = (i + 1) & mask) {
        Slot& s = g.slots[i];
        if (s.key == key) return &s;
        if (s.key == ~std::uint64_t(0)) {
            if (!create) return nullptr;
            s.key = key;
            ++g.usedSlots;
            return &s;
        }
    }
}

// Keeps the cells that hold entries; the emptied ones a drag left behind are dropped.
void PointIndex::rehash(Grid& g, std::size_t capacity) {
    std::vector<Slot> old = std::move(g.slots);
    g.slots.assign(capacity, Slot{});
    g.usedSlots = 0;
    const std::size_t mask = capacity - 1;
    for (const Slot& s : old) {
        if (s.key == ~std::uint64_t(0) || s.head == kNone) continue;
        std::size_t i = mix(s.key) & mask;
        while (g.slots[i].key != ~std::uint64_t(0)) i = (i + 1) & mask;
        g.slots[i] = s;
        ++g.usedSlots;
    }
}

void PointIndex::link(Grid& g, std::uint32_t id) {
    Slot* s = findSlot(g, cellKey(g, g.pos[id]), true);
    g.next[id] = s->head;
    g.prev[id] = kNone;
    if (s->head != kNone) g.prev[s->head] = id;
    s->head = id;
    g.indexed[id] = 1;
    g.lo = glm::min(g.lo, g.pos[id]);
    g.hi = glm::max(g.hi, g.pos[id]);
}

void PointIndex::unlink(Grid& g, std::uint32_t id) {
    if (g.prev[id] != kNone) {
        g.next[g.prev[id]] = g.next[id];
    } else {
        Slot* s = findSlot(g, cellKey(g, g.pos[id]), false);
        s->head = g.next[id];
    }
    if (g.next[id] != kNone) g.prev[g.next[id]] = g.prev[id];
    g.indexed[id] = 0;
}

void PointIndex::move(Grid& g, std::uint32_t id, glm::dvec2 p) {
    const bool finite = finite2(p);
    if (g.indexed[id] && finite && cellKey(g, g.pos[id]) == cellKey(g, p)) {
        g.pos[id] = p;
        g.lo = glm::min(g.lo, p);
        g.hi = glm::max(g.hi, p);
        return;
    }
    if (g.indexed[id]) unlink(g, id);
    g.pos[id] = p;
    if (finite) link(g, id);
}

// ---------------------------------------------------------------------------------------------------------
// Building and following edits

void PointIndex::build(Grid& g, const Curve& c) {
    g = Grid{};
    g.kind = c.kind;
    g.closed = c.closed;
    g.points = static_cast<std::uint32_t>(c.points.size());
    g.handles = hasGradientHandles(c.kind) && !curveProblem(c);
    const std::size_t n = c.points.size(), count = g.handles ? 2 * n : n;
    g.pos.resize(count);
    for (std::size_t i = 0; i < n; ++i) g.pos[i] = {c.points[i].x, c.points[i].y};
    if (g.handles) {
        for (std::size_t i = 0; i < n; ++i) {
            const Point h = knotHandle(c, i);
            g.pos[n + i] = {h.x, h.y};
        }
    }
    // About four entries per cell over the bounding box; along a line, four per cell along it.
    glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    std::size_t finite = 0;
    for (const glm::dvec2& p : g.pos)
        if (finite2(p)) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
            ++finite;
        }
    double cell = 1;
    if (finite > 0) {
        const double w = hi.x - lo.x, h = hi.y - lo.y, N = static_cast<double>(finite);
        cell = std::max(2 * std::sqrt(w * h / N), 4 * std::max(w, h) / N);
        // Cells no finer than the coordinates' own resolution, so that floor(x / cell) stays meaningful.
        cell = std::max(cell, 1e-12 * std::max({std::abs(lo.x), std::abs(lo.y), std::abs(hi.x), std::abs(hi.y)}));
        if (!(cell > 0) || !std::isfinite(cell)) cell = 1;
    }
    g.inverseCell = 1 / cell;
    g.next.assign(count, kNone);
    g.prev.assign(count, kNone);
    g.indexed.assign(count, 0);
    g.lo = glm::dvec2(std::numeric_limits<double>::infinity());
    g.hi = glm::dvec2(-std::numeric_limits<double>::infinity());
    rehash(g, std::bit_ceil(std::max<std::size_t>(16, finite / 2 + 16)));
    for (std::uint32_t id = 0; id < count; ++id)
        if (finite2(g.pos[id])) link(g, id);
    layChunks(g, c);
}

void PointIndex::layChunks(Grid& g, const Curve& c) {
    g.chain = hasLocalPatches(c) && (hasGradientHandles(c.kind) ? g.handles : !curveProblem(c));
    g.spans.reset();
    if (g.chain && hasKnotVector(c.kind)) {  // its knot spans: every later pick and drag step reuses them
        g.spans = std::make_shared<const BSplineSpans>(c);
        g.degree = c.degree;
        g.knotCount = c.knots.size();
        g.weightCount = c.weights.size();
    }
    g.patches = !g.chain ? 0 : g.spans ? g.spans->count() : patchCount(c);
    const std::size_t chunks = (g.patches + kPickChunkPatches - 1) / kPickChunkPatches;
    g.chunkStart.clear();
    for (std::size_t k = 0; k < chunks; ++k) g.chunkStart.push_back(k * kPickChunkPatches);
    g.chunkStart.push_back(g.patches);
    g.chunkLo.assign(chunks, glm::dvec2(0));
    g.chunkHi.assign(chunks, glm::dvec2(0));
    g.chunkStale.assign(chunks, 1);
}

bool PointIndex::chunksFollow(const Grid& g, const Curve& c) {
    if (!g.chain || g.kind != c.kind || g.closed != c.closed || g.points != c.points.size()) return false;
    if (g.spans)  // O(1): its patch count is the spans' while the knots stay
        return g.degree == c.degree && g.knotCount == c.knots.size() && g.weightCount == c.weights.size();
    return g.patches == patchCount(c);
}

void PointIndex::patchesNear(const Grid& g, const CurvePatches& chain, glm::dvec2 lo, glm::dvec2 hi,
                             std::vector<PatchRange>& out) {
    std::vector<Point> scratch;
    for (std::size_t k = 0; k < g.chunkStale.size(); ++k) {
        const std::size_t first = g.chunkStart[k], last = g.chunkStart[k + 1];
        if (g.chunkStale[k]) {
            glm::dvec2 a(std::numeric_limits<double>::infinity()), b(-std::numeric_limits<double>::infinity());
            for (std::size_t j = first; j < last; ++j)
                for (const Point& q : chain.controls(j, scratch)) {
                    a = glm::min(a, glm::dvec2(q.x, q.y));
                    b = glm::max(b, glm::dvec2(q.x, q.y));
                }
            g.chunkLo[k] = a;
            g.chunkHi[k] = b;
            g.chunkStale[k] = 0;
        }
        if (g.chunkLo[k].x > hi.x || g.chunkHi[k].x < lo.x || g.chunkLo[k].y > hi.y || g.chunkHi[k].y < lo.y) continue;
        if (!out.empty() && out.back().last == first) out.back().last = last;
        else out.push_back({first, last});
    }
}

void PointIndex::updatePoints(Grid& g, const Curve& c, int first, int last) {
    const int n = static_cast<int>(c.points.size());
    first = std::max(first, 0);
    last = std::min(last, n - 1);
    if (first > last) return;
    if (last - first + 1 > n / 4 + 64) return build(g, c);  // most of the curve: cheaper to start again
    if (hasGradientHandles(c.kind)) {
        // Handles are pickable only on a valid curve: a point that makes it invalid (or an invalid curve that
        // might now be valid) decides it afresh.
        if (!g.handles) return build(g, c);
        for (int i = first; i <= last; ++i) {
            const auto k = static_cast<std::size_t>(i);
            if (!isPointOfDim(c.points[k], c.dim)) return build(g, c);
            if (k < c.tangents.size() && c.tangents[k] && !isPointOfDim(*c.tangents[k], c.dim)) return build(g, c);
        }
        if (!c.tangents.empty() && c.tangents.size() != c.points.size()) return build(g, c);
    }
    if (g.chain && !hasGradientHandles(c.kind))  // a point that is not finite makes the curve invalid: no chunks then
        for (int i = first; i <= last; ++i)
            if (!isPointOfDim(c.points[static_cast<std::size_t>(i)], c.dim)) return build(g, c);
    if (g.spans && (g.degree != c.degree || g.knotCount != c.knots.size() || g.weightCount != c.weights.size()))
        return build(g, c);  // knots change by a curve edit: one that came as a points edit starts again
    for (int i = first; i <= last; ++i) {
        const Point& p = c.points[static_cast<std::size_t>(i)];
        move(g, static_cast<std::uint32_t>(i), {p.x, p.y});
    }
    if (g.chain)
        for (const PatchRange& r : g.spans ? patchesTouchedBy(CurvePatches(c, g.spans), static_cast<std::size_t>(first),
                                                              static_cast<std::size_t>(last))
                                           : patchesTouchedBy(c, static_cast<std::size_t>(first), static_cast<std::size_t>(last)))
            for (std::size_t k = chunkOf(g, r.first); k < g.chunkStale.size() && g.chunkStart[k] < r.last; ++k)
                g.chunkStale[k] = 1;
    if (!g.handles) return;
    // A knot's default gradient is the central difference of its neighbours: their handles move too.
    for (int j = first - 1; j <= last + 1; ++j) {
        int k = j;
        if (c.closed) k = (j % n + n) % n;
        else if (k < 0 || k >= n) continue;
        const Point h = knotHandle(c, static_cast<std::size_t>(k));
        move(g, static_cast<std::uint32_t>(n + k), {h.x, h.y});
    }
}

void PointIndex::rebuild(std::span<const Curve> curves) {
    grids_.assign(curves.size(), Grid{});
    for (std::size_t i = 0; i < curves.size(); ++i) build(grids_[i], curves[i]);
}

void PointIndex::apply(std::span<const Curve> curves, const SceneEdit& e) {
    const int count = static_cast<int>(grids_.size());
    const int now = static_cast<int>(curves.size());
    switch (e.kind) {
        case SceneEdit::Kind::All: return rebuild(curves);
        case SceneEdit::Kind::Inserted:
            if (now != count + 1 || e.curve < 0 || e.curve > count) return rebuild(curves);
            grids_.insert(grids_.begin() + e.curve, Grid{});
            return build(grids_[static_cast<std::size_t>(e.curve)], curves[static_cast<std::size_t>(e.curve)]);
        case SceneEdit::Kind::Removed:
            if (now != count - 1 || e.curve < 0 || e.curve >= count) return rebuild(curves);
            grids_.erase(grids_.begin() + e.curve);
            return;
        case SceneEdit::Kind::Curve:
            if (now != count || e.curve < 0 || e.curve >= count) return rebuild(curves);
            return build(grids_[static_cast<std::size_t>(e.curve)], curves[static_cast<std::size_t>(e.curve)]);
        case SceneEdit::Kind::Points: {
            if (now != count || e.curve < 0 || e.curve >= count) return rebuild(curves);
            Grid& g = grids_[static_cast<std::size_t>(e.curve)];
            const Curve& c = curves[static_cast<std::size_t>(e.curve)];
            if (g.points != c.points.size() || g.kind != c.kind || g.closed != c.closed) return build(g, c);
            return updatePoints(g, c, e.first, e.last);
        }
        case SceneEdit::Kind::Spliced: {
            if (now != count || e.curve < 0 || e.curve >= count) return rebuild(curves);
            Grid& g = grids_[static_cast<std::size_t>(e.curve)];
            const Curve& c = curves[static_cast<std::size_t>(e.curve)];
            const int removed = e.last - e.first + 1;
            if (g.kind != c.kind || g.closed != c.closed || e.first < 0 || removed < 0 || e.inserted < 0 ||
                static_cast<std::int64_t>(g.points) + e.inserted - removed != static_cast<std::int64_t>(c.points.size()) ||
                e.first + removed > static_cast<int>(g.points))
                return build(g, c);
            return splice(g, c, e.first, removed, e.inserted);
        }
    }
}

std::size_t PointIndex::chunkOf(const Grid& g, std::size_t patch) {
    const auto it = std::upper_bound(g.chunkStart.begin(), g.chunkStart.end(), patch);
    return it == g.chunkStart.begin() ? 0 : static_cast<std::size_t>(it - g.chunkStart.begin()) - 1;
}

void PointIndex::spliceChunks(Grid& g, const Curve& c, std::size_t oldPatches, std::size_t first, std::size_t inserted) {
    const std::size_t patches = patchCount(c);
    // The patches that changed, in the new numbering (those of the points spliced in and of their neighbours),
    // and what they were: the patches before them are the same, those after them the old ones shifted.
    const std::size_t lo = first == 0 ? 0 : first - 1, hi = std::min(first + inserted, c.points.size() - 1);
    const std::vector<PatchRange> touched = patchesTouchedBy(c, lo, hi);
    const auto delta = static_cast<std::ptrdiff_t>(patches) - static_cast<std::ptrdiff_t>(oldPatches);
    if (touched.size() != 1 || g.chunkStart.size() < 2 ||
        static_cast<std::ptrdiff_t>(touched[0].last) - delta < static_cast<std::ptrdiff_t>(touched[0].first))
        return layChunks(g, c);  // round the seam of a closed curve: lay them again
    const std::size_t na = touched[0].first, nb = touched[0].last;
    const std::size_t ob = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(nb) - delta);
    // Old chunks starting inside the replaced range [na, ob) merge into the one before; those from ob on shift.
    // A chunk keeps its bounds when its patches are the same ones (shifted or not), else it is stale.
    std::vector<std::size_t> starts;
    std::vector<std::uint8_t> stale;
    std::vector<glm::dvec2> los, his;
    for (std::size_t k = 0; k + 1 < g.chunkStart.size(); ++k) {
        const std::size_t s = g.chunkStart[k];
        if (s > na && s < ob) continue;
        const std::size_t moved = s >= ob && s > 0 ? static_cast<std::size_t>(static_cast<std::ptrdiff_t>(s) + delta) : s;
        if (moved >= patches || (!starts.empty() && moved <= starts.back())) continue;
        starts.push_back(moved);
        stale.push_back(g.chunkStale[k]);
        los.push_back(g.chunkLo[k]);
        his.push_back(g.chunkHi[k]);
    }
    if (starts.empty() || patches == 0) return layChunks(g, c);
    starts.push_back(patches);
    g.chunkStart.assign(1, 0);
    g.chunkStale.clear();
    g.chunkLo.clear();
    g.chunkHi.clear();
    for (std::size_t k = 0; k + 1 < starts.size(); ++k) {
        std::size_t a = starts[k];
        const std::size_t b = starts[k + 1];
        const bool reached = a < nb && b > na;
        for (; b - a > 2 * kPickChunkPatches; a += kPickChunkPatches) {  // grown past twice the size: split
            g.chunkStart.push_back(a + kPickChunkPatches);
            g.chunkStale.push_back(1);
            g.chunkLo.push_back(los[k]);
            g.chunkHi.push_back(his[k]);
        }
        g.chunkStart.push_back(b);
        g.chunkStale.push_back(reached ? 1 : stale[k]);
        g.chunkLo.push_back(los[k]);
        g.chunkHi.push_back(his[k]);
    }
    g.patches = patches;
}

void PointIndex::splice(Grid& g, const Curve& c, int first, int removed, int inserted) {
    const std::size_t oldN = g.points, n = c.points.size();
    if (oldN + static_cast<std::size_t>(inserted) < static_cast<std::size_t>(removed) + 64 ||
        static_cast<std::size_t>(removed + inserted) > n / 4 + 64)
        return build(g, c);  // a short curve, or most of it: cheaper to start again
    const auto f = static_cast<std::size_t>(first), r = static_cast<std::size_t>(removed), k = static_cast<std::size_t>(inserted);
    // The curve's validity decides which entries exist (handles) and whether it has chunks: a splice of a
    // valid chain with finite points keeps it valid; anything else decides it afresh.
    for (std::size_t i = f; i < f + k; ++i) {
        if (!isPointOfDim(c.points[i], c.dim)) return build(g, c);
        if (i < c.tangents.size() && c.tangents[i] && !isPointOfDim(*c.tangents[i], c.dim)) return build(g, c);
    }
    if (hasGradientHandles(c.kind) && (!g.handles || (!c.tangents.empty() && c.tangents.size() != n) ||
                                         hermitePatchCount(static_cast<int>(n), c.closed) < 1))
        return build(g, c);
    if (c.kind == CurveKind::BezierSpline && (!g.chain || !kindFacts(c.kind).count.allows(n))) return build(g, c);
    const std::size_t oldPatches = g.patches;

    const std::size_t blocks = g.handles ? 2 : 1;
    for (std::size_t b = 0; b < blocks; ++b)
        for (std::size_t i = f; i < f + r; ++i) {
            const auto id = static_cast<std::uint32_t>(b * oldN + i);
            if (g.indexed[id]) unlink(g, id);
        }
    // Every entry id behind the splice shifts (and the handles' block starts at the new count).
    const auto delta = static_cast<std::int64_t>(k) - static_cast<std::int64_t>(r);
    const auto N = static_cast<std::uint32_t>(oldN), F = static_cast<std::uint32_t>(f);
    const auto renumber = [&](std::uint32_t id) -> std::uint32_t {
        if (id == kNone) return id;
        const bool handle = id >= N;
        const std::uint32_t i = handle ? id - N : id;
        const auto moved = static_cast<std::uint32_t>(i < F ? static_cast<std::int64_t>(i) : static_cast<std::int64_t>(i) + delta);
        return handle ? static_cast<std::uint32_t>(n) + moved : moved;
    };
    for (std::uint32_t& id : g.next) id = renumber(id);
    for (std::uint32_t& id : g.prev) id = renumber(id);
    for (Slot& s : g.slots)
        if (s.key != ~std::uint64_t(0)) s.head = renumber(s.head);
    const auto spliceArray = [&](auto& v, auto fill) {
        for (std::size_t b = blocks; b-- > 0;) {
            const auto at = v.begin() + static_cast<std::ptrdiff_t>(b * oldN + f);
            const std::size_t common = std::min(r, k);
            std::fill(at, at + static_cast<std::ptrdiff_t>(common), fill);
            if (k > r) v.insert(at + static_cast<std::ptrdiff_t>(r), k - r, fill);
            else v.erase(at + static_cast<std::ptrdiff_t>(k), at + static_cast<std::ptrdiff_t>(r));
        }
    };
    spliceArray(g.pos, glm::dvec2(0));
    spliceArray(g.next, kNone);
    spliceArray(g.prev, kNone);
    spliceArray(g.indexed, std::uint8_t(0));
    g.points = static_cast<std::uint32_t>(n);
    for (std::size_t i = f; i < f + k; ++i) move(g, static_cast<std::uint32_t>(i), {c.points[i].x, c.points[i].y});
    if (g.handles) {
        // The new knots' handles, and their neighbours' (central differences reach one knot either side).
        const auto sn = static_cast<std::int64_t>(n);
        for (std::int64_t j = static_cast<std::int64_t>(f) - 1; j <= static_cast<std::int64_t>(f + k); ++j) {
            std::int64_t q = j;
            if (c.closed) q = (j % sn + sn) % sn;
            else if (q < 0 || q >= sn) continue;
            const Point h = knotHandle(c, static_cast<std::size_t>(q));
            move(g, static_cast<std::uint32_t>(n + static_cast<std::size_t>(q)), {h.x, h.y});
        }
    }
    if (hasKnotVector(c.kind)) layChunks(g, c);  // its knots changed with its points: new spans
    else if (g.chain) spliceChunks(g, c, oldPatches, f, k);
}

std::size_t PointIndex::memoryBytes() const {
    std::size_t bytes = grids_.capacity() * sizeof(Grid);
    for (const Grid& g : grids_)
        bytes += g.pos.capacity() * sizeof(glm::dvec2) + (g.next.capacity() + g.prev.capacity()) * 4 +
                 g.indexed.capacity() + g.slots.capacity() * sizeof(Slot);
    return bytes;
}

// ---------------------------------------------------------------------------------------------------------
// Picking

void PointIndex::pickIn(std::span<const Curve> curves, int ci, const ViewTransform& view, glm::dvec2 pixel,
                        const PickOptions& o, Best& best) const {
    const Curve& c = curves[static_cast<std::size_t>(ci)];
    const Grid& g = grids_[static_cast<std::size_t>(ci)];
    const double r2 = o.radiusPx * o.radiusPx;
    const std::int64_t n = static_cast<std::int64_t>(c.points.size());
    auto consider = [&](glm::dvec2 p, std::int64_t rank, const PointRef& ref) {
        const glm::dvec2 d = view.worldToPixel(p) - pixel;
        const double d2 = glm::dot(d, d);
        if (d2 <= r2) best.offer(d2, ci, rank, ref);
    };
    if (g.points != c.points.size() || g.kind != c.kind || g.closed != c.closed) {
        // Not what the index saw: pickPoint's scan of this curve.
        if (o.handles && hasGradientHandles(c.kind) && !curveProblem(c)) {
            for (std::int64_t i = 0; i < n; ++i) {
                const Point h = knotHandle(c, static_cast<std::size_t>(i));
                consider({h.x, h.y}, i, PointRef{ci, static_cast<int>(i), true});
            }
        }
        if (o.points)
            for (std::int64_t i = 0; i < n; ++i)
                consider({c.points[static_cast<std::size_t>(i)].x, c.points[static_cast<std::size_t>(i)].y}, n + i,
                         PointRef{ci, static_cast<int>(i), false});
        return;
    }
    if (g.lo.x > g.hi.x || std::isnan(o.radiusPx)) return;
    // The world box under the radius, widened far beyond rounding so that the exact pixel test decides.
    const glm::dvec2 w = view.pixelToWorld(pixel);
    const double rw = std::abs(o.radiusPx) / view.scale;
    const double pixelScale = 1 + std::abs(pixel.x) + std::abs(pixel.y) + view.size.x + view.size.y;
    const double margin = rw * 1e-6 + 1e-9 * pixelScale / view.scale + 1e-12 * (std::abs(w.x) + std::abs(w.y));
    const glm::dvec2 lo = glm::max(w - (rw + margin), g.lo), hi = glm::min(w + (rw + margin), g.hi);
    if (!(lo.x <= hi.x && lo.y <= hi.y)) return;
    const std::int64_t x0 = cellCoord(lo.x, g.inverseCell), x1 = cellCoord(hi.x, g.inverseCell);
    const std::int64_t y0 = cellCoord(lo.y, g.inverseCell), y1 = cellCoord(hi.y, g.inverseCell);
    auto visit = [&](std::uint32_t head) {
        for (std::uint32_t id = head; id != kNone; id = g.next[id]) {
            if (id < g.points) {
                if (o.points) consider(g.pos[id], n + id, PointRef{ci, static_cast<int>(id), false});
            } else if (o.handles) {
                const std::uint32_t k = id - g.points;
                consider(g.pos[id], k, PointRef{ci, static_cast<int>(k), true});
            }
        }
    };
    const double cells = (static_cast<double>(x1 - x0) + 1) * (static_cast<double>(y1 - y0) + 1);
    if (cells > static_cast<double>(g.usedSlots)) {
        // Zoomed far out: fewer occupied cells than cells under the radius.
        const std::int64_t bias = std::int64_t(1) << 31;
        for (const Slot& s : g.slots) {
            if (s.key == ~std::uint64_t(0) || s.head == kNone) continue;
            const std::int64_t cx = static_cast<std::int64_t>(s.key >> 32) - bias;
            const std::int64_t cy = static_cast<std::int64_t>(s.key & 0xFFFFFFFFu) - bias;
            if (cx >= x0 && cx <= x1 && cy >= y0 && cy <= y1) visit(s.head);
        }
        return;
    }
    for (std::int64_t cx = x0; cx <= x1; ++cx)
        for (std::int64_t cy = y0; cy <= y1; ++cy) {
            const std::uint64_t key = (static_cast<std::uint64_t>(cx + (std::int64_t(1) << 31)) << 32) |
                                      static_cast<std::uint64_t>(cy + (std::int64_t(1) << 31));
            if (const Slot* s = findSlot(g, key)) visit(s->head);
        }
}

std::optional<PointRef> PointIndex::pick(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 pixel,
                                         const PickOptions& options) const {
    if (grids_.size() != curves.size()) return pickPoint(curves, view, pixel, options);
    const int n = static_cast<int>(curves.size());
    const int preferred = options.preferredCurve;
    if (preferred >= 0 && preferred < n && !curves[static_cast<std::size_t>(preferred)].hidden) {
        Best b;
        pickIn(curves, preferred, view, pixel, options, b);
        if (b.ref) return b.ref;
    }
    Best best;
    for (int i = 0; i < n; ++i)
        if (!curves[static_cast<std::size_t>(i)].hidden) pickIn(curves, i, view, pixel, options, best);
    return best.ref;
}

std::optional<CurveHit> PointIndex::pickCurve(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 pixel,
                                              double radiusPx, int preferredCurve) const {
    if (grids_.size() != curves.size()) return splinelab::pickCurve(curves, view, pixel, radiusPx, preferredCurve);
    // The pick square of pickCurve's search, in world units: no patch outside it can be within radiusPx + 1 px.
    const double reach = view.pixelsToWorld(radiusPx + 1.0);
    const glm::dvec2 at = view.pixelToWorld(pixel);
    const glm::dvec2 lo = at - glm::dvec2(reach), hi = at + glm::dvec2(reach);
    std::vector<PatchRange> near;
    auto search = [&](int i) -> std::optional<CurveHit> {
        const Curve& c = curves[static_cast<std::size_t>(i)];
        if (c.hidden) return std::nullopt;
        const Grid& g = grids_[static_cast<std::size_t>(i)];
        if (!chunksFollow(g, c)) return nearestOnCurve(c, i, view, pixel, radiusPx);
        const CurvePatches patches(c, g.spans);
        near.clear();
        patchesNear(g, patches, lo, hi, near);
        if (near.empty()) return std::nullopt;
        return nearestOnCurve(patches, i, view, pixel, radiusPx, std::span<const PatchRange>(near));
    };
    const int n = static_cast<int>(curves.size());
    if (preferredCurve >= 0 && preferredCurve < n)
        if (auto hit = search(preferredCurve)) return hit;
    std::optional<CurveHit> best;
    for (int i = 0; i < n; ++i)
        if (auto hit = search(i))
            if (!best || hit->distancePx <= best->distancePx) best = hit;
    return best;
}

}  // namespace splinelab
