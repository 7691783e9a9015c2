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
    const LoadResult loaded = loadDocument(args.doc);
    if (!loaded.document) {
        reportError(loaded.error);
        return kExitBadInput;
    }
    const Document& doc = *loaded.document;
    std::vector<size_t> which;
    if (args.curve) {
        const CurvePick pick = pickCurve(doc, *args.curve);
        if (!pick.index) {
            reportError(pick.error);
            return kExitBadInput;
        }
        which.push_back(*pick.index);
    } else {
        for (size_t i = 0; i < doc.curves.size(); ++i) which.push_back(i);
    }
    const std::string report = args.format == "json" ? measureReportJson(doc, which) : measureReportText(doc, which);
    if (args.output.empty()) {
        if (std::fwrite(report.data(), 1, report.size(), stdout) != report.size() || std::fflush(stdout) != 0) {
            reportError("cannot write the measurements to standard output");
            return kExitBadInput;
        }
        return kExitOk;
    }
    const WriteResult w = writeFileAtomic(args.output, report);
    if (!w.ok) {
        reportError(w.error);
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace splinelab
