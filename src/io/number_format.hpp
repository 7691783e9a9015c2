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

// A number for a person to read beside others of magnitude `scale` (a table's largest entry, a curve's size):
// `significant` digits of scale, so that every entry of the table has the same last decimal place, trailing zeros
// dropped, and whatever rounds to zero there written "0" (never "-0" nor rounding noise such as -2.132e-14).
// 0.1 + 0.2 at scale 1 reads "0.3"; 1234.5678 at scale 1000 reads "1235"; beyond 1e7 or below 1e-9 (or a scale of
// 0) the magnitude decides, in %g form. Non-finite values as formatShortest.
std::string formatForReading(double v, double scale, int significant = 4);

}  // namespace splinelab
