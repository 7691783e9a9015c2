// Writing a file so that readers see the old contents or the new, never half of either.
#pragma once

#include <functional>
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
// The same for bytes produced piece by piece (an export larger than memory should hold): produce hands each
// piece to its argument, which returns false once a write failed; path is replaced only when produce returns
// true and every piece was written.
using ByteSink = std::function<bool(std::string_view)>;
WriteResult writeFileAtomicStreamed(const std::string& path, const std::function<bool(const ByteSink&)>& produce);

#ifdef SPLINELAB_TEST_SEAMS
// Test builds only (issue 6: a failed save keeps the old file): compiled with SPLINELAB_TEST_SEAMS, as in
// splinelab-test and the test executables, never in the shipped splinelab. When the environment variable
// SPLINELAB_TEST_FAIL_WRITE is set, writeFileAtomic fails at one stage as the system would:
//   open:ERR        creating the temporary file fails        (e.g. open:EACCES: no permission)
//   write@N:ERR     the bytes after the first N fail to write (e.g. write@4096:ENOSPC: the disk fills up)
//   fsync:ERR, close:ERR, rename:ERR                          (e.g. rename:EXDEV)
// ERR is one of ENOSPC, EDQUOT, EACCES, EPERM, EROFS, EIO, EXDEV, ENOTDIR. A value that does not parse
// injects nothing. Read on every call, so a test may set and unset it between saves.
inline constexpr const char* kFailWriteEnv = "SPLINELAB_TEST_FAIL_WRITE";
#endif

}  // namespace splinelab
