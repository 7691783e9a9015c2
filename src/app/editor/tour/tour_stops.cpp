// The tour's stops as the user moves between them: each keeps its document, history, layers and mu while another
// is shown (saving them: files/document_files.hpp).
#include <algorithm>
#include <filesystem>

#include "editor/model/view.hpp"
#include "editor/tools/gestures.hpp"
#include "editor/tour/tour.hpp"

namespace splinelab {

namespace {

void stashTourStop(EditorState& s) {
    if (s.tourIndex < 0 || s.tourIndex >= static_cast<int>(s.tour.size())) return;
    TourStop& t = s.tour[static_cast<size_t>(s.tourIndex)];
    t.document = std::move(s.doc);
    t.history = std::move(s.history);
    t.savedId = s.savedId;
    t.path = s.path;
    t.layers = s.style.layers;
    t.mu = s.focus.mu;
}

}  // namespace

void startTour(EditorState& s, std::vector<TourStop> stops) {
    s.tour = std::move(stops);
    s.tourIndex = -1;
    if (s.tour.empty()) return;
    for (TourStop& t : s.tour) {
        t.layers.labels = t.layers.labels || labelsShownByDefault(t.document);
        t.layers.weights = t.layers.weights || labelsShownByDefault(t.document);
    }
    goToTourStop(s, 0);
}

bool goToTourStop(EditorState& s, int index) {
    if (s.tour.empty()) return false;
    index = std::clamp(index, 0, static_cast<int>(s.tour.size()) - 1);
    if (index == s.tourIndex) return false;
    cancelDrag(s);  // another stop is another document: the gesture in progress is cancelled
    stashTourStop(s);
    TourStop& t = s.tour[static_cast<size_t>(index)];
    s.tourIndex = index;
    s.doc = std::move(t.document);
    t.document = {};
    noteEdit(s, {});
    s.history = std::move(t.history);
    t.history = History(s.history.limits());
    s.savedId = t.savedId;
    s.path = t.path;
    s.displayName = t.path.empty() ? t.sourceName : fileNameOf(t.path);
    s.style.layers = t.layers;
    s.focus.mu = t.mu;
    s.style.combScale = defaultCombScale(s.doc.curves, effectiveView(s.doc));
    clearSelection(s);
    if (t.select && refExists(s.doc, *t.select)) {  // the stop's point, while the user's edits keep it
        s.focus.selection.curve = t.select->curve;
        s.focus.selection.points = {*t.select};
    }
    s.focus.selection.hovered.reset();
    fitView(s);
    setStatus(s, t.title);
    return true;
}

std::vector<int> editedTourStops(const EditorState& s) {
    std::vector<int> out;
    for (size_t i = 0; i < s.tour.size(); ++i) {
        const bool shown = static_cast<int>(i) == s.tourIndex;
        if (shown ? s.dirty() : s.tour[i].history.currentId() != s.tour[i].savedId) out.push_back(static_cast<int>(i));
    }
    return out;
}

bool anyTourStopDirty(const EditorState& s) {
    for (size_t i = 0; i < s.tour.size(); ++i)
        if (static_cast<int>(i) != s.tourIndex && s.tour[i].history.currentId() != s.tour[i].savedId) return true;
    return s.dirty();
}

}  // namespace splinelab
