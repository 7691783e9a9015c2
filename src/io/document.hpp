// The splinelab document (JSON, version 1): loading that checks everything before it builds anything,
// and saving that loads back to the same curves.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "curves/curve.hpp"

namespace splinelab {

inline constexpr int kDocumentVersion = 1;

struct Document {
    std::optional<Box2> view;  // as written; nullopt: fit all points with a margin
    std::vector<Curve> curves;
    bool operator==(const Document&) const = default;
};

// A loaded document, or the first problem found, with its place:
// "doc.json: curves[2].points[1]: expected 2 or 3 numbers".
struct LoadResult {
    std::optional<Document> document;
    std::string error;  // empty when document is set
};

LoadResult parseDocument(std::string_view text, std::string_view sourceName);
LoadResult loadDocument(const std::string& path);

std::string serializeDocument(const Document& doc);  // pretty, stable, exact (round-trip) numbers

// Writes to a temporary file in the same folder, flushes, renames over path. On failure the old file is
// untouched and the message says why.
struct SaveResult {
    bool ok = false;
    std::string error;
};
SaveResult saveDocumentAtomic(const Document& doc, const std::string& path);

// The view to show: the document's, or all points fitted with a margin (never empty).
Box2 effectiveView(const Document& doc);

}  // namespace splinelab
