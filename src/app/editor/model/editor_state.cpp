// The editor's model: the change notes that keep the caches in step, the status line, the selection.
#include "editor/model/editor_state.hpp"

#include "io/document.hpp"

#include <algorithm>
#include <filesystem>

namespace splinelab {

bool refExists(const Document& doc, const PointRef& r) {
    if (r.curve < 0 || r.curve >= static_cast<int>(doc.curves.size())) return false;
    const Curve& c = doc.curves[static_cast<size_t>(r.curve)];
    if (r.index < 0 || r.index >= static_cast<int>(c.points.size())) return false;
    return !r.handle || c.kind == CurveKind::Hermite;
}

// True when a and b draw and pick the same (a rename or a hide changes neither index nor strokes).
bool sameGeometry(const Curve& a, const Curve& b) {
    return a.kind == b.kind && a.dim == b.dim && a.closed == b.closed && a.points == b.points && a.tangents == b.tangents &&
           a.degree == b.degree && a.knots == b.knots && a.weights == b.weights && a.alpha == b.alpha &&
           a.endTangents == b.endTangents;
}

void notePointsOf(EditorState& s, const PointRef& r) { noteEdit(s, {SceneEdit::Kind::Points, r.curve, r.index, r.index}); }

void noteCurve(EditorState& s, int ci) { noteEdit(s, {SceneEdit::Kind::Curve, ci, 0, -1}); }

// What a splice applied forwards (or backwards) changed, as the caches see it: the points run, widened to the
// gradients' and weights' runs (an edit computed on a copy may reset a gradient beside the points it removes).
SceneEdit spliceSceneEdit(int curve, const PointSplice& sp, bool forward) {
    std::size_t first = sp.points.at, end = sp.points.at + (forward ? sp.points.removed : sp.points.inserted).size();
    auto widen = [&](const auto& run, bool any) {
        if (!any) return;
        const std::size_t from = (forward ? run.removed : run.inserted).size();
        if (from == 0 && (forward ? run.inserted : run.removed).empty()) return;
        first = std::min(first, run.at);
        end = std::max(end, run.at + from);
    };
    widen(sp.tangents, sp.tangentsStoredBefore || sp.tangentsStoredAfter);
    widen(sp.weights, true);
    const std::ptrdiff_t delta = forward ? sp.pointDelta() : -sp.pointDelta();
    const auto removed = static_cast<std::ptrdiff_t>(end - first);
    return {SceneEdit::Kind::Spliced, curve, static_cast<int>(first), static_cast<int>(end) - 1,
            static_cast<int>(removed + delta)};
}

// After a history step was applied (forward: redone): what its changes touched.
void noteStep(EditorState& s, const HistoryStep& step, bool forward) {
    bool structural = false;
    for (const DocumentChange& c : step.changes) {
        if (const auto* e = std::get_if<CurveEdit>(&c)) structural = structural || !e->before || !e->after;
        structural = structural || std::holds_alternative<SpliceEdit>(c);
    }
    if (structural && step.changes.size() > 1) return noteEdit(s, {});  // indices shifted between changes
    for (const DocumentChange& c : step.changes) {
        if (const auto* p = std::get_if<PointEdit>(&c)) {
            notePointsOf(s, p->ref);
            continue;
        }
        if (const auto* sp = std::get_if<SpliceEdit>(&c)) {
            noteEdit(s, spliceSceneEdit(sp->curve, sp->splice, forward));
            continue;
        }
        // A curve added is removed again by its undo, a curve removed comes back: the direction decides which.
        const auto& e = std::get<CurveEdit>(c);
        if (!(forward ? e.before : e.after)) noteEdit(s, {SceneEdit::Kind::Inserted, e.index, 0, -1});
        else if (!(forward ? e.after : e.before)) noteEdit(s, {SceneEdit::Kind::Removed, e.index, 0, -1});
        else if (!sameGeometry(*e.before, *e.after)) noteCurve(s, e.index);
    }
}

bool validCurveIndex(const EditorState& s, int i) { return i >= 0 && i < static_cast<int>(s.doc.curves.size()); }

std::optional<std::string> savedCurveProblem(const Curve& c) {
    if (auto problem = curveProblem(c)) return problem;
    return documentRangeProblem(c);
}

void noteEdit(EditorState& s, const SceneEdit& e) {
    s.pickIndex.apply(s.doc.curves, e);
    s.readoutLengths.apply(e);
    s.edits.append(e);
}

void setStatus(EditorState& s, std::string text, bool error) { s.status = {std::move(text), error}; }

std::string windowTitle(const EditorState& s) {
    std::string title = s.displayName + (s.dirty() ? "*" : "");
    if (s.tourIndex >= 0 && s.path.empty())
        title = "tour " + std::to_string(s.tourIndex + 1) + "/" + std::to_string(s.tour.size()) + ": " + title;
    return title + " - splinelab";
}

bool isSelected(const EditorState& s, const PointRef& ref) {
    return std::find(s.focus.selection.points.begin(), s.focus.selection.points.end(), ref) != s.focus.selection.points.end();
}

void selectCurve(EditorState& s, int curve) {
    s.focus.selection.curve = validCurveIndex(s, curve) ? curve : -1;
    s.focus.selection.points.clear();
}

void clearSelection(EditorState& s) {
    s.focus.selection.points.clear();
    s.focus.selection.curve = -1;
}

void validateSelection(EditorState& s) {
    auto& sel = s.focus.selection.points;
    sel.erase(std::remove_if(sel.begin(), sel.end(), [&](const PointRef& r) { return !refExists(s.doc, r); }),
              sel.end());
    if (!validCurveIndex(s, s.focus.selection.curve)) s.focus.selection.curve = -1;
    if (s.focus.selection.hovered && !refExists(s.doc, *s.focus.selection.hovered)) s.focus.selection.hovered.reset();
}

void ageStatus(EditorState& s, double seconds) {
    if (s.status.text.empty() || !(seconds > 0)) return;
    s.status.age += seconds;
    if (s.status.age > (s.status.error ? kStatusErrorStaleSeconds : kStatusStaleSeconds)) s.status = {};
}

std::string fileNameOf(const std::string& path) {
    if (path.empty()) return "untitled";
    return std::filesystem::path(path).filename().string();
}

}  // namespace splinelab
