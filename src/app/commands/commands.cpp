// What every command shares: how a failure is reported on the command line.
#include "commands/commands.hpp"

#include <cstdio>

namespace splinelab {

void reportError(const std::string& message) {
    std::string line = message;
    for (char& ch : line)
        if (ch == '\n' || ch == '\r') ch = ' ';
    std::fprintf(stderr, "splinelab: %s\n", line.c_str());
}

}  // namespace splinelab
