// Writing a file so that readers see the old contents or the new, never half of either.
#pragma once

#include <string>
#include <string_view>

namespace splinelab {

struct WriteResult {
    bool ok = false;
    std::string error;  // "cannot write out.svg: Permission denied"; empty when ok
};

// Writes bytes to a temporary file in path's folder, flushes and fsyncs it, then renames it over path
// (and fsyncs the folder). On any failure the temporary file is removed and path is left as it was.
// A new file gets mode 0666 minus the umask; an existing file keeps its mode.
WriteResult writeFileAtomic(const std::string& path, std::string_view bytes);

}  // namespace splinelab
