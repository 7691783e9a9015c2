// The shared option checks: sizes, positive numbers, numbers in a range (see options.hpp).
#include "commands/options.hpp"

#include <cmath>
#include <cstdlib>
#include <exception>
#include <stdexcept>

#include "io/number_format.hpp"

namespace splinelab {

Parsed<glm::ivec2> parseSize(std::string_view text, int maxSide) {
    // At most five digits a side, so that the number is read without overflow before its range is checked.
    auto side = [](std::string_view digits) -> int {
        if (digits.empty() || digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string_view::npos)
            return -1;
        return std::atoi(std::string(digits).c_str());
    };
    const std::size_t x = text.find('x');
    const int w = x == std::string_view::npos ? -1 : side(text.substr(0, x));
    const int h = x == std::string_view::npos ? -1 : side(text.substr(x + 1));
    if (w < 1 || h < 1 || w > maxSide || h > maxSide)
        return {std::nullopt, "expected WxH with W and H in 1.." + std::to_string(maxSide) + ", got '" +
                                  std::string(text) + "'"};
    return {glm::ivec2(w, h), {}};
}

std::string formatSize(glm::ivec2 size) { return std::to_string(size.x) + "x" + std::to_string(size.y); }

CLI::Option* addSizeOption(CLI::App& app, const std::string& name, glm::ivec2& size, int maxSide,
                           const std::string& description) {
    CLI::Option* option = addParsedOption<glm::ivec2>(
        app, name, size, [maxSide](const std::string& text) { return parseSize(text, maxSide); }, description, "WxH");
    option->default_str(formatSize(size));
    return option;
}

CLI::Validator positiveNumber(const std::string& what, const std::string& description) {
    return CLI::Validator(
        [what](std::string& text) -> std::string {
            double v = 0;
            try {
                std::size_t used = 0;
                v = std::stod(text, &used);
                if (used != text.size()) return what + " must be a number, got " + text;
            } catch (const std::out_of_range&) {  // beyond a double's range (1e400): a number, but not finite
                return what + " must be a finite number > 0, got " + text;
            } catch (const std::exception&) {
                return what + " must be a number, got " + text;
            }
            if (!std::isfinite(v) || !(v > 0)) return what + " must be a finite number > 0, got " + text;
            return {};
        },
        description);
}

CLI::Validator numberIn(const std::string& what, double lo, double hi) {
    const std::string range = '[' + formatShortest(lo) + ", " + formatShortest(hi) + "]";
    return CLI::Validator(
        [what, lo, hi, range](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !(v >= lo && v <= hi))
                return what + " must be in " + range + ", got '" + text + "'";
            return {};
        },
        "in " + range);
}

}  // namespace splinelab
