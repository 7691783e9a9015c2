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
// The editor's start on `path`: loadDocument's, except that nothing at all at `path`, in a folder that exists, is
// a new, empty document there (`isNew`; saving creates the file). A missing folder, a path through a file, a
// folder or an unreadable file fail, located: "new/doc.json: cannot start a new document: no folder new".
struct EditLoadResult {
    LoadResult loaded;
    bool isNew = false;
};
EditLoadResult loadDocumentOrStartNew(const std::string& path);

std::string serializeDocument(const Document& doc);  // pretty, stable, exact (round-trip) numbers

// Writes to a temporary file in the same folder, flushes, renames over path. On failure the old file is
// untouched and the message says why.
struct SaveResult {
    bool ok = false;
    std::string error;
};
SaveResult saveDocumentAtomic(const Document& doc, const std::string& path);

// The loader's limits that curveProblem does not know: every coordinate, gradient, end tangent and knot at most 1e100
// in magnitude, every weight in 1e-100 .. 1e100 (so that squared distances, w P and knot differences stay finite). The
// first number of c beyond them, placed as the loader places it ("points[2]: 1e+300 is out of range (coordinates are
// limited to 1e100 in magnitude)"); nullopt when a saved document holding c loads back.
std::optional<std::string> documentRangeProblem(const Curve& c);

// The view to show: the document's, or all points fitted with a margin (never empty).
Box2 effectiveView(const Document& doc);

// A curve of the document by its name, or by its index from 0 when no curve has that name (the command line's
// --curve and --select, a tour stop's "select"); nullopt when it is neither.
std::optional<size_t> findCurve(const Document& doc, std::string_view which);

// "CURVE:POINT", split at the last ':': findCurve's curve and one of its points by its index from 0 (render --select,
// a tour stop's "select"). Both indices, or the reason in one line with no place in front, e.g. "no curve has the
// name 'x', and it is not an index from 0 to 1" or "curve 0 ('before') has 12 points: 12 is not an index from 0 to 11".
struct PointPick {
    size_t curve = 0, point = 0;
    std::string error;  // empty when the pick is good
};
PointPick pickPoint(const Document& doc, std::string_view text);
// The form alone, before any document is read: empty, or why text is not CURVE:POINT.
std::string pointPickFormError(std::string_view text);

}  // namespace splinelab
