// The desktop's file chooser as a child process: its command line, and a non-blocking poll of its answer.
#include "editor/files/desktop_chooser.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace splinelab {

namespace {

bool onPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string dirs = path;
    size_t from = 0;
    while (from <= dirs.size()) {
        const size_t to = std::min(dirs.find(':', from), dirs.size());
        const std::string dir = dirs.substr(from, to - from);
        if (!dir.empty() && ::access((std::filesystem::path(dir) / program).c_str(), X_OK) == 0) return true;
        from = to + 1;
    }
    return false;
}

std::string patterns(const ChooserRequest& r) {
    std::string out;
    for (const std::string& e : r.extensions) out += (out.empty() ? "*" : " *") + e;
    return out;
}

}  // namespace

std::optional<std::vector<std::string>> desktopChooserCommand(const ChooserRequest& r) {
    const char* choice = std::getenv("SPLINELAB_FILE_CHOOSER");
    const std::string want = choice ? choice : "";
    if (want == "builtin") return std::nullopt;
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if (!(x11 && *x11) && !(wayland && *wayland)) return std::nullopt;
    const std::string types = patterns(r);
    if ((want.empty() || want == "zenity") && onPath("zenity")) {
        std::vector<std::string> argv{"zenity", "--file-selection", "--title=" + r.title};
        if (!r.start.empty()) argv.push_back("--filename=" + r.start);
        if (r.save) {
            argv.push_back("--save");
            argv.push_back("--confirm-overwrite");
        }
        if (!types.empty()) argv.push_back("--file-filter=" + types);
        return argv;
    }
    if ((want.empty() || want == "kdialog") && onPath("kdialog")) {
        std::vector<std::string> argv{"kdialog", "--title", r.title, r.save ? "--getsavefilename" : "--getopenfilename",
                                      r.start.empty() ? "." : r.start};
        if (!types.empty()) argv.push_back(types);
        return argv;
    }
    return std::nullopt;
}

ChooserProcess::~ChooserProcess() { stop(); }

void ChooserProcess::stop() {
    if (pid_ > 0) {
        ::kill(pid_, SIGTERM);
        ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
    pid_ = -1;
    out_ = -1;
    text_.clear();
}

bool ChooserProcess::start(const std::vector<std::string>& argv, std::string& error) {
    stop();
    if (argv.empty()) {
        error = "no file chooser to run";
        return false;
    }
    int fds[2];
    if (::pipe(fds) != 0) {
        error = std::string("cannot make a pipe for the file chooser: ") + std::strerror(errno);
        return false;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = -1;
    const int rc = ::posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (rc != 0) {
        ::close(fds[0]);
        error = "cannot run " + argv[0] + ": " + std::strerror(rc);
        return false;
    }
    ::fcntl(fds[0], F_SETFL, ::fcntl(fds[0], F_GETFL) | O_NONBLOCK);
    ::fcntl(fds[0], F_SETFD, FD_CLOEXEC);
    pid_ = pid;
    out_ = fds[0];
    return true;
}

std::optional<ChooserResult> ChooserProcess::poll() {
    if (pid_ <= 0) return std::nullopt;
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(out_, buf, sizeof buf);
        if (n > 0) {
            if (text_.size() < 65536) text_.append(buf, static_cast<size_t>(n));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        break;  // EAGAIN: nothing more now; 0: the chooser closed its output
    }
    int status = 0;
    const pid_t done = ::waitpid(pid_, &status, WNOHANG);
    if (done == 0) return std::nullopt;  // still open
    for (ssize_t n; (n = ::read(out_, buf, sizeof buf)) > 0;) text_.append(buf, static_cast<size_t>(n));
    const std::string name = "the file chooser";
    ChooserResult r;
    while (!text_.empty() && (text_.back() == '\n' || text_.back() == '\r')) text_.pop_back();
    if (done < 0) {
        r.error = name + " could not be waited for";
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !text_.empty()) {
        r.outcome = ChooserResult::Outcome::Chosen;
        r.path = text_;
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 1) {
        r.outcome = ChooserResult::Outcome::Cancelled;
    } else {
        r.error = name + (WIFEXITED(status) ? " ended with status " + std::to_string(WEXITSTATUS(status)) : " was killed");
    }
    pid_ = -1;
    stop();
    return r;
}

}  // namespace splinelab
