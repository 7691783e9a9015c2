// Layer names as the command line and the editor's toggles spell them.
#include "render/scene_style.hpp"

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

}  // namespace splinelab
