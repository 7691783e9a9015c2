// A string as a JSON string literal (quoted, escaped; invalid UTF-8 replaced), for the hand-written JSON outputs.
#pragma once

#include <string>

namespace splinelab {

void appendJsonString(std::string& out, const std::string& s);

}  // namespace splinelab
