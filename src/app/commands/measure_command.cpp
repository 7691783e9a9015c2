// `splinelab measure DOC [--curve NAME|INDEX] [--format text|json] [-o FILE]`.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <vector>

#include "commands/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/document.hpp"
#include "io/measure_report.hpp"

namespace splinelab {

void addMeasureOptions(CLI::App& cmd, MeasureArgs& args) {
    cmd.add_option("DOC", args.doc, "The splinelab document (JSON) to measure")->required();
    cmd.add_option("-c,--curve", args.curve, "Measure only this curve: its name, or its index (from 0)")
        ->type_name("NAME|INDEX");
    cmd.add_option("-f,--format", args.format,
                   "text (default: a paragraph per curve) or json ({\"splinelab_measure\": 1, \"curves\": [...]})")
        ->type_name("FORMAT")
        ->check(CLI::IsMember({"text", "json"}));
    cmd.add_option("-o,--output", args.output,
                   "Write to FILE (atomically: a failure leaves FILE as it was) instead of standard output")
        ->type_name("FILE");
}

int runMeasure(const MeasureArgs& args) {
    const std::optional<Document> doc = loadOrReport(args.doc);
    if (!doc) return kExitBadInput;
    const std::optional<std::vector<size_t>> which = curvesOrReport(*doc, args.curve);
    if (!which) return kExitBadInput;
    const std::string report = args.format == "json" ? measureReportJson(*doc, *which) : measureReportText(*doc, *which);
    if (!writeOutputOrReport(args.output, report, "the measurements")) return kExitBadInput;
    return kExitOk;
}

}  // namespace splinelab
