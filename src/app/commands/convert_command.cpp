// `splinelab convert DOC --to KIND [--keep shape|points] [--curve NAME|INDEX] [-o OUT.json]`: the editor's Convert
// on the command line, the document written back with every curve (or the one named) converted.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <utility>
#include <vector>

#include "commands/commands.hpp"
#include "commands/options.hpp"
#include "io/atomic_file.hpp"
#include "io/document.hpp"

namespace splinelab {

void addConvertOptions(CLI::App& cmd, ConvertArgs& args) {
    cmd.add_option("DOC", args.doc, "The splinelab document (JSON) to convert")->required();
    std::vector<std::pair<std::string, CurveKind>> kinds;
    std::string names;  // "bezier,bezier-spline,...", listed as CLI::IsMember lists a set
    for (CurveKind k : kAllKinds) {
        kinds.emplace_back(std::string(kindName(k)), k);
        names += (names.empty() ? "" : ",") + std::string(kindName(k));
    }
    addChoiceOption<CurveKind>(
        cmd, "--to", args.target, std::move(kinds), [names](const std::string& text) { return text + " not in {" + names + "}"; },
        "The kind to convert to: " + names, "KIND")
        ->required();
    addChoiceOption<bool>(
        cmd, "--keep", args.keepPoints, {{"shape", false}, {"points", true}},
        [](const std::string& text) { return text + " not in {shape,points}"; },
        "shape (default): the same curve exactly, or exit 2 saying why the kind cannot hold it; points: the same "
        "points read as the new kind",
        "shape|points");
    cmd.add_option("-c,--curve", args.curve, "Convert only this curve: its name, or its index (from 0)")->type_name("NAME|INDEX");
    cmd.add_option("-o,--output", args.output,
                   "Write the document to FILE (atomically: a failure leaves FILE as it was) instead of standard output")
        ->type_name("FILE");
}

int runConvert(const ConvertArgs& args) {
    std::optional<Document> loaded = loadOrReport(args.doc);
    if (!loaded) return kExitBadInput;
    Document doc = std::move(*loaded);
    const std::optional<std::vector<size_t>> which = curvesOrReport(doc, args.curve);
    if (!which) return kExitBadInput;
    // Every curve converts, or nothing is written: the first refusal is the message.
    for (const size_t i : *which) {
        const Curve& c = doc.curves[i];
        const std::string place = args.doc + ": curves[" + std::to_string(i) + "]: ";
        if (args.keepPoints) {
            if (c.kind == args.target) continue;
            Curve r = reinterpretKeepPoints(c, args.target);
            if (auto problem = curveProblem(r)) {
                reportError(place + "cannot read its points as a " + std::string(kindName(args.target)) + ": " + *problem);
                return kExitBadInput;
            }
            doc.curves[i] = std::move(r);
            continue;
        }
        ShapeConversion r = convertKeepingShape(c, args.target);
        if (!r.curve) {
            reportError(place + r.reason);
            return kExitBadInput;
        }
        doc.curves[i] = std::move(*r.curve);
    }
    if (args.output.empty()) return writeOutputOrReport("", serializeDocument(doc), "the document") ? kExitOk : kExitBadInput;
    const SaveResult w = saveDocumentAtomic(doc, args.output);
    if (!w.ok) {
        reportError(w.error);
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace splinelab
