// Fuzzes the document loader: any bytes give a document or one placed one-line message, never a crash; and
// where the quick JSON reader answers, the full reader reads the very same value.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/bounded_json.hpp"
#include "io/document.hpp"
#include "io/same_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    if (const auto quick = splinelab::parseWellFormedJson(text, splinelab::kMaxJsonDepth, true)) {
        const splinelab::BoundedJsonResult full = splinelab::parseBoundedJsonFully(text, splinelab::kMaxJsonDepth, true);
        if (!full.value || !splinelab::jsontest::sameJson(*quick, *full.value)) std::abort();
    }
    const splinelab::LoadResult r = splinelab::parseDocument(text, "fuzz.json");
    if (r.document.has_value() == !r.error.empty()) std::abort();  // exactly one of the two
    if (!r.error.empty()) {
        if (r.error.find('\n') != std::string::npos) std::abort();      // one line
        if (r.error.rfind("fuzz.json:", 0) != 0) std::abort();          // says where
        return 0;
    }
    for (const splinelab::Curve& c : r.document->curves) {
        if (splinelab::curveProblem(c)) std::abort();  // a loaded curve is always buildable
        (void)splinelab::flattenCurve(c, 1.0);         // and can be drawn without trouble
    }
    return 0;
}
