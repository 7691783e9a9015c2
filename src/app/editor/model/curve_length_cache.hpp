// The arc-length table of the curve the cursor readout measured last, kept until an edit reaches that curve: a
// hover frame then costs the pick and one piece's integral, and the whole curve is integrated once per version of
// it, not once per frame (10^5 hermite knots: tens of ms).
#pragma once

#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "curves/arc_length.hpp"
#include "curves/curve.hpp"
#include "curves/pieced_curve.hpp"
#include "scene/scene_edits.hpp"

namespace splinelab {

class CurveLengthCache {
public:
    struct Table {
        Curve curve;     // the version measured: the pieces refer to this copy, never to the document
        PiecedCurve pieces;
        ArcLength length;
        explicit Table(const Curve& c);
        Table(const Table&) = delete;
        Table& operator=(const Table&) = delete;
    };
    // The table of curves[index] (a valid index): the kept one when no edit reached that curve since it was made,
    // else made afresh (O(the curve)). Points moved since (apply) in a curve of local patches (hasLocalPatches; a
    // drag step), at most kMaxRefreshedPoints of them, are copied into the table's curve here and the pieces that
    // depend on them (curvePointSupport) integrated again: O(points moved) integrals plus O(pieces) additions.
    // Edits the cache was not told of are caught when they change the curve's kind, flags or counts; a moved point
    // it was not told of is not (the editor tells it every edit).
    const Table& of(std::span<const Curve> curves, int index);
    // Follows one edit already made to the document (SceneEdits' contract), in O(1): points moved in the kept curve
    // are noted for the next `of`; any other edit of the kept curve, or more moved points than kMaxRefreshedPoints,
    // forgets the table; an edit of another curve keeps it, one that renumbers the curves moves it.
    void apply(const SceneEdit& e);
    void clear() {
        table_.reset();
        index_ = -1;
        moved_.clear();
        movedCount_ = 0;
    }
    int curve() const { return table_ ? index_ : -1; }  // the curve whose table is kept, -1: none
    int builds() const { return builds_; }              // tables made so far (for tests and benchmarks)
    // Refresh a few points at most in place, else make the table afresh when it is next asked for.
    static constexpr int kMaxRefreshedPoints = 64;

private:
    bool refresh(const Curve& c);  // the moved points into the table, false when it cannot be refreshed
    std::vector<std::pair<int, int>> moved_;  // point ranges [first, last] moved since the table was made or refreshed
    int movedCount_ = 0;
    // Shared by copies of the editor state; changed in place only while this cache is its one owner.
    std::shared_ptr<Table> table_;
    int index_ = -1;
    int builds_ = 0;
};

}  // namespace splinelab
