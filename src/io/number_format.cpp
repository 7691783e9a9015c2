// Shortest round-trip formatting of doubles with std::to_chars (no locale, no printf precision games).
#include "io/number_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace splinelab {

char* writeShortest(char* first, double v) {
    if (std::isnan(v)) return std::copy_n("nan", 3, first);
    if (std::isinf(v)) return v < 0 ? std::copy_n("-inf", 4, first) : std::copy_n("inf", 3, first);
    return std::to_chars(first, first + kMaxShortestChars, v).ptr;
}

void appendShortest(std::string& out, double v) {
    char buf[kMaxShortestChars];
    out.append(buf, writeShortest(buf, v));
}

std::string formatShortest(double v) {
    std::string s;
    appendShortest(s, v);
    return s;
}

std::string formatForReading(double v, double scale, int significant) {
    if (!std::isfinite(v)) return formatShortest(v);
    significant = std::clamp(significant, 1, 17);
    scale = std::abs(scale);
    if (!std::isfinite(scale) || !(scale > 0)) scale = std::abs(v);
    char buf[64];
    if (scale == 0) return "0";
    const int magnitude = static_cast<int>(std::floor(std::log10(scale)));
    if (magnitude >= 7 || magnitude < -9) {
        if (std::abs(v) < scale * std::pow(10.0, -significant)) return "0";
        std::snprintf(buf, sizeof buf, "%.*g", significant, v);
        return buf;
    }
    const int decimals = std::max(0, significant - 1 - magnitude);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

}  // namespace splinelab
