// The readout's arc-length table, per version of the curve under the cursor (see the header).
#include "editor/curve_length_cache.hpp"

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
        table_ = std::make_shared<const Table>(c);
        index_ = index;
        ++builds_;
    }
    return *table_;
}

void CurveLengthCache::apply(const SceneEdit& e) {
    if (!table_) return;
    switch (e.kind) {
        case SceneEdit::Kind::Points:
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
