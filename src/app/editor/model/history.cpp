// Undo history: recorded changes applied forwards and backwards, trimmed to the step and byte limits.
#include "editor/model/history.hpp"

#include <cassert>
#include <utility>

namespace splinelab {

void applyChange(Document& doc, const DocumentChange& change, bool forward) {
    if (const auto* p = std::get_if<PointEdit>(&change)) {
        assert(p->ref.curve >= 0 && p->ref.curve < static_cast<int>(doc.curves.size()));
        Curve& c = doc.curves[static_cast<size_t>(p->ref.curve)];
        const Point& value = forward ? p->after : p->before;
        if (p->ref.handle) {
            assert(static_cast<size_t>(p->ref.index) < c.tangents.size());
            c.tangents[static_cast<size_t>(p->ref.index)] = value;
        } else {
            assert(static_cast<size_t>(p->ref.index) < c.points.size());
            c.points[static_cast<size_t>(p->ref.index)] = value;
        }
        return;
    }
    if (const auto* sp = std::get_if<SpliceEdit>(&change)) {
        assert(sp->curve >= 0 && sp->curve < static_cast<int>(doc.curves.size()));
        applySplice(doc.curves[static_cast<size_t>(sp->curve)], sp->splice, forward);
        return;
    }
    const auto& e = std::get<CurveEdit>(change);
    const std::optional<Curve>& from = forward ? e.before : e.after;
    const std::optional<Curve>& to = forward ? e.after : e.before;
    const auto at = doc.curves.begin() + e.index;
    if (from && to) {
        doc.curves[static_cast<size_t>(e.index)] = *to;
    } else if (to) {
        assert(e.index >= 0 && e.index <= static_cast<int>(doc.curves.size()));
        doc.curves.insert(at, *to);
    } else if (from) {
        assert(e.index >= 0 && e.index < static_cast<int>(doc.curves.size()));
        doc.curves.erase(at);
    }
}

namespace {
std::size_t curveBytes(const Curve& c) {
    return sizeof(Curve) + c.name.capacity() + c.points.capacity() * sizeof(Point) +
           c.tangents.capacity() * sizeof(std::optional<Point>);
}
template <class T>
std::size_t runBytes(const SpliceRun<T>& r) {
    return (r.removed.capacity() + r.inserted.capacity()) * sizeof(T);
}
}  // namespace

std::size_t changeBytes(const DocumentChange& change) {
    std::size_t n = sizeof(DocumentChange);
    if (const auto* e = std::get_if<CurveEdit>(&change)) {
        if (e->before) n += curveBytes(*e->before);
        if (e->after) n += curveBytes(*e->after);
    }
    if (const auto* sp = std::get_if<SpliceEdit>(&change)) {
        const PointSplice& s = sp->splice;
        n += runBytes(s.points) + runBytes(s.tangents) + runBytes(s.weights) + runBytes(s.knots) + runBytes(s.jointModes);
    }
    return n;
}

std::uint64_t History::record(std::string label, std::vector<DocumentChange> changes) {
    if (changes.empty()) return currentId();
    for (const HistoryStep& s : redo_) bytes_ -= s.bytes;
    redo_.clear();
    HistoryStep step;
    step.label = std::move(label);
    step.changes = std::move(changes);
    step.id = nextId_++;
    step.bytes = sizeof(HistoryStep) + step.label.capacity();
    for (const DocumentChange& c : step.changes) step.bytes += changeBytes(c);
    bytes_ += step.bytes;
    undo_.push_back(std::move(step));
    trim();
    return currentId();
}

void History::trim() {
    while (undo_.size() > limits_.maxSteps || (bytes_ > limits_.maxBytes && undo_.size() > 1)) {
        bytes_ -= undo_.front().bytes;
        baseId_ = undo_.front().id;
        undo_.pop_front();
    }
    // A redo stack alone can exceed the byte limit only through a single huge step, which we keep.
}

const HistoryStep* History::undo(Document& doc) {
    if (undo_.empty()) return nullptr;
    HistoryStep step = std::move(undo_.back());
    undo_.pop_back();
    for (auto it = step.changes.rbegin(); it != step.changes.rend(); ++it) applyChange(doc, *it, false);
    redo_.push_back(std::move(step));
    return &redo_.back();
}

const HistoryStep* History::redo(Document& doc) {
    if (redo_.empty()) return nullptr;
    HistoryStep step = std::move(redo_.back());
    redo_.pop_back();
    for (const DocumentChange& c : step.changes) applyChange(doc, c, true);
    undo_.push_back(std::move(step));
    return &undo_.back();
}

void History::clear() {
    undo_.clear();
    redo_.clear();
    bytes_ = 0;
    baseId_ = nextId_++;
}

}  // namespace splinelab
