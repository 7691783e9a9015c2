// `splinelab [DOC] [--window WxH] [--recover]`: loads the document (or the bundled tour) and opens the editor.
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <optional>

#include "commands/commands.hpp"
#include "editor/bundled.hpp"
#include "editor/editor_state.hpp"
#include "editor/editor_window.hpp"
#include "editor/tour.hpp"
#include "io/document.hpp"

namespace splinelab {

void addEditorOptions(CLI::App& app, EditorArgs& args) {
    app.add_option("DOC", args.doc, "The document to edit (default: the bundled lecture tour)");
    app.add_option("--window", args.window, "Window size WxH in screen coordinates")->capture_default_str();
    app.add_flag("--recover", args.recover,
                 "Accept the recovery copy of unsaved changes a crash left for DOC without asking (for scripts)");
}

namespace {

std::optional<glm::ivec2> parseWindowSize(const std::string& text) {
    const size_t x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 == text.size()) return std::nullopt;
    const std::string a = text.substr(0, x), b = text.substr(x + 1);
    if (a.size() > 5 || b.size() > 5 || a.find_first_not_of("0123456789") != std::string::npos ||
        b.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    const int w = std::atoi(a.c_str()), h = std::atoi(b.c_str());
    if (w < 1 || h < 1 || w > 16384 || h > 16384) return std::nullopt;
    return glm::ivec2(w, h);
}
}  // namespace

int runEditor(const EditorArgs& args) {
    const std::optional<glm::ivec2> size = parseWindowSize(args.window);
    if (!size) {
        reportError("--window: expected WxH with W and H in 1..16384, got '" + args.window + "'");
        return kExitBadInput;
    }
    EditorState s;
    if (!args.doc.empty()) {
        LoadResult loaded = loadDocument(args.doc);
        if (!loaded.document) {
            reportError(loaded.error);
            return kExitBadInput;
        }
        s = makeEditorState(std::move(*loaded.document), args.doc, *size);
    } else {
        TourResult tour = bundledTour();
        if (!tour.error.empty()) {
            reportError(tour.error);
            return kExitFailure;
        }
        s = makeEditorState(Document{}, "", *size);
        startTour(s, std::move(tour.stops));
    }
    const std::string error = runEditorWindow(std::move(s), *size, args.doc, args.recover);
    if (!error.empty()) {
        reportError(error);
        return kExitFailure;
    }
    return kExitOk;
}

}  // namespace splinelab
