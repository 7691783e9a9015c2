// The file the editor remembers its recent files, last folder and font size in: its JSON format, read here,
// where JSON is. What the values mean (absolute paths, the list's length, the sizes) is the editor's.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace splinelab {

struct RememberedFields {
    std::vector<std::string> recent;  // "recent": the strings of the array, in order (other entries skipped)
    std::string folder;               // "folder" (empty when absent or not a string)
    std::string fontSize;             // "font_size" (empty when absent or not a string)
};

// {"splinelab-remembered": VERSION, "recent": [...], "folder": "...", "font_size": "..."}, two-space indented.
std::string writeRememberedJson(const RememberedFields& fields, int version);
// nullopt when the text is not a JSON object of this version (a damaged or foreign file, or a newer format).
std::optional<RememberedFields> readRememberedJson(std::string_view text, int version);

}  // namespace splinelab
