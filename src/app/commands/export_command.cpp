// `splinelab export DOC [--format csv|json|svg|obj] [--samples N [--arc-length] | --tolerance T | --spacing D] [-o FILE]`.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "commands/commands.hpp"
#include "curves/arc_length.hpp"
#include "io/atomic_file.hpp"
#include "io/document.hpp"
#include "io/export.hpp"
#include "io/number_format.hpp"

namespace splinelab {
namespace {

inline constexpr int kMaxSamples = 10'000'000;  // per curve; a bound on memory, far above any use

// A CLI11 check that the text is a finite number > 0: "<what> must be a finite number > 0, got <text>".
CLI::Validator positiveNumber(const std::string& what, const std::string& name) {
    return CLI::Validator(
        [what](std::string& text) -> std::string {
            double v = 0;
            try {
                std::size_t used = 0;
                v = std::stod(text, &used);
                if (used != text.size()) return what + " must be a number, got " + text;
            } catch (const std::exception&) {
                return what + " must be a number, got " + text;
            }
            if (!std::isfinite(v) || !(v > 0)) return what + " must be a finite number > 0, got " + text;
            return {};
        },
        name);
}

}  // namespace

void addExportOptions(CLI::App& cmd, ExportArgs& args) {
    cmd.add_option("DOC", args.doc, "The splinelab document (JSON) to export")->required();
    cmd.add_option("-f,--format", args.format, "Output format: csv (default; header curve,t,x,y[,z]), json, svg or obj")
        ->type_name("FORMAT")
        ->check(CLI::IsMember({"csv", "json", "svg", "obj"}));
    CLI::Option* samples =
        cmd.add_option("-n,--samples", args.samples,
                       "N >= 2 points per curve at evenly spaced parameters over its whole domain, ends included "
                       "(parabola: evenly spaced x)")
            ->type_name("N")
            ->check(CLI::Range(2, kMaxSamples));
    CLI::Option* tolerance =
        cmd.add_option("-t,--tolerance", args.tolerance,
                       "Adaptive flattening: every point of a curve lies within T (world units, T > 0) of its polyline. "
                       "Default when neither --samples nor --tolerance is given: the view's diagonal / 6000, "
                       "about 0.25 px when the view fills a 1280x720 picture")
            ->type_name("T")
            ->check(positiveNumber("tolerance", "T > 0"));
    samples->excludes(tolerance);
    CLI::Option* spacing =
        cmd.add_option("--spacing", args.spacing,
                       "Points at arc length 0, D, 2D, ... from each curve's start (D > 0, world units), and its end; "
                       "t is the parameter at that length (csv, json, obj)")
            ->type_name("D")
            ->check(positiveNumber("spacing", "D > 0"));
    spacing->excludes(samples);
    spacing->excludes(tolerance);
    cmd.add_flag("--arc-length", args.arcLength,
                 "With --samples N: N points equally spaced in arc length, both ends included (csv, json, obj)")
        ->needs(samples);
    cmd.add_option("-o,--output", args.output,
                   "Write to FILE (atomically: a failure leaves FILE as it was) instead of standard output")
        ->type_name("FILE");
}

int runExport(const ExportArgs& args) {
    const LoadResult loaded = loadDocument(args.doc);
    if (!loaded.document) {
        reportError(loaded.error);
        return kExitBadInput;
    }
    const auto format = exportFormatFromName(args.format.empty() ? "csv" : args.format);
    if (!format) {
        reportError("unknown format \"" + args.format + "\" (expected csv, json, svg or obj)");
        return kExitBadInput;
    }
    ExportSampling sampling;
    if ((args.spacing != 0 || args.arcLength) && *format == ExportFormat::Svg) {
        reportError(std::string(args.spacing != 0 ? "--spacing" : "--arc-length") +
                    " places points by arc length, and svg keeps the exact path: use csv, json or obj");
        return kExitBadInput;
    }
    if (args.spacing != 0) {
        if (!std::isfinite(args.spacing) || !(args.spacing > 0)) {
            reportError("--spacing must be a finite number > 0");
            return kExitBadInput;
        }
        for (std::size_t i = 0; i < loaded.document->curves.size(); ++i)
            if (arcLengthRows(curveLength(loaded.document->curves[i]), args.spacing) > kMaxSamples) {
                reportError("--spacing " + formatShortest(args.spacing) + " gives curve " + std::to_string(i) +
                            " more than " + std::to_string(kMaxSamples) + " points; use a larger spacing");
                return kExitBadInput;
            }
        sampling.spacing = args.spacing;
    } else if (args.samples != 0) {
        if (args.samples < 2 || args.samples > kMaxSamples) {
            reportError("--samples must be between 2 and " + std::to_string(kMaxSamples));
            return kExitBadInput;
        }
        sampling.samples = args.samples;
        sampling.arcLength = args.arcLength;
    } else if (args.tolerance != 0) {
        if (!std::isfinite(args.tolerance) || !(args.tolerance > 0)) {
            reportError("--tolerance must be a finite number > 0");
            return kExitBadInput;
        }
        sampling.tolerance = args.tolerance;
    } else {
        sampling.tolerance = defaultExportTolerance(effectiveView(*loaded.document));
    }

    // Streamed: a million-point export never holds all of its text (see docs/editing-at-scale.md).
    if (args.output.empty()) {
        const bool ok = streamExport(*loaded.document, *format, sampling, [](std::string_view piece) {
            return std::fwrite(piece.data(), 1, piece.size(), stdout) == piece.size();
        });
        if (!ok || std::fflush(stdout) != 0) {
            reportError("cannot write the export to standard output");
            return kExitBadInput;
        }
        return kExitOk;
    }
    const WriteResult w = writeFileAtomicStreamed(
        args.output, [&](const ByteSink& write) { return streamExport(*loaded.document, *format, sampling, write); });
    if (!w.ok) {
        reportError(w.error);
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace splinelab
