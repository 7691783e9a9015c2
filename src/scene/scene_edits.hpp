// What changed in a document's curves since a cache last saw them: the editor records each edit here, so the
// renderer's per-patch strokes and the editor's pick index follow edits instead of comparing whole documents
// every frame (a drag step in a curve of 100,000 knots then costs what it costs in one of 1,000).
#pragma once

#include <cstddef>
#include <vector>

namespace splinelab {

struct SceneEdit {
    enum class Kind {
        Points,    // curve's points[first..last] moved, or (Hermite) their gradients changed; counts unchanged
        Spliced,   // curve's points[first..last] (old numbering; none when last < first) replaced by `inserted`
                   // points, with their per-point data; the later points shift by inserted - (last - first + 1)
        Curve,     // curve replaced (its kind, count, tangents or flags may differ)
        Inserted,  // a curve inserted at index curve (the later ones shift up)
        Removed,   // the curve at index curve removed (the later ones shift down)
        All,       // anything: a new document, or too many edits to replay
    };
    Kind kind = Kind::All;
    int curve = -1;
    int first = 0, last = -1;  // Points and Spliced only, inclusive
    int inserted = 0;          // Spliced only
};

// The edits in the order they were made; consumers apply them in that order to the state they last saw.
class SceneEdits {
public:
    static constexpr std::size_t kMaxEntries = 4096;  // beyond it one All: rebuilding beats replaying

    void points(int curve, int first, int last) {
        if (!entries_.empty()) {  // a drag moves the same points every frame: one entry, not one per frame
            SceneEdit& e = entries_.back();
            if (e.kind == SceneEdit::Kind::Points && e.curve == curve && first <= e.last + 1 && last >= e.first - 1) {
                e.first = first < e.first ? first : e.first;
                e.last = last > e.last ? last : e.last;
                return;
            }
        }
        push({SceneEdit::Kind::Points, curve, first, last, 0});
    }
    void curve(int curve) { push({SceneEdit::Kind::Curve, curve, 0, -1, 0}); }
    void spliced(int curve, int first, int removed, int inserted) {
        push({SceneEdit::Kind::Spliced, curve, first, first + removed - 1, inserted});
    }
    void inserted(int curve) { push({SceneEdit::Kind::Inserted, curve, 0, -1, 0}); }
    void removed(int curve) { push({SceneEdit::Kind::Removed, curve, 0, -1, 0}); }
    void all() {
        entries_.clear();
        entries_.push_back({});
    }
    void append(const SceneEdit& e) {
        if (e.kind == SceneEdit::Kind::Points) points(e.curve, e.first, e.last);
        else if (e.kind == SceneEdit::Kind::All) all();
        else push(e);
    }
    void clear() { entries_.clear(); }
    bool empty() const { return entries_.empty(); }
    const std::vector<SceneEdit>& entries() const { return entries_; }

private:
    void push(const SceneEdit& e) {
        if (!entries_.empty() && entries_.front().kind == SceneEdit::Kind::All) return;  // already everything
        if (entries_.size() >= kMaxEntries) return all();
        entries_.push_back(e);
    }
    std::vector<SceneEdit> entries_;
};

}  // namespace splinelab
