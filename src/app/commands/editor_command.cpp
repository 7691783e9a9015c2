// `splinelab [DOC] [--window WxH] [--recover]`: loads the document (a new one where DOC is missing, or the bundled
// tour) and opens the editor.
#include <CLI/CLI.hpp>

#include "commands/commands.hpp"
#include "commands/options.hpp"
#include "editor/window/editor_window.hpp"
#include "editor/files/document_files.hpp"
#include "editor/model/editor_state.hpp"
#include "editor/tour/bundled.hpp"
#include "editor/tour/tour.hpp"
#include "io/document.hpp"

namespace splinelab {
namespace {

constexpr int kMaxWindowSide = 16384;

}  // namespace

void addEditorOptions(CLI::App& app, EditorArgs& args) {
    app.add_option("DOC", args.doc, "The document to edit (default: the bundled lecture tour)");
    addSizeOption(app, "--window", args.window, kMaxWindowSide, "Window size WxH in screen coordinates");
    app.add_flag("--recover", args.recover,
                 "Accept the recovery copy of unsaved changes a crash left for DOC without asking (for scripts)");
}

int runEditor(const EditorArgs& args) {
    EditorState s;
    if (!args.doc.empty()) {
        // A missing file in a folder that exists is a new document there, as the README promises.
        EditLoadResult r = loadDocumentOrStartNew(args.doc);
        if (!r.loaded.document) {
            reportError(r.loaded.error);
            return kExitBadInput;
        }
        s = makeEditorState(std::move(*r.loaded.document), args.doc, args.window);
        if (r.isNew) newDocumentAt(s, args.doc);
    } else {
        TourResult tour = bundledTour();
        if (!tour.error.empty()) {
            reportError(tour.error);
            return kExitFailure;
        }
        s = makeEditorState(Document{}, "", args.window);
        startTour(s, std::move(tour.stops));
    }
    const std::string error = runEditorWindow(std::move(s), args.window, args.doc, args.recover);
    if (!error.empty()) {
        reportError(error);
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace splinelab
