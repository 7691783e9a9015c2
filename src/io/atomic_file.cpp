// Atomic replacement of a file: temporary in the same folder (so rename stays on one file system), fsync, rename.
#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <algorithm>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace splinelab {
namespace {

std::string failure(const std::string& what, const std::string& path, int err) {
    return "cannot " + what + " " + path + ": " + std::strerror(err);
}

// The fault SPLINELAB_TEST_FAIL_WRITE asks for (see atomic_file.hpp); always nullopt in the shipped program,
// which is compiled without SPLINELAB_TEST_SEAMS and so never reads the variable.
struct InjectedFault {
    enum Stage { Open, Write, Fsync, Close, Rename } stage;
    std::size_t afterBytes = 0;  // Write: the bytes that are written before the failure
    int err = EIO;
};

std::optional<InjectedFault> injectedFault() {
#ifndef SPLINELAB_TEST_SEAMS
    return std::nullopt;
#else
    const char* env = std::getenv(kFailWriteEnv);
    if (!env || !*env) return std::nullopt;
    const std::string_view spec(env);
    const std::size_t colon = spec.rfind(':');
    if (colon == std::string_view::npos) return std::nullopt;
    const std::string_view stage = spec.substr(0, colon), errName = spec.substr(colon + 1);
    static const std::pair<const char*, int> kErrors[] = {{"ENOSPC", ENOSPC}, {"EDQUOT", EDQUOT}, {"EACCES", EACCES},
                                                          {"EPERM", EPERM},   {"EROFS", EROFS},   {"EIO", EIO},
                                                          {"EXDEV", EXDEV},   {"ENOTDIR", ENOTDIR}};
    InjectedFault f{InjectedFault::Open};
    bool known = false;
    for (const auto& [name, value] : kErrors)
        if (errName == name) f.err = value, known = true;
    if (!known) return std::nullopt;
    if (stage == "open") f.stage = InjectedFault::Open;
    else if (stage == "fsync") f.stage = InjectedFault::Fsync;
    else if (stage == "close") f.stage = InjectedFault::Close;
    else if (stage == "rename") f.stage = InjectedFault::Rename;
    else if (stage.substr(0, 6) == "write@" && stage.size() > 6 &&
             stage.substr(6).find_first_not_of("0123456789") == std::string_view::npos && stage.size() <= 6 + 18) {
        f.stage = InjectedFault::Write;
        f.afterBytes = std::strtoull(std::string(stage.substr(6)).c_str(), nullptr, 10);
    } else {
        return std::nullopt;
    }
    return f;
#endif
}

bool failsAt(const std::optional<InjectedFault>& f, InjectedFault::Stage stage) {
    if (!f || f->stage != stage) return false;
    errno = f->err;
    return true;
}

mode_t currentUmask() {
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
}

}  // namespace

WriteResult writeFileAtomic(const std::string& path, std::string_view bytes) {
    return writeFileAtomicStreamed(path, [bytes](const ByteSink& write) { return write(bytes); });
}

WriteResult writeFileAtomicStreamed(const std::string& path, const std::function<bool(const ByteSink&)>& produce) {
    WriteResult r;
    if (path.empty()) {
        r.error = "cannot write: empty file name";
        return r;
    }
    struct stat existing {};
    const bool exists = ::stat(path.c_str(), &existing) == 0;
    if (exists && S_ISDIR(existing.st_mode)) {
        r.error = "cannot write " + path + ": it is a folder";
        return r;
    }

    const std::filesystem::path target(path);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string tmpl = (folder / ('.' + target.filename().string() + ".tmp-XXXXXX")).string();
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    const std::optional<InjectedFault> fault = injectedFault();
    const int fd = failsAt(fault, InjectedFault::Open) ? -1 : ::mkstemp(name.data());
    if (fd < 0) {
        r.error = failure("write", path, errno);
        return r;
    }
    const std::string tmpPath(name.data());
    auto abandon = [&](const std::string& what, int err) {
        ::close(fd);
        ::unlink(tmpPath.c_str());
        r.error = failure(what, path, err);
        return r;
    };

    const mode_t mode = exists ? (existing.st_mode & 07777) : (0666 & ~currentUmask());
    if (::fchmod(fd, mode) != 0) return abandon("write", errno);

    // An injected write fault counts bytes over all pieces, as a disk that fills up would.
    const bool limited = fault && fault->stage == InjectedFault::Write;
    std::size_t writable = limited ? fault->afterBytes : 0;
    int writeError = 0;
    const ByteSink write = [&](std::string_view bytes) {
        const char* p = bytes.data();
        std::size_t left = bytes.size();
        while (left > 0 && writeError == 0) {
            if (limited && writable == 0) {
                writeError = fault->err;
                break;
            }
            const ssize_t n = ::write(fd, p, limited ? std::min(left, writable) : left);
            if (n < 0) {
                if (errno == EINTR) continue;
                writeError = errno;
                break;
            }
            p += n;
            left -= static_cast<std::size_t>(n);
            if (limited) writable -= static_cast<std::size_t>(n);
        }
        return writeError == 0;
    };
    const bool produced = produce(write);
    if (writeError != 0) return abandon("write", writeError);
    if (!produced) return abandon("write", EIO);
    if (failsAt(fault, InjectedFault::Fsync) || ::fsync(fd) != 0) return abandon("write", errno);
    if (failsAt(fault, InjectedFault::Close)) return abandon("write", errno);
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmpPath.c_str());
        r.error = failure("write", path, err);
        return r;
    }
    if (failsAt(fault, InjectedFault::Rename) || ::rename(tmpPath.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmpPath.c_str());
        r.error = failure("replace", path, err);
        return r;
    }
    // Make the rename itself durable; a failure here does not undo a write that has happened.
    if (const int dfd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY); dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
    }
    r.ok = true;
    return r;
}

}  // namespace splinelab
