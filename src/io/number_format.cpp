// Shortest round-trip formatting of doubles with std::to_chars (no locale, no printf precision games).
#include "io/number_format.hpp"

#include <charconv>
#include <cmath>

namespace splinelab {

void appendShortest(std::string& out, double v) {
    if (std::isnan(v)) {
        out += "nan";
        return;
    }
    if (std::isinf(v)) {
        out += v < 0 ? "-inf" : "inf";
        return;
    }
    char buf[32];  // the shortest form of any double fits in 24 characters
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, res.ptr);
}

std::string formatShortest(double v) {
    std::string s;
    appendShortest(s, v);
    return s;
}

}  // namespace splinelab
