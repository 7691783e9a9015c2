// The XDG state folder, one rule for every file the editor keeps.
#include "editor/files/state_folder.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include <sys/stat.h>

namespace splinelab {

std::filesystem::path stateFolder() {
    const char* state = std::getenv("XDG_STATE_HOME");
    if (state && *state && std::filesystem::path(state).is_absolute()) return std::filesystem::path(state) / "splinelab";
    const char* home = std::getenv("HOME");
    if (home && *home && std::filesystem::path(home).is_absolute())
        return std::filesystem::path(home) / ".local" / "state" / "splinelab";
    return {};
}

bool makePrivateFolder(const std::filesystem::path& folder, std::string& error) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) {
        error = "cannot create the folder " + folder.string() + ": " + ec.message();
        return false;
    }
    ::chmod(folder.c_str(), 0700);
    return true;
}

}  // namespace splinelab
