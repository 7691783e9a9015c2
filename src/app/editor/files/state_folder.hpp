// Where the editor keeps what is its own and not the user's documents: the XDG state folder.
#pragma once

#include <filesystem>
#include <string>

namespace splinelab {

// $XDG_STATE_HOME/splinelab, else $HOME/.local/state/splinelab (relative XDG values are ignored, as the XDG spec
// says); empty when neither is usable: then nothing is kept. Recovery copies live in its "recovery" folder, the
// remembered recent files and settings in its remembered.json.
std::filesystem::path stateFolder();

// Creates folder (and its parents) with mode 0700, as the state folder holds the user's work; false with the
// reason in error when it cannot.
bool makePrivateFolder(const std::filesystem::path& folder, std::string& error);

}  // namespace splinelab
