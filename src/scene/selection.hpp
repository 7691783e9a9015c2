// What the user has chosen in a document: the editor changes it, the renderer draws it highlighted.
#pragma once

#include <optional>
#include <vector>

#include "scene/point_ref.hpp"

namespace splinelab {

struct Selection {
    int curve = -1;                  // drawn wider; its construction alone is drawn when >= 0
    std::vector<PointRef> points;    // ringed
    std::optional<PointRef> hovered; // ringed lightly: what a click would pick
    bool operator==(const Selection&) const = default;
};

}  // namespace splinelab
