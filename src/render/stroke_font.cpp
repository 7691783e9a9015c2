// Glyph outlines of the stroke font (grid numbers, point names, continuity badges, weights), on a 0.6 x 1 cell (y down), and their layout.
#include "render/stroke_font.hpp"


namespace splinelab {

namespace {

using Stroke = std::vector<glm::dvec2>;
using Glyph = std::vector<Stroke>;

constexpr double kAdvance = 0.8;  // cell width 0.6 plus spacing, in heights

Glyph glyphFor(char ch) {
    switch (ch) {
    case '0': return {{{0.1, 0}, {0.5, 0}, {0.6, 0.1}, {0.6, 0.9}, {0.5, 1}, {0.1, 1}, {0, 0.9}, {0, 0.1}, {0.1, 0}}};
    case '1': return {{{0.12, 0.2}, {0.35, 0}, {0.35, 1}}, {{0.1, 1}, {0.6, 1}}};
    case '2': return {{{0, 0.15}, {0.1, 0}, {0.5, 0}, {0.6, 0.1}, {0.6, 0.4}, {0, 1}, {0.6, 1}}};
    case '3': return {{{0, 0}, {0.6, 0}, {0.3, 0.4}, {0.5, 0.43}, {0.6, 0.55}, {0.6, 0.9}, {0.5, 1}, {0.1, 1}, {0, 0.9}}};
    case '4': return {{{0.45, 1}, {0.45, 0}, {0, 0.7}, {0.6, 0.7}}};
    case '5': return {{{0.6, 0}, {0, 0}, {0, 0.45}, {0.45, 0.42}, {0.6, 0.55}, {0.6, 0.9}, {0.5, 1}, {0.1, 1}, {0, 0.9}}};
    case '6': return {{{0.55, 0}, {0.25, 0}, {0, 0.3}, {0, 0.9}, {0.1, 1}, {0.5, 1}, {0.6, 0.9}, {0.6, 0.6}, {0.5, 0.5}, {0.1, 0.5}, {0, 0.6}}};
    case '7': return {{{0, 0}, {0.6, 0}, {0.2, 1}}};
    case '8': return {{{0.1, 0}, {0.5, 0}, {0.6, 0.1}, {0.6, 0.4}, {0.5, 0.5}, {0.1, 0.5}, {0, 0.4}, {0, 0.1}, {0.1, 0}},
                      {{0.1, 0.5}, {0, 0.6}, {0, 0.9}, {0.1, 1}, {0.5, 1}, {0.6, 0.9}, {0.6, 0.6}, {0.5, 0.5}}};
    case '9': return {{{0.6, 0.4}, {0.5, 0.5}, {0.1, 0.5}, {0, 0.4}, {0, 0.1}, {0.1, 0}, {0.5, 0}, {0.6, 0.1}, {0.6, 0.7}, {0.35, 1}, {0.05, 1}}};
    case '-': return {{{0.1, 0.55}, {0.5, 0.55}}};
    case '=': return {{{0.05, 0.42}, {0.55, 0.42}}, {{0.05, 0.68}, {0.55, 0.68}}};
    case '+': return {{{0.05, 0.55}, {0.55, 0.55}}, {{0.3, 0.3}, {0.3, 0.8}}};
    case '.': return {{{0.28, 0.95}, {0.32, 0.95}}};
    case 'P': return {{{0, 1}, {0, 0}, {0.48, 0}, {0.6, 0.12}, {0.6, 0.38}, {0.48, 0.5}, {0, 0.5}}};
    case 'C': return {{{0.6, 0.12}, {0.48, 0}, {0.12, 0}, {0, 0.12}, {0, 0.88}, {0.12, 1}, {0.48, 1}, {0.6, 0.88}}};
    case 'G': return {{{0.6, 0.12}, {0.48, 0}, {0.12, 0}, {0, 0.12}, {0, 0.88}, {0.12, 1}, {0.48, 1}, {0.6, 0.88},
                       {0.6, 0.58}, {0.32, 0.58}}};
    case 'e': return {{{0.05, 0.75}, {0.55, 0.75}, {0.55, 0.6}, {0.45, 0.5}, {0.15, 0.5}, {0.05, 0.6}, {0.05, 0.9}, {0.15, 1}, {0.5, 1}}};
    case 'w': return {{{0, 0.5}, {0.15, 1}, {0.3, 0.62}, {0.45, 1}, {0.6, 0.5}}};
    default: return {};
    }
}

}  // namespace

std::vector<std::vector<glm::dvec2>> strokeText(std::string_view text, glm::dvec2 origin, double heightPx) {
    std::vector<std::vector<glm::dvec2>> out;
    double x = origin.x;
    for (char ch : text) {
        for (const Stroke& s : glyphFor(ch)) {
            std::vector<glm::dvec2>& line = out.emplace_back();
            for (const glm::dvec2& p : s) line.push_back({x + p.x * heightPx, origin.y + p.y * heightPx});
        }
        x += kAdvance * heightPx;
    }
    return out;
}

double strokeTextWidth(std::string_view text, double heightPx) {
    return text.empty() ? 0 : (kAdvance * (text.size() - 1) + 0.6) * heightPx;
}

}  // namespace splinelab
