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
BoundedJsonResult parseBoundedJson(std::string_view text, int maxDepth = kMaxJsonDepth);

}  // namespace splinelab
