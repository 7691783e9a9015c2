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
    const LoadResult loaded = loadDocument(args.doc);
    if (!loaded.document) {
        reportError(loaded.error);
        return kExitBadInput;
    }
    Document doc = *loaded.document;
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
    // Every curve converts, or nothing is written: the first refusal is the message.
    for (const size_t i : which) {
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
    const std::string text = serializeDocument(doc);
    if (args.output.empty()) {
        if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
            reportError("cannot write the document to standard output");
            return kExitBadInput;
        }
        return kExitOk;
    }
    const SaveResult w = saveDocumentAtomic(doc, args.output);
    if (!w.ok) {
        reportError(w.error);
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace splinelab
