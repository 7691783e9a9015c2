// Fuzzes `convert` in process: every curve of a document that loads, to every kind, keeping the shape and keeping
// the points, through the functions the command calls (convertKeepingShape, reinterpretKeepPoints, then
// curveProblem, as runConvert does). No crash; a conversion is a valid curve of the target kind or a one-line
// reason; the converted document saves and loads back to itself.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "io/document.hpp"

namespace {

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "convert_fuzz: %s\n", what.c_str());
    std::abort();
}

void expectRoundTrip(const splinelab::Document& doc, const std::string& what) {
    const std::string saved = splinelab::serializeDocument(doc);
    const splinelab::LoadResult back = splinelab::parseDocument(saved, "converted.json");
    if (!back.document) fail(what + ": the converted document does not load: " + back.error);
    if (!(*back.document == doc)) fail(what + ": the converted document loads as another one");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace splinelab;
    const LoadResult loaded = parseDocument(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.json");
    if (!loaded.document) return 0;
    for (const CurveKind target : kAllKinds) {
        for (const bool keepPoints : {false, true}) {
            Document doc = *loaded.document;
            bool refused = false;
            for (size_t i = 0; i < doc.curves.size() && !refused; ++i) {
                const Curve& c = doc.curves[i];
                const std::string what = "curves[" + std::to_string(i) + "] " + std::string(kindName(c.kind)) + " to " +
                                         std::string(kindName(target)) + (keepPoints ? " keeping the points" : " keeping the shape");
                if (keepPoints) {
                    if (c.kind == target) continue;
                    Curve r = reinterpretKeepPoints(c, target);
                    if (r.kind != target) fail(what + ": the result is another kind");
                    if (curveProblem(r)) {
                        refused = true;  // the command says why and writes nothing
                        continue;
                    }
                    doc.curves[i] = std::move(r);
                    continue;
                }
                ShapeConversion r = convertKeepingShape(c, target);
                if (!r.curve) {
                    if (r.reason.empty() || r.reason.find('\n') != std::string::npos) fail(what + ": refused without a one-line reason");
                    refused = true;
                    continue;
                }
                if (r.curve->kind != target) fail(what + ": the result is another kind");
                if (const auto problem = curveProblem(*r.curve)) fail(what + ": the result is invalid: " + *problem);
                doc.curves[i] = std::move(*r.curve);
            }
            if (!refused) expectRoundTrip(doc, std::string("to ") + std::string(kindName(target)));
        }
    }
    return 0;
}
