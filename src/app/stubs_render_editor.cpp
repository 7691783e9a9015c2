// Placeholders for the render and editor commands until their own sources land; delete this file (and its
// line in CMakeLists.txt) when render_command.cpp and the editor provide these functions.
#include <CLI/CLI.hpp>

#include "app/commands.hpp"

namespace splinelab {

void addRenderOptions(CLI::App& cmd, RenderArgs& args) {
    cmd.add_option("DOC", args.doc, "The document to draw")->required();
    cmd.add_option("-o,--output", args.output, "The PNG to write")->required();
}
int runRender(const RenderArgs&) {
    reportError("render is not available in this build yet");
    return kExitFailure;
}

void addEditorOptions(CLI::App& app, EditorArgs& args) { app.add_option("DOC", args.doc, "The document to edit"); }
int runEditor(const EditorArgs&) {
    reportError("the editor is not available in this build yet (try: splinelab export DOC)");
    return kExitFailure;
}

}  // namespace splinelab
