// What the editor remembers between runs, in the state folder: the recent files (File > Open Recent), the file
// browser's last folder and the font size. One small JSON file, written atomically.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"

namespace splinelab {

inline constexpr int kRememberedVersion = 1;
inline constexpr std::size_t kMaxRecentFiles = 10;

// The UI font's sizes (View > Font size); the size in pixels is uiFontPixels of it, times the monitor's scale.
enum class FontSize { Small, Medium, Large };
inline constexpr FontSize kAllFontSizes[] = {FontSize::Small, FontSize::Medium, FontSize::Large};
std::string_view fontSizeName(FontSize size);  // "small", "medium", "large"
float uiFontPixels(FontSize size);             // 13, 16, 20 at a content scale of 1

struct Remembered {
    std::vector<std::string> recent;  // absolute paths, most recent first, at most kMaxRecentFiles
    std::string folder;               // the file browser's last folder (absolute); empty: none yet
    FontSize fontSize = FontSize::Medium;
    bool operator==(const Remembered&) const = default;
};

// stateFolder() / "remembered.json"; empty when there is no state folder (then nothing is remembered).
std::filesystem::path rememberedFile();

// {"splinelab-remembered": 1, "recent": ["/a/b.json", ...], "folder": "/a", "font_size": "medium"}
std::string serializeRemembered(const Remembered& r);
// Reads what serializeRemembered writes. Whatever does not parse is forgotten, never refused: a damaged or
// foreign file gives the defaults; a bad entry (not an absolute path) is dropped, duplicates after the first
// dropped, the list cut at kMaxRecentFiles.
Remembered parseRemembered(std::string_view text);
Remembered readRemembered(const std::filesystem::path& file);  // a missing file: the defaults
// Creates the folder (mode 0700) and replaces the file atomically.
WriteResult writeRemembered(const std::filesystem::path& file, const Remembered& r);

// A document opened or saved: its absolute, normal path goes to the front (once), the list is cut at
// kMaxRecentFiles.
void noteRecentFile(Remembered& r, const std::string& path);

}  // namespace splinelab
