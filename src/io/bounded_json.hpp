// JSON parsing with limits: bounded nesting depth, no exceptions, refused duplicate keys, and errors that
// name their place (a line and column, or the JSON path of the value being read).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace splinelab {

inline constexpr int kMaxJsonDepth = 64;  // a document needs 5 levels; deeper text is refused, not recursed into

struct BoundedJsonResult {
    std::optional<nlohmann::json> value;
    // When value is empty: "<place>: <message>", e.g. "line 3, column 7: not valid JSON: syntax error ...",
    // "curves[0].points[1][0]: 1e999 is out of range for a number (line 2, column 30)",
    // "curves[0]: duplicate key \"points\"", "line 1, column 65: nested deeper than 64 levels".
    std::string error;
};

// Parses strict JSON (RFC 8259: no comments, no trailing commas; a UTF-8 byte order mark is skipped).
// With packPoints, the arrays at curves[i].points and curves[i].tangents of a document whose every entry is
// [x, y] or [x, y, z] of one length (tangents: or null) become binary values of PackedPoints instead of a DOM
// node per number: a million points then take 24 MB, not the ~100 bytes each of nlohmann's arrays. Any other
// content keeps the ordinary DOM, so the loader's messages stay what they are.
// Well-formed text is read by a quick reader (parseWellFormedJson); anything it gives up on, by the full one.
BoundedJsonResult parseBoundedJson(std::string_view text, int maxDepth = kMaxJsonDepth, bool packPoints = false);

// The two readers behind parseBoundedJson. The full one (nlohmann's iterative SAX parser) reads any text and
// names every failure. The quick one reads a subset of well-formed JSON (no escapes in strings, no duplicate
// keys, numbers in range, packable point arrays) to the very values the full one gives, and returns nullopt
// for anything else, so that every message comes from the full reader.
BoundedJsonResult parseBoundedJsonFully(std::string_view text, int maxDepth = kMaxJsonDepth, bool packPoints = false);
std::optional<nlohmann::json> parseWellFormedJson(std::string_view text, int maxDepth = kMaxJsonDepth, bool packPoints = false);

// The layout of a packed array: per entry x, y, z as doubles (z = 0 for 2D; a null tangent has x = NaN,
// which JSON cannot write); the binary subtype is the entries' dimension, 2 or 3.
struct PackedPoints {
    static constexpr std::size_t kEntryBytes = 3 * sizeof(double);
};

}  // namespace splinelab
