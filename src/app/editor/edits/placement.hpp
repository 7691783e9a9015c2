// Where a new curve goes: a free place in the view, so that it does not land on the curves already there.
#pragma once

#include <optional>
#include <span>

#include <glm/vec2.hpp>

#include "curves/curve.hpp"
#include "render/view_transform.hpp"

namespace splinelab {

// The centre (in pixels) of a footprint x footprint-pixel box, inside the image, that no visible curve, control
// polygon or point of curves touches (to within a cell of kPlacementCellPx); of all such places the one nearest the
// image's centre. nullopt when there is none.
inline constexpr double kPlacementCellPx = 16;
std::optional<glm::dvec2> emptyPlaceInView(std::span<const Curve> curves, const ViewTransform& view, glm::dvec2 footprint);

}  // namespace splinelab
