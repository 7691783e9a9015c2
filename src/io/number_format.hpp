// Numbers written as text that read back to the same double: the shortest round-trip form (std::to_chars).
#pragma once

#include <string>

namespace splinelab {

// Shortest decimal text that strtod/from_chars reads back bit-exactly ("0.1", "100", "1e+100", "-0").
// Non-finite values, which no text format here can carry, come out as "nan", "inf" or "-inf".
std::string formatShortest(double v);
void appendShortest(std::string& out, double v);  // the same, appended

// The same text written at first, which must have room for kMaxShortestChars; returns the end of the text.
inline constexpr std::size_t kMaxShortestChars = 24;  // "-2.2250738585072014e-308"
char* writeShortest(char* first, double v);

}  // namespace splinelab
