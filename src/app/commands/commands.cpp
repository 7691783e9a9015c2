// What every command shares: how a failure is reported on the command line, and which curve --curve names.
#include "commands/commands.hpp"

#include <charconv>
#include <cstdio>

#include "io/message_text.hpp"

namespace splinelab {

CurvePick pickCurve(const Document& doc, const std::string& which) {
    for (size_t i = 0; i < doc.curves.size(); ++i)
        if (doc.curves[i].name == which) return {i, {}};
    size_t index = 0;
    const auto [end, ec] = std::from_chars(which.data(), which.data() + which.size(), index);
    if (ec == std::errc() && end == which.data() + which.size() && index < doc.curves.size()) return {index, {}};
    const size_t n = doc.curves.size();
    return {std::nullopt, "--curve " + printableInMessage(which) + ": no curve has that name" +
                              (n == 0 ? std::string(", and the document has no curves")
                                      : ", and it is not an index from 0 to " + std::to_string(n - 1))};
}

void reportError(const std::string& message) {
    std::string line = message;
    for (char& ch : line)
        if (ch == '\n' || ch == '\r') ch = ' ';
    std::fprintf(stderr, "splinelab: %s\n", line.c_str());
}

}  // namespace splinelab
