// splinelab's command line: `splinelab [DOC]` opens the editor; `export`, `render`, `measure` and `convert` work headless.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "commands/commands.hpp"

namespace splinelab {

int runCommandLine(int argc, char** argv, std::string_view version) {
    CLI::App app{"splinelab: an interactive editor for spline curves (interpolating and approximating)", "splinelab"};
    app.set_version_flag("--version", "splinelab " + std::string(version));
    app.require_subcommand(0, 1);

    EditorArgs editorArgs;
    addEditorOptions(app, editorArgs);

    ExportArgs exportArgs;
    CLI::App* exportCmd = app.add_subcommand("export", "Write the points of a document's curves (CSV, JSON, SVG, OBJ)");
    addExportOptions(*exportCmd, exportArgs);

    RenderArgs renderArgs;
    CLI::App* renderCmd = app.add_subcommand("render", "Draw a document into a PNG, headless (no display needed)");
    addRenderOptions(*renderCmd, renderArgs);

    MeasureArgs measureArgs;
    CLI::App* measureCmd = app.add_subcommand("measure", "Report each curve's length, bounds, extrema, inflections, joints and curvature");
    addMeasureOptions(*measureCmd, measureArgs);

    ConvertArgs convertArgs;
    CLI::App* convertCmd = app.add_subcommand("convert", "Convert a document's curves to another kind, keeping their shape exactly (or their points)");
    addConvertOptions(*convertCmd, convertArgs);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        reportError(std::string(e.what()) + " (see splinelab --help)");
        return kExitBadInput;
    }

    try {
        if (exportCmd->parsed()) return runExport(exportArgs);
        if (renderCmd->parsed()) return runRender(renderArgs);
        if (measureCmd->parsed()) return runMeasure(measureArgs);
        if (convertCmd->parsed()) return runConvert(convertArgs);
        return runEditor(editorArgs);
    } catch (const std::exception& e) {
        reportError(std::string("internal error: ") + e.what());
        return kExitFailure;
    }
}

}  // namespace splinelab
