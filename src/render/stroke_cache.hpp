// The curves' strokes in pixel space, cut into chunks of patches and kept between frames: a drag re-flattens
// only the patches a moved point changes, a frame flattens only the chunks in view, and the chunks' bounds
// let the scene cull markers. No GL (NanoVG's split): the renderer uploads what changed, chunk by chunk.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "curves/curve.hpp"
#include "curves/patches.hpp"
#include "scene/scene_edits.hpp"
#include "render/scene_geometry.hpp"
#include "render/view_transform.hpp"

namespace splinelab {

inline constexpr int kPatchesPerChunk = 256;
inline constexpr double kCullMarginPx = 64;  // wider than any stroke or marker: beyond it nothing shows

// A run of patches of one curve (a hermite or bezier-spline), or the whole of a curve of another kind. Chunks hold
// kPatchesPerChunk patches when cut, fewer or up to twice as many where splices have since added or removed some.
struct StrokeChunk {
    int firstPatch = 0, patchCount = 0;
    int firstPoint = 0, pointCount = 0;  // the points it draws markers for (each point belongs to one chunk)
    glm::dvec2 lo{0, 0}, hi{-1, -1};     // world bounds of its control points and gradient lines (empty: lo > hi)
    bool inView = false;                 // its bounds reach the image (with kCullMarginPx): set by update
    bool built = false;                  // segments are its flattening at the cache's view and tolerance
    std::vector<StrokeSegment> segments; // pixels, patch after patch
    std::vector<std::uint32_t> patchEnd; // patch firstPatch + k's segments end at patchEnd[k]
    std::vector<int> stale;              // patches to flatten again (built chunks only)
    bool boundsStale = false;
    // Segments [dirtyFrom, dirtyTo) changed since the backend last took them.
    std::size_t dirtyFrom = 0, dirtyTo = 0;
    // Where the backend keeps the segments: a range [slotOffset, slotOffset + slotCapacity) of the curve's
    // buffer, of which slotCount are the chunk's and the rest draws nothing.
    std::size_t slotOffset = 0, slotCapacity = 0, slotCount = 0;
};

struct CurveStrokes {
    bool valid = false;      // curveProblem was empty at the last check (invalid curves draw nothing)
    bool piecewise = false;  // chunks of patches; otherwise one chunk, flattened whole (kinds with few points)
    CurveKind kind = CurveKind::Bezier;
    bool closed = false;
    std::size_t points = 0;
    int patches = 0;
    std::vector<StrokeChunk> chunks;
    bool relayout = true;        // the backend must lay its slots out again (chunks cut afresh)
    std::uint32_t backendHandle = 0;  // the backend's buffer for this curve (0: none yet); see takeReleased
    std::optional<Curve> copy;   // without edits: the curve as last seen, to compare with
    bool seen = false;           // built from a curve at least once
    bool scanAll = true;         // the next build looks at every chunk (new view, new curve, shown or hidden)
    bool wasHidden = false;
    std::vector<int> touched;    // otherwise only these chunks (an edit reached them)
    bool needsReset = false;     // while edits are applied
    std::vector<std::pair<int, int>> pending;
    std::optional<SceneEdit> splice;  // a Spliced edit to apply (one per update, else the curve is reset)
    // A natural cubic: a moved knot moves every patch a little (decaying about 0.268 a knot away). Its derivatives
    // are kept: a point edit updates those of the window around the moved knots (updateNaturalCubicDerivatives),
    // every other edit solves them whole (reset), and its patches are made from them, so beyond the window
    // (patchesTouchedBy) no patch moves at all. The window's patches are compared with `drawn`, each patch's
    // control points when it was last flattened (an unbuilt chunk's: when its bounds were taken), and flattened
    // again only when one moved by more than the tolerance.
    std::vector<Point> derivatives;
    std::vector<std::pair<int, int>> movedKnots;  // the runs of knots this update's point edits moved
    std::vector<std::array<Point, 4>> drawn;
    // A bspline: its knot spans, made at its reset for the degree, knots and weights it had then (a drag step
    // reuses them: O(p + 1) spans a step, not a scan of its knots).
    std::shared_ptr<const BSplineSpans> spans;
    int degree = 0;
    std::size_t knotCount = 0, weightCount = 0;
};

struct StrokeCacheStats {
    int curvesRebuilt = 0;     // curves with any chunk or patch flattened in the last update
    int chunksBuilt = 0;       // chunks flattened whole
    int patchesFlattened = 0;  // patches flattened, whole chunks included
};

class StrokeCache {
public:
    // Brings the cache to curves at this view and tolerance and flattens what is in view. edits: exactly what
    // changed since the last update (SceneEdits' contract), and no copies are kept; nullptr: every curve is
    // compared with a copy of it kept from the last update (for callers that do not follow edits).
    void update(std::span<const Curve> curves, const ViewTransform& view, double tolPx, const SceneEdits* edits);
    void clear();  // forgets everything
    // false: update flattens nothing and keeps no segments (chunks' bounds and inView only); whoever draws
    // flattens the chunks in view with flattenChunk as it goes (a one-off render). true (the default): they
    // are kept and only what changes is flattened again.
    void setKeepSegments(bool keep);
    bool keepsSegments() const { return keep_; }
    // Appends the flattening of chunk `chunk` of curve i (c, as of the last update) at the cache's view and
    // tolerance: the segments a kept chunk would hold. Returns the patches flattened.
    int flattenChunk(int i, int chunk, const Curve& c, std::vector<StrokeSegment>& out);
    // Backend handles of curves the cache dropped (removed curves, a new document): the backend frees them.
    std::vector<std::uint32_t> takeReleased();

    std::size_t size() const { return curves_.size(); }
    const ViewTransform& view() const { return view_; }
    const CurveStrokes& curve(int i) const { return curves_[static_cast<std::size_t>(i)]; }
    CurveStrokes& curve(int i) { return curves_[static_cast<std::size_t>(i)]; }  // for the backend's slots
    const StrokeCacheStats& lastStats() const { return stats_; }
    std::size_t memoryBytes() const;


private:
    void reset(CurveStrokes& cs, const Curve& c);
    void release(CurveStrokes& cs);
    void markPoints(CurveStrokes& cs, const Curve& c, int first, int last);
    // Points [first, first + removed) replaced by `inserted` (c is the curve after): the chunk holding the splice
    // loses the patches it replaced and gains the new ones, stale (flattened at the next build if in view); the
    // chunks behind shift; nothing else is flattened again.
    void splicePoints(CurveStrokes& cs, const Curve& c, int first, int removed, int inserted);
    static std::size_t chunkOfPatch(const CurveStrokes& cs, int patch);
    void applyEdits(std::span<const Curve> curves, const SceneEdits& edits);
    void compareWithCopies(std::span<const Curve> curves);
    void build(CurveStrokes& cs, const Curve& c, bool hidden);
    void flattenPatch(PatchFlattener& flattener, int patch, std::vector<StrokeSegment>& out);
    PatchFlattening flattening() const { return {tolPx_, map_, clip_}; }  // in pixels, clipped to the image
    int flattenChunkInto(const StrokeChunk& k, const Curve& c, CurveStrokes& cs, std::vector<StrokeSegment>& out,
                         std::vector<std::uint32_t>* patchEnd);
    void rebuildChunk(StrokeChunk& k, const Curve& c, CurveStrokes& cs);
    void refreshStale(StrokeChunk& k, const Curve& c, CurveStrokes& cs);
    void computeBounds(CurveStrokes& cs, StrokeChunk& k, const Curve& c);
    // A natural cubic's moved knots (cs.movedKnots): its derivatives updated, and the window's patches that moved
    // by more than the tolerance marked (see CurveStrokes::drawn).
    void markMovedPatches(CurveStrokes& cs, const Curve& c);
    // The curve's patches, made once per update (a natural cubic's from cs.derivatives); c must not change
    // meanwhile.
    const CurvePatches& patchesOf(const CurveStrokes& cs, const Curve& c);
    void noteDrawn(CurveStrokes& cs, const CurvePatches& patches, int patch);

    std::vector<CurveStrokes> curves_;
    ViewTransform view_;
    double tolPx_ = -1;
    bool keep_ = true;
    AxisMap map_;
    Box2 clip_;
    StrokeCacheStats stats_;
    std::vector<StrokeSegment> scratch_;
    std::vector<std::uint32_t> released_;
    std::uint64_t generation_ = 0;  // one per update: patches_ is for patchesCurve_ in this one
    std::uint64_t patchesGeneration_ = ~std::uint64_t(0);
    const Curve* patchesCurve_ = nullptr;
    const std::vector<Point>* patchesDerivatives_ = nullptr;
    std::optional<CurvePatches> patches_;
    std::vector<Point> controlScratch_;
};

// True when the world box [lo, hi] reaches the image (widened by marginPx) under view.
bool boundsInView(glm::dvec2 lo, glm::dvec2 hi, const ViewTransform& view, double marginPx);

}  // namespace splinelab
