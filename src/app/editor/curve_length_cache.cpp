// The readout's arc-length table, per version of the curve under the cursor (see the header).
#include "editor/curve_length_cache.hpp"

#include <algorithm>

#include "curves/patches.hpp"

namespace splinelab {

namespace {

// What a curve's edits change that the cache can see in O(1): a mismatch means an edit it was not told of.
bool sameShapeOfData(const Curve& a, const Curve& b) {
    return a.kind == b.kind && a.dim == b.dim && a.closed == b.closed && a.degree == b.degree && a.alpha == b.alpha &&
           a.points.size() == b.points.size() && a.tangents.size() == b.tangents.size() &&
           a.knots.size() == b.knots.size() && a.weights.size() == b.weights.size() &&
           a.endTangents == b.endTangents;
}

}  // namespace

CurveLengthCache::Table::Table(const Curve& c) : curve(c), pieces(piecedCurve(curve)), length(pieces) {}

const CurveLengthCache::Table& CurveLengthCache::of(std::span<const Curve> curves, int index) {
    const Curve& c = curves[static_cast<size_t>(index)];
    if (!table_ || index_ != index || !sameShapeOfData(table_->curve, c)) {
        table_ = std::make_shared<Table>(c);
        index_ = index;
        ++builds_;
    }
    return *table_;
}

bool CurveLengthCache::refresh(const Curve& c, int first, int last) {
    Table& t = *table_;
    if (table_.use_count() != 1 || !hasLocalPatches(c) || !sameShapeOfData(t.curve, c) || first < 0 ||
        last >= static_cast<int>(c.points.size()) || last - first + 1 > kMaxRefreshedPoints)
        return false;
    const auto from = static_cast<size_t>(first), to = static_cast<size_t>(last) + 1;
    std::copy(c.points.begin() + first, c.points.begin() + last + 1, t.curve.points.begin() + first);
    if (!c.tangents.empty()) std::copy(c.tangents.begin() + first, c.tangents.begin() + last + 1, t.curve.tangents.begin() + first);
    if (!c.weights.empty()) std::copy(c.weights.begin() + first, c.weights.begin() + last + 1, t.curve.weights.begin() + first);
    // The pieces are the patches, read from the copy as asked: only their lengths need integrating again. A
    // support's ends are joints; pieceHolding gives the piece that ends at one, an extra piece integrated.
    std::vector<std::pair<size_t, size_t>> ranges;
    for (size_t i = from; i < to; ++i)
        for (const Domain& d : curvePointSupport(t.curve, i))
            ranges.emplace_back(pieceHolding(t.pieces, d.t0), pieceHolding(t.pieces, d.t1) + 1);
    // Overlapping supports of neighbouring points: each piece once.
    std::sort(ranges.begin(), ranges.end());
    std::vector<std::pair<size_t, size_t>> merged;
    for (const auto& r : ranges)
        if (!merged.empty() && r.first <= merged.back().second) merged.back().second = std::max(merged.back().second, r.second);
        else merged.push_back(r);
    t.length.refreshPieces(merged);
    return true;
}

void CurveLengthCache::apply(std::span<const Curve> curves, const SceneEdit& e) {
    if (!table_) return;
    switch (e.kind) {
        case SceneEdit::Kind::Points:
            if (e.curve == index_ && (e.curve >= static_cast<int>(curves.size()) ||
                                      !refresh(curves[static_cast<size_t>(e.curve)], e.first, e.last)))
                clear();
            return;
        case SceneEdit::Kind::Spliced:
        case SceneEdit::Kind::Curve:
            if (e.curve == index_) clear();
            return;
        case SceneEdit::Kind::Inserted:
            if (e.curve <= index_) ++index_;
            return;
        case SceneEdit::Kind::Removed:
            if (e.curve == index_) clear();
            else if (e.curve < index_) --index_;
            return;
        case SceneEdit::Kind::All: clear(); return;
    }
}

}  // namespace splinelab
