// Placeholders for the editor command until its own sources land; delete this file (and its line in
// CMakeLists.txt) when the editor provides these functions. (render lives in render_command.cpp.)
#include <CLI/CLI.hpp>

#include "app/commands.hpp"

namespace splinelab {

void addEditorOptions(CLI::App& app, EditorArgs& args) { app.add_option("DOC", args.doc, "The document to edit"); }
int runEditor(const EditorArgs&) {
    reportError("the editor is not available in this build yet (try: splinelab export DOC)");
    return kExitFailure;
}

}  // namespace splinelab
