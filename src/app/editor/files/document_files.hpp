// The open document and its files: a fresh editor on a document, open, new, save, save as, export, a tour stop's
// save. Replacing the document cancels the gesture in progress (cancelDrag) and starts a new history.
#pragma once

#include <string>

#include "editor/model/editor_state.hpp"
#include "io/export.hpp"

namespace splinelab {

// A fresh editor on a document (as opened from path, or untitled when path is empty), its view fitted to a
// canvas of that size (the whole image; the window then sets its canvas with setCanvas).
EditorState makeEditorState(Document doc, std::string path, glm::ivec2 size);
EditorState makeEditorState(Document doc, std::string path, PixelRect canvas);

// Loads path; on failure the open document is untouched and the status shows the loader's message.
bool openDocument(EditorState& s, const std::string& path);
// File > New: an empty untitled document (view [0, 16] x [0, 10]) in place of the open one, leaving the tour.
void newDocument(EditorState& s);
// The same, to be saved at path (the command line's missing file: saving creates it).
void newDocumentAt(EditorState& s, const std::string& path);
// Replaces the open document by an already loaded one (a new history). The labels and weights layers are set by
// labelsShownByDefault, the comb's scale to defaultCombScale of its curves
// in its view.
void adoptDocument(EditorState& s, Document doc, std::string path);
bool saveDocument(EditorState& s);                             // to s.path; refused when there is none
bool saveDocumentAs(EditorState& s, const std::string& path);  // then s.path = path
// Writes the export as `splinelab export` with the same format and sampling does (writeExportFile: one code path);
// the default sampling is the command line's default (the tolerance from the view).
bool exportTo(EditorState& s, const std::string& path, ExportFormat format, const ExportSampling& sampling = {});

// The tour's stops saved (the shown one or a stashed one): they then belong to those files.
// Saves one stop's document (the shown one or a stashed one) to path; it then belongs to that file.
bool saveTourStopAs(EditorState& s, int stop, const std::string& path);
// Saves every edited stop into folder, each under its bundled file name (or the name of the file it was saved
// to); stops on the first failure (the status names it). True when every edited stop was saved.
bool saveEditedTourStopsInto(EditorState& s, const std::string& folder);

}  // namespace splinelab
