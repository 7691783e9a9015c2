// Fuzzes save/load: a document that loads, saved and loaded again, is the same document, and saving is stable.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "io/document.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const splinelab::LoadResult first = splinelab::parseDocument(text, "fuzz.json");
    if (!first.document) return 0;
    const std::string saved = splinelab::serializeDocument(*first.document);
    const splinelab::LoadResult second = splinelab::parseDocument(saved, "saved.json");
    if (!second.document) std::abort();
    if (!(*second.document == *first.document)) std::abort();
    if (splinelab::serializeDocument(*second.document) != saved) std::abort();
    return 0;
}
