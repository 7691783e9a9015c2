// The documents built into the executable (assets/tour.json and assets/lecture/*.json), so the editor
// opens its tour from any folder.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "editor/tour/tour.hpp"

namespace splinelab {

// A bundled file's text by its path under assets/, e.g. "lecture/07-de-casteljau.json"; nullopt if absent.
std::optional<std::string_view> bundledFile(std::string_view name);
std::vector<std::string_view> bundledFileNames();  // every bundled path, sorted
TourResult bundledTour();                          // assets/tour.json with its documents

}  // namespace splinelab
