// The command line's subcommands: each declares its options on a CLI11 app and runs from the parsed values.
// Exit status: 0 success, 2 bad usage or bad input (one line on stderr), 1 anything else.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "io/export.hpp"
#include "render/scene_style.hpp"

namespace CLI {
class App;
}

namespace splinelab {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

struct ExportArgs {
    std::string doc;
    ExportFormat format = ExportFormat::Csv;
    ExportSampling sampling;  // none of --samples, --tolerance, --spacing: the export's default tolerance
    std::string output;       // empty: stdout
};
void addExportOptions(CLI::App& cmd, ExportArgs& args);
int runExport(const ExportArgs& args);

// The layers --show names: those of the scene, and the editor's panels ("ui").
struct ShownLayers {
    Layers layers;
    bool ui = false;
};
struct RenderArgs {
    std::string doc;
    std::string output;
    glm::ivec2 size{1280, 720};
    std::optional<double> mu;         // also shows the construction unless --show says otherwise
    std::optional<ShownLayers> show;  // not given: the default layers
    Theme theme = Theme::Light;
    std::optional<double> combScale;  // not given: defaultCombScale of the document's view
    std::optional<std::string> select;  // CURVE:POINT (pickPoint), drawn as the editor's selection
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

struct ConvertArgs {
    std::string doc;
    CurveKind target = CurveKind::Bezier;  // --to, required
    bool keepPoints = false;               // --keep points; the default keeps the shape
    std::optional<std::string> curve;      // a name or an index; nullopt: every curve
    std::string output;                    // empty: stdout
};
void addConvertOptions(CLI::App& cmd, ConvertArgs& args);
int runConvert(const ConvertArgs& args);

struct EditorArgs {
    std::string doc;     // empty: the bundled default document
    glm::ivec2 window{1280, 720};
    bool recover = false;  // --recover: accept a recovery copy of unsaved changes without asking
};
void addEditorOptions(CLI::App& app, EditorArgs& args);
int runEditor(const EditorArgs& args);

// The curve a --curve value names: a name first (a curve may be called "2"), then an index from 0; or the message
// ("--curve x: no curve has that name, and it is not an index from 0 to 3").
struct CurvePick {
    std::optional<size_t> index;
    std::string error;
};
CurvePick pickCurve(const Document& doc, const std::string& which);

// Prints "splinelab: <message>" on stderr as one line.
void reportError(const std::string& message);

// What the commands that read a document share; each reports its failure (the caller then exits with
// kExitBadInput). The document at path, or nullopt after the loader's located message:
std::optional<Document> loadOrReport(const std::string& path);
// The curves --curve names (every curve without it), or nullopt after pickCurve's message:
std::optional<std::vector<size_t>> curvesOrReport(const Document& doc, const std::optional<std::string>& which);
// text on standard output (output empty), or atomically into the file output; false after the message
// ("cannot write <what> to standard output", or the file's error).
bool writeOutputOrReport(const std::string& output, std::string_view text, const char* what);

// The whole command line: parses argv (--help, --version, a subcommand or the editor) and runs what it names;
// returns the exit status. version: "0.1.0", as --version prints it.
int runCommandLine(int argc, char** argv, std::string_view version);

}  // namespace splinelab
