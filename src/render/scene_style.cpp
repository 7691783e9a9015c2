// Layer names as the command line and the editor's toggles spell them.
#include "render/scene_style.hpp"

#include <algorithm>
#include <cmath>

namespace splinelab {

bool setLayerByName(Layers& layers, std::string_view name, bool on) {
    bool* layer = name == "curve"          ? &layers.curve
                  : name == "points"       ? &layers.points
                  : name == "polygon"      ? &layers.polygon
                  : name == "construction" ? &layers.construction
                  : name == "tangents"     ? &layers.tangents
                  : name == "grid"         ? &layers.grid
                  : name == "labels"       ? &layers.labels
                  : name == "comb"         ? &layers.comb
                  : name == "badges"       ? &layers.badges
                                           : nullptr;
    if (!layer) return false;
    *layer = on;
    return true;
}

double defaultCombScale(const Box2& view) {
    const double side = std::min(view.max.x - view.min.x, view.max.y - view.min.y) / 8;
    return side > 0 && std::isfinite(side) ? side * side : 1.0;
}

}  // namespace splinelab
