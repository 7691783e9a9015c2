// A tiny stroke font for the grid's numbers, the points' names, the joints' continuity, the weights and the influence
// readout (digits, '-', '.', '+', '=', ',', ':', '[', ']', 'P', 'C', 'G' and the readout's lower-case letters): drawn
// with the renderer's own strokes, so labels need no texture and look the same headless and in the window.
#pragma once

#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

namespace splinelab {

// Polylines (pixels) of text whose top-left corner is at origin, glyphs heightPx tall (descenders of 'g' and 'p' a
// quarter below). Characters other than "0123456789-.+=,:[]PCG" and "acdefghilmnoprstuvw" are skipped with a space's
// advance.
std::vector<std::vector<glm::dvec2>> strokeText(std::string_view text, glm::dvec2 origin, double heightPx);
double strokeTextWidth(std::string_view text, double heightPx);

}  // namespace splinelab
