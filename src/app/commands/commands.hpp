// The command line's subcommands: each declares its options on a CLI11 app and runs from the parsed values.
// Exit status: 0 success, 2 bad usage or bad input (one line on stderr), 1 anything else.
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace splinelab {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

struct ExportArgs {
    std::string doc;
    std::string format;  // empty: csv
    int samples = 0;     // 0: not given
    double tolerance = 0;
    double spacing = 0;     // 0: not given
    bool arcLength = false;
    std::string output;  // empty: stdout
};
void addExportOptions(CLI::App& cmd, ExportArgs& args);
int runExport(const ExportArgs& args);

struct RenderArgs {
    std::string doc;
    std::string output;
    std::string size = "1280x720";
    double mu = -1;      // < 0: not given
    std::string show;    // empty: the default layers
    std::string theme;   // empty: light
};
void addRenderOptions(CLI::App& cmd, RenderArgs& args);
int runRender(const RenderArgs& args);

struct MeasureArgs {
    std::string doc;
    std::optional<std::string> curve;  // a name or an index; nullopt: every curve
    std::string format;                // empty: text
    std::string output;                // empty: stdout
};
void addMeasureOptions(CLI::App& cmd, MeasureArgs& args);
int runMeasure(const MeasureArgs& args);

struct EditorArgs {
    std::string doc;     // empty: the bundled default document
    std::string window = "1280x720";
    bool recover = false;  // --recover: accept a recovery copy of unsaved changes without asking
};
void addEditorOptions(CLI::App& app, EditorArgs& args);
int runEditor(const EditorArgs& args);

// Prints "splinelab: <message>" on stderr as one line.
void reportError(const std::string& message);

}  // namespace splinelab
