// The remembered recent files, last folder and font size: their file format and the recent list's rules.
#include "editor/remembered.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "editor/recovery.hpp"
#include "editor/state_folder.hpp"
#include "io/bounded_json.hpp"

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
    nlohmann::ordered_json j;
    j["splinelab-remembered"] = kRememberedVersion;
    j["recent"] = r.recent;
    j["folder"] = r.folder;
    j["font_size"] = std::string(fontSizeName(r.fontSize));
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

Remembered parseRemembered(std::string_view text) {
    Remembered r;
    const BoundedJsonResult parsed = parseBoundedJson(text, 4);
    if (!parsed.value || !parsed.value->is_object()) return r;
    const nlohmann::json& j = *parsed.value;
    const auto version = j.find("splinelab-remembered");
    if (version == j.end() || !version->is_number_integer() || version->get<long long>() != kRememberedVersion) return r;
    if (const auto recent = j.find("recent"); recent != j.end() && recent->is_array())
        for (const nlohmann::json& e : *recent) {
            if (!e.is_string()) continue;
            const std::string path = e.get<std::string>();
            if (!std::filesystem::path(path).is_absolute()) continue;
            if (std::find(r.recent.begin(), r.recent.end(), path) != r.recent.end()) continue;
            if (r.recent.size() < kMaxRecentFiles) r.recent.push_back(path);
        }
    if (const auto folder = j.find("folder"); folder != j.end() && folder->is_string()) {
        const std::string f = folder->get<std::string>();
        if (std::filesystem::path(f).is_absolute()) r.folder = f;
    }
    if (const auto size = j.find("font_size"); size != j.end() && size->is_string())
        for (FontSize s : kAllFontSizes)
            if (size->get<std::string>() == fontSizeName(s)) r.fontSize = s;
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
