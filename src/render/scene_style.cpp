// Layer names as the command line and the editor's toggles spell them.
#include "render/scene_style.hpp"

#include <iterator>

namespace splinelab {

namespace {

const LayerField kLayerFields[] = {
    {"curve", &Layers::curve},   {"points", &Layers::points}, {"polygon", &Layers::polygon},
    {"construction", &Layers::construction}, {"tangents", &Layers::tangents}, {"grid", &Layers::grid},
    {"labels", &Layers::labels}, {"comb", &Layers::comb},     {"badges", &Layers::badges},
    {"weights", &Layers::weights}, {"influence", &Layers::influence},
    {"bounds", &Layers::bounds}, {"extrema", &Layers::extrema}, {"inflections", &Layers::inflections},
};
// A layer added to Layers and not listed here would be missing from the command line and the View menu.
static_assert(sizeof(Layers) == std::size(kLayerFields) * sizeof(bool), "every layer of Layers is in kLayerFields");

}  // namespace

std::span<const LayerField> layerFields() { return kLayerFields; }

bool setLayerByName(Layers& layers, std::string_view name, bool on) {
    for (const LayerField& f : kLayerFields)
        if (f.name == name) {
            layers.*f.member = on;
            return true;
        }
    return false;
}

}  // namespace splinelab
