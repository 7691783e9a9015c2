// `splinelab export DOC [--format csv|json|svg|obj] [--samples N [--arc-length] | --tolerance T | --spacing D] [-o FILE]`.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "commands/commands.hpp"
#include "commands/options.hpp"
#include "io/atomic_file.hpp"
#include "io/document.hpp"
#include "io/export.hpp"

namespace splinelab {
void addExportOptions(CLI::App& cmd, ExportArgs& args) {
    cmd.add_option("DOC", args.doc, "The splinelab document (JSON) to export")->required();
    std::vector<std::pair<std::string, ExportFormat>> formats;
    std::string names;  // "csv,json,svg,obj", listed as CLI::IsMember lists a set
    for (const auto& [name, format] : kExportFormatNames) {
        formats.emplace_back(std::string(name), format);
        names += (names.empty() ? "" : ",") + std::string(name);
    }
    addChoiceOption<ExportFormat>(
        cmd, "-f,--format", args.format, std::move(formats),
        [names](const std::string& text) { return text + " not in {" + names + "}"; },
        "Output format: csv (default; header curve,t,x,y[,z]), json, svg or obj", "FORMAT");
    CLI::Option* samples =
        cmd.add_option("-n,--samples", args.sampling.samples,
                       "N >= 2 points per curve at evenly spaced parameters over its whole domain, ends included "
                       "(parabola: evenly spaced x)")
            ->type_name("N")
            ->check(CLI::Range(2, kMaxExportSamples));
    // Not given, the tolerance stays 0 and the exporter takes its default (io/export.hpp decides it).
    CLI::Option* tolerance =
        cmd.add_option("-t,--tolerance", args.sampling.tolerance,
                       "Adaptive flattening: every point of a curve lies within T (world units, T > 0) of its polyline. "
                       "Default when neither --samples nor --tolerance is given: the view's diagonal / 6000, "
                       "about 0.25 px when the view fills a 1280x720 picture")
            ->type_name("T")
            ->check(positiveNumber("tolerance", "T > 0"));
    samples->excludes(tolerance);
    CLI::Option* spacing =
        cmd.add_option("--spacing", args.sampling.spacing,
                       "Points at arc length 0, D, 2D, ... from each curve's start (D > 0, world units), and its end; "
                       "t is the parameter at that length (csv, json, obj)")
            ->type_name("D")
            ->check(positiveNumber("spacing", "D > 0"));
    spacing->excludes(samples);
    spacing->excludes(tolerance);
    cmd.add_flag("--arc-length", args.sampling.arcLength,
                 "With --samples N: N points equally spaced in arc length, both ends included (csv, json, obj)")
        ->needs(samples);
    cmd.add_option("-o,--output", args.output,
                   "Write to FILE (atomically: a failure leaves FILE as it was) instead of standard output")
        ->type_name("FILE");
}

int runExport(const ExportArgs& args) {
    const std::optional<Document> loaded = loadOrReport(args.doc);
    if (!loaded) return kExitBadInput;
    // Every option was checked while parsing; what is left needs the format and the document together.
    const ExportSampling& sampling = args.sampling;
    if (const std::string problem = exportSamplingProblem(*loaded, args.format, sampling); !problem.empty()) {
        reportError(problem);
        return kExitBadInput;
    }

    // Streamed: a million-point export never holds all of its text (docs/editing-at-scale.md).
    if (args.output.empty()) {
        const bool ok = streamExport(*loaded, args.format, sampling, [](std::string_view piece) {
            return std::fwrite(piece.data(), 1, piece.size(), stdout) == piece.size();
        });
        if (!ok || std::fflush(stdout) != 0) {
            reportError("cannot write the export to standard output");
            return kExitBadInput;
        }
        return kExitOk;
    }
    const WriteResult w = writeExportFile(args.output, *loaded, args.format, sampling);
    if (!w.ok) {
        reportError(w.error);
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace splinelab
