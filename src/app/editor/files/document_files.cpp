// The open document and its files: a fresh editor on a document, open, new, save, save as, export; a tour stop's save.
#include "editor/files/document_files.hpp"

#include <filesystem>

#include "editor/model/view.hpp"
#include "editor/tour/tour.hpp"
#include "editor/tools/gestures.hpp"
#include "io/atomic_file.hpp"

namespace splinelab {

EditorState makeEditorState(Document doc, std::string path, glm::ivec2 size) {
    return makeEditorState(std::move(doc), std::move(path), PixelRect{{0, 0}, size});
}

EditorState makeEditorState(Document doc, std::string path, PixelRect canvas) {
    EditorState s;
    s.view = s.view.movedTo(canvas);
    adoptDocument(s, std::move(doc), std::move(path));
    s.status = {};
    return s;
}

void adoptDocument(EditorState& s, Document doc, std::string path) {
    cancelDrag(s);  // a new document cancels the gesture in progress, as Escape does
    s.doc = std::move(doc);
    noteEdit(s, {});
    s.path = std::move(path);
    s.displayName = fileNameOf(s.path);
    s.history.clear();
    s.savedId = s.history.currentId();
    clearSelection(s);
    s.focus.selection.hovered.reset();
    s.style.layers.labels = labelsShownByDefault(s.doc);
    s.style.layers.weights = s.style.layers.labels;  // the weights beside the names, by the same rule
    s.style.combScale = defaultCombScale(s.doc.curves, effectiveView(s.doc));
    fitView(s);
}

bool openDocument(EditorState& s, const std::string& path) {
    LoadResult r = loadDocument(path);
    if (!r.document) {
        setStatus(s, r.error.empty() ? "cannot open " + path : r.error, true);
        return false;
    }
    // An opened file leaves the tour (the tour's stops stay as they were for a later start).
    s.tour.clear();
    s.tourIndex = -1;
    adoptDocument(s, std::move(*r.document), path);
    setStatus(s, "opened " + path);
    return true;
}

void newDocument(EditorState& s) { newDocumentAt(s, ""); }

void newDocumentAt(EditorState& s, const std::string& path) {
    s.tour.clear();
    s.tourIndex = -1;
    Document doc;
    doc.view = Box2{{0, 0}, {16, 10}};
    adoptDocument(s, std::move(doc), path);
    setStatus(s, path.empty() ? "a new document: add a curve from the Curve menu"
                              : "a new document: add a curve from the Curve menu; saving (Ctrl+S) creates " + path);
}

bool saveDocument(EditorState& s) {
    if (s.path.empty()) {
        setStatus(s, "this document has no file yet: use Save as (Ctrl+Shift+S)", true);
        return false;
    }
    return saveDocumentAs(s, s.path);
}

bool saveDocumentAs(EditorState& s, const std::string& path) {
    if (path.empty()) {
        setStatus(s, "give a file name to save to", true);
        return false;
    }
    const SaveResult r = saveDocumentAtomic(s.doc, path);
    if (!r.ok) {
        setStatus(s, r.error.empty() ? "cannot save " + path : r.error, true);
        return false;
    }
    s.path = path;
    s.displayName = fileNameOf(path);
    s.savedId = s.history.currentId();
    setStatus(s, "saved " + path);
    return true;
}

bool exportTo(EditorState& s, const std::string& path, ExportFormat format, const ExportSampling& sampling) {
    if (path.empty()) {
        setStatus(s, "give a file name to export to", true);
        return false;
    }
    const WriteResult w = writeExportFile(path, s.doc, format, sampling);
    if (!w.ok) {
        setStatus(s, w.error.empty() ? "cannot write " + path : w.error, true);
        return false;
    }
    setStatus(s, "exported " + path);
    return true;
}

bool saveTourStopAs(EditorState& s, int stop, const std::string& path) {
    if (stop < 0 || stop >= static_cast<int>(s.tour.size())) return false;
    if (stop == s.tourIndex) return saveDocumentAs(s, path);
    if (path.empty()) {
        setStatus(s, "give a file name to save to", true);
        return false;
    }
    TourStop& t = s.tour[static_cast<size_t>(stop)];
    const SaveResult r = saveDocumentAtomic(t.document, path);
    if (!r.ok) {
        setStatus(s, r.error.empty() ? "cannot save " + path : r.error, true);
        return false;
    }
    t.path = path;
    t.savedId = t.history.currentId();
    setStatus(s, "saved stop " + std::to_string(stop + 1) + " as " + path);
    return true;
}

bool saveEditedTourStopsInto(EditorState& s, const std::string& folder) {
    if (folder.empty()) {
        setStatus(s, "give a folder to save the stops into", true);
        return false;
    }
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    const std::vector<int> edited = editedTourStops(s);
    for (int i : edited) {
        const TourStop& t = s.tour[static_cast<size_t>(i)];
        const std::string name = fileNameOf(t.path.empty() ? t.sourceName : t.path);
        if (!saveTourStopAs(s, i, (std::filesystem::path(folder) / name).string())) return false;
    }
    setStatus(s, "saved " + std::to_string(edited.size()) + (edited.size() == 1 ? " stop into " : " stops into ") + folder);
    return true;
}

}  // namespace splinelab
