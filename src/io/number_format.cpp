// Shortest round-trip formatting of doubles with std::to_chars (no locale, no printf precision games).
#include "io/number_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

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

}  // namespace splinelab
