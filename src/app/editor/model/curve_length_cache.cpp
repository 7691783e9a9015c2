// The readout's arc-length table, per version of the curve under the cursor (see the header).
#include "editor/model/curve_length_cache.hpp"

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
    if (table_ && index_ == index && !moved_.empty() && !refresh(c)) table_.reset();
    moved_.clear();
    movedCount_ = 0;
    if (!table_ || index_ != index || !sameShapeOfData(table_->curve, c)) {
        table_ = std::make_shared<Table>(c);
        index_ = index;
        ++builds_;
    }
    return *table_;
}

bool CurveLengthCache::refresh(const Curve& c) {
    Table& t = *table_;
    if (table_.use_count() != 1 || !hasLocalPatches(c) || !sameShapeOfData(t.curve, c)) return false;
    // Overlapping supports of neighbouring points: each piece once. A support's ends are joints; pieceHolding gives
    // the piece that ends at one, an extra piece integrated.
    std::vector<std::pair<size_t, size_t>> ranges;
    for (const auto& [first, last] : moved_) {
        if (first < 0 || last >= static_cast<int>(c.points.size())) return false;
        std::copy(c.points.begin() + first, c.points.begin() + last + 1, t.curve.points.begin() + first);
        if (!c.tangents.empty())
            std::copy(c.tangents.begin() + first, c.tangents.begin() + last + 1, t.curve.tangents.begin() + first);
        if (!c.weights.empty())
            std::copy(c.weights.begin() + first, c.weights.begin() + last + 1, t.curve.weights.begin() + first);
    }
    for (const auto& [first, last] : moved_)
        for (int i = first; i <= last; ++i)
            for (const Domain& d : curvePointSupport(t.curve, static_cast<size_t>(i)))
                ranges.emplace_back(pieceHolding(t.pieces, d.t0), pieceHolding(t.pieces, d.t1) + 1);
    std::sort(ranges.begin(), ranges.end());
    std::vector<std::pair<size_t, size_t>> merged;
    for (const auto& r : ranges)
        if (!merged.empty() && r.first <= merged.back().second) merged.back().second = std::max(merged.back().second, r.second);
        else merged.push_back(r);
    t.length.refreshPieces(merged);
    return true;
}

void CurveLengthCache::apply(const SceneEdit& e) {
    if (!table_) return;
    switch (e.kind) {
        case SceneEdit::Kind::Points:
            if (e.curve != index_) return;
            if (!moved_.empty() && e.first <= moved_.back().second + 1 && e.last >= moved_.back().first - 1) {
                movedCount_ -= moved_.back().second - moved_.back().first + 1;
                moved_.back() = {std::min(e.first, moved_.back().first), std::max(e.last, moved_.back().second)};
            } else {
                moved_.emplace_back(e.first, e.last);
            }
            movedCount_ += moved_.back().second - moved_.back().first + 1;
            if (movedCount_ > kMaxRefreshedPoints) clear();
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
