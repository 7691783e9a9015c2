// Lookup of the embedded assets through the index generated at configure time (see CMakeLists.txt).
#include "editor/tour/bundled.hpp"

#include <algorithm>
#include <span>

namespace splinelab {

namespace bundled {
struct Entry {
    std::string_view name, text;
};
std::span<const Entry> entries();  // generated: bundled_index.cpp
}  // namespace bundled

std::optional<std::string_view> bundledFile(std::string_view name) {
    for (const bundled::Entry& e : bundled::entries())
        if (e.name == name) return e.text;
    return std::nullopt;
}

std::vector<std::string_view> bundledFileNames() {
    std::vector<std::string_view> names;
    for (const bundled::Entry& e : bundled::entries()) names.push_back(e.name);
    std::sort(names.begin(), names.end());
    return names;
}

TourResult bundledTour() {
    const std::optional<std::string_view> text = bundledFile("tour.json");
    if (!text) return {{}, "this build has no bundled tour (assets/tour.json)"};
    return parseTour(*text, [](std::string_view name) { return bundledFile(name); });
}

}  // namespace splinelab
