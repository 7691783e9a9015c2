// Undo and redo of the open document: the recorded step applied backwards or forwards, told to the caches.
#include "editor/edits/edits.hpp"
#include "editor/tools/gestures.hpp"

namespace splinelab {

bool undo(EditorState& s) {
    cancelDrag(s);
    const HistoryStep* step = s.history.undo(s.doc);
    if (!step) {
        setStatus(s, "nothing to undo");
        return false;
    }
    noteStep(s, *step, false);
    validateSelection(s);
    setStatus(s, "undone: " + step->label);
    return true;
}

bool redo(EditorState& s) {
    cancelDrag(s);
    const HistoryStep* step = s.history.redo(s.doc);
    if (!step) {
        setStatus(s, "nothing to redo");
        return false;
    }
    noteStep(s, *step, true);
    validateSelection(s);
    setStatus(s, "redone: " + step->label);
    return true;
}

}  // namespace splinelab
