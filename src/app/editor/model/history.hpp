// Undo and redo of document edits as recorded changes (not whole-document snapshots), bounded in steps and bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "editor/model/curve_edits.hpp"
#include "io/document.hpp"
#include "scene/point_ref.hpp"

namespace splinelab {

// One point moved: points[ref.index], or with ref.handle the explicit tangent of knot ref.index (which must
// be set both before and after; an edit that makes a default tangent explicit is a CurveEdit).
struct PointEdit {
    PointRef ref;
    Point before, after;
};
// A whole curve replaced (before and after), inserted at index (no before) or removed from index (no after).
struct CurveEdit {
    int index = -1;
    std::optional<Curve> before, after;
};
// GCC 12 at -O3 warns -Wmaybe-uninitialized in SpliceEdit's implicit move constructor where a DocumentChange holding
// another alternative is moved (`changes.push_back(CurveEdit{...})`): the inlined visit of the variant reads the
// splice's vectors in a branch its index never takes. GCC's false positive (no bugzilla entry found to cite; the
// same one for boost::variant2 is boostorg/variant2#55); GCC honours a pragma anywhere on the inlining stack, so it
// is silenced for this struct only. Clang has no such warning and would warn of the unknown name.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// Points of curve `curve` spliced (an insertion or deletion, curve_edits.hpp): only the entries removed and
// inserted are kept, so an undo step of one point in a curve of 10^6 holds a few hundred bytes, not two copies.
struct SpliceEdit {
    int curve = -1;
    PointSplice splice;
};
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
using DocumentChange = std::variant<PointEdit, CurveEdit, SpliceEdit>;

// Applies a change forwards (to its after state) or backwards. The change must fit the document (asserted).
void applyChange(Document& doc, const DocumentChange& change, bool forward);
std::size_t changeBytes(const DocumentChange& change);  // an estimate of the memory the change holds

struct HistoryStep {
    std::string label;  // "move 2 points", "insert a knot", ...: shown in the panel
    std::vector<DocumentChange> changes;
    std::uint64_t id = 0;     // unique, increasing: the document state after this step
    std::size_t bytes = 0;
};

struct HistoryLimits {
    std::size_t maxSteps = 256;         // undo steps kept (the oldest are dropped first)
    std::size_t maxBytes = 64u << 20;   // 64 MiB of recorded changes; the newest step is always kept
};

// The undo and redo stacks. The document state is named by the id of the last applied step (0: as loaded),
// so that "unsaved" is currentId() != the id at the last save, even after old steps were dropped.
class History {
public:
    explicit History(HistoryLimits limits = {}) : limits_(limits) {}

    // Records a step that has already been applied to the document; clears the redo stack. Empty steps are
    // ignored. Returns the step's id (or the current id when nothing was recorded).
    std::uint64_t record(std::string label, std::vector<DocumentChange> changes);
    bool canUndo() const { return !undo_.empty(); }
    bool canRedo() const { return !redo_.empty(); }
    const HistoryStep* undo(Document& doc);  // applies the last step backwards; nullptr when none
    const HistoryStep* redo(Document& doc);  // applies the next step forwards; nullptr when none
    std::string undoLabel() const { return undo_.empty() ? std::string() : undo_.back().label; }
    std::string redoLabel() const { return redo_.empty() ? std::string() : redo_.back().label; }

    std::uint64_t currentId() const { return undo_.empty() ? baseId_ : undo_.back().id; }
    void clear();                        // forgets everything; the current state becomes a fresh id
    std::size_t undoCount() const { return undo_.size(); }
    std::size_t redoCount() const { return redo_.size(); }
    std::size_t bytes() const { return bytes_; }
    const HistoryLimits& limits() const { return limits_; }

private:
    void trim();
    HistoryLimits limits_;
    std::deque<HistoryStep> undo_;
    std::vector<HistoryStep> redo_;
    std::uint64_t nextId_ = 1;
    std::uint64_t baseId_ = 0;  // the state below the oldest kept undo step
    std::size_t bytes_ = 0;
};

}  // namespace splinelab
