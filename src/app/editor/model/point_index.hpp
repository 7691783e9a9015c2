// A spatial index of every pickable point (knots, control points, Hermite gradient handles), so that picking
// among 1,000,000 points takes microseconds: per curve, a uniform grid whose cells are hashed, updated point by
// point as a drag moves them and rebuilt per curve when a curve is replaced. pickPoint's scan stays the reference.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "editor/model/picking.hpp"
#include "scene/scene_edits.hpp"

namespace splinelab {

class PointIndex {
public:
    void rebuild(std::span<const Curve> curves);                        // indexes every curve afresh
    // Follows one edit already made to curves (SceneEdits' contract); a Points edit costs O(points moved), a
    // Spliced one O(points changed) plus one move of the per-entry arrays behind the splice.
    void apply(std::span<const Curve> curves, const SceneEdit& edit);

    // The answer of pickPoint(curves, view, pixel, options) for the curves this index follows: the nearest
    // pickable point of a visible curve within the radius, the preferred curve's first, ties to the later
    // curve and a knot over its own handle. A curve whose point count or kind no longer matches the index
    // (an edit that was not applied) is scanned instead of looked up, so a stale index is slow, not wrong
    // about which points exist.
    std::optional<PointRef> pick(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 pixel,
                                 const PickOptions& options) const;

    // The answer of pickCurve(curves, view, pixel, radiusPx, preferredCurve). A long curve of local patches
    // (hasLocalPatches: hermite, bezier-spline, catmull-rom, every bspline and NURBS) is searched only in the chunks
    // of kPickChunkPatches patches whose control points' bounds reach the pick square (a patch lies in the hull of
    // its control points), so that a click costs about the same at 10^3 and 10^6 points. Chunk bounds follow edits
    // lazily: an edit marks the chunks it reaches, a pick refreshes those.
    std::optional<CurveHit> pickCurve(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 pixel,
                                      double radiusPx, int preferredCurve = -1) const;
    static constexpr std::size_t kPickChunkPatches = 256;

    std::size_t curveCount() const { return grids_.size(); }
    std::size_t memoryBytes() const;  // what the index holds, for the benchmarks

private:
    static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
    struct Slot {
        std::uint64_t key = ~std::uint64_t(0);  // the empty slot
        std::uint32_t head = kNone;            // first entry of the cell's list
    };
    // One curve: entries 0..n-1 are its points, n..2n-1 its handles (Hermite curves that are valid).
    struct Grid {
        CurveKind kind = CurveKind::Bezier;
        bool closed = false;
        std::uint32_t points = 0;
        bool handles = false;
        double inverseCell = 1;           // cells per world unit
        glm::dvec2 lo{0, 0}, hi{-1, -1};  // contains every indexed entry (grows with moves; empty when lo > hi)
        std::vector<glm::dvec2> pos;      // world positions (x, y)
        std::vector<std::uint32_t> next, prev;  // doubly linked lists per cell; prev kNone: the head
        std::vector<std::uint8_t> indexed;      // 0: not in any cell (a coordinate not finite)
        std::vector<Slot> slots;          // open addressing, power-of-two size
        std::size_t usedSlots = 0;
        // A valid curve of local patches: its patches in chunks, each with the bounds of its control points
        // (computed when a pick first needs them after an edit reached the chunk).
        bool chain = false;
        std::size_t patches = 0;
        // A bspline's knot spans, made when the chunks are laid, for the degree, knots and weights it had then.
        std::shared_ptr<const BSplineSpans> spans;
        int degree = 0;
        std::size_t knotCount = 0, weightCount = 0;
        // Chunk k holds patches [chunkStart[k], chunkStart[k + 1]): about kPickChunkPatches each, fewer or more
        // (up to twice) where splices shifted them.
        std::vector<std::size_t> chunkStart;
        mutable std::vector<glm::dvec2> chunkLo, chunkHi;
        mutable std::vector<std::uint8_t> chunkStale;
    };
    static void build(Grid& g, const Curve& c);
    static void updatePoints(Grid& g, const Curve& c, int first, int last);
    static void layChunks(Grid& g, const Curve& c);
    // Points [first, first + removed) of the indexed curve replaced by `inserted` (c is the curve after): the
    // entries behind shift, in one pass over the per-entry arrays, and only the chunks the splice reaches go stale.
    static void splice(Grid& g, const Curve& c, int first, int removed, int inserted);
    static void spliceChunks(Grid& g, const Curve& c, std::size_t oldPatches, std::size_t first, std::size_t inserted);
    static std::size_t chunkOf(const Grid& g, std::size_t patch);
    // True when curve c is searched by chunks: g has them and was made for c's kind, point count and knots.
    static bool chunksFollow(const Grid& g, const Curve& c);
    // The patches of chunks whose bounds reach the world box (chunksFollow(g, patches.curve())).
    static void patchesNear(const Grid& g, const CurvePatches& patches, glm::dvec2 lo, glm::dvec2 hi,
                            std::vector<PatchRange>& out);
    static std::uint64_t cellKey(const Grid& g, glm::dvec2 p);
    static std::int64_t cellCoord(double v, double inverseCell);
    static void link(Grid& g, std::uint32_t id);
    static void unlink(Grid& g, std::uint32_t id);
    static void move(Grid& g, std::uint32_t id, glm::dvec2 p);
    static Slot* findSlot(Grid& g, std::uint64_t key, bool create);
    static const Slot* findSlot(const Grid& g, std::uint64_t key);
    static void rehash(Grid& g, std::size_t capacity);

    struct Best;
    void pickIn(std::span<const Curve> curves, int ci, const ViewTransform& view, glm::dvec2 pixel,
                const PickOptions& options, Best& best) const;

    std::vector<Grid> grids_;
};

}  // namespace splinelab
