// The remembered recent files, last folder and font size: the recent list's rules (the file's JSON: io/remembered_file.hpp).
#include "editor/files/remembered.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "editor/files/recovery.hpp"
#include "editor/files/state_folder.hpp"
#include "io/remembered_file.hpp"

namespace splinelab {

std::string_view fontSizeName(FontSize size) {
    switch (size) {
        case FontSize::Small: return "small";
        case FontSize::Medium: return "medium";
        case FontSize::Large: return "large";
    }
    return "medium";
}

float uiFontPixels(FontSize size) {
    switch (size) {
        case FontSize::Small: return 13;
        case FontSize::Medium: return 16;
        case FontSize::Large: return 20;
    }
    return 16;
}

std::filesystem::path rememberedFile() {
    const std::filesystem::path state = stateFolder();
    return state.empty() ? state : state / "remembered.json";
}

std::string serializeRemembered(const Remembered& r) {
    return writeRememberedJson({r.recent, r.folder, std::string(fontSizeName(r.fontSize))}, kRememberedVersion);
}

Remembered parseRemembered(std::string_view text) {
    Remembered r;
    const std::optional<RememberedFields> fields = readRememberedJson(text, kRememberedVersion);
    if (!fields) return r;
    for (const std::string& path : fields->recent) {
        if (!std::filesystem::path(path).is_absolute()) continue;
        if (std::find(r.recent.begin(), r.recent.end(), path) != r.recent.end()) continue;
        if (r.recent.size() < kMaxRecentFiles) r.recent.push_back(path);
    }
    if (std::filesystem::path(fields->folder).is_absolute()) r.folder = fields->folder;
    for (FontSize s : kAllFontSizes)
        if (fields->fontSize == fontSizeName(s)) r.fontSize = s;
    return r;
}

Remembered readRemembered(const std::filesystem::path& file) {
    if (file.empty()) return {};
    std::ifstream in(file, std::ios::binary);
    if (!in) return {};
    std::ostringstream text;
    text << in.rdbuf();
    return parseRemembered(text.str());
}

WriteResult writeRemembered(const std::filesystem::path& file, const Remembered& r) {
    if (file.empty()) return {false, "nothing is remembered: neither XDG_STATE_HOME nor HOME is set"};
    std::string error;
    if (!makePrivateFolder(file.parent_path(), error)) return {false, error};
    return writeFileAtomic(file.string(), serializeRemembered(r));
}

void noteRecentFile(Remembered& r, const std::string& path) {
    if (path.empty()) return;
    const std::string absolute = absoluteDocumentPath(path);
    r.recent.erase(std::remove(r.recent.begin(), r.recent.end(), absolute), r.recent.end());
    r.recent.insert(r.recent.begin(), absolute);
    if (r.recent.size() > kMaxRecentFiles) r.recent.resize(kMaxRecentFiles);
}

}  // namespace splinelab
