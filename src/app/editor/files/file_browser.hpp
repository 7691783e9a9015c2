// The built-in file browser's logic, without Dear ImGui: a folder's listing (subfolders, and files of the wanted
// types), moving between folders, and what a typed path means. The file dialogs draw it (file_dialogs.cpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace splinelab {

struct FolderListing {
    std::filesystem::path folder;       // absolute, lexically normal
    std::vector<std::string> folders;   // names of the subfolders, sorted
    std::vector<std::string> files;     // names of the files of the wanted types, sorted
    std::string error;                  // "cannot read /root: Permission denied"; empty when it was read
};

// The subfolders and the files whose extension is one of extensions (".json"; compared without case; an empty
// list takes every file) of folder, each sorted by name without case (ties bytewise). Names starting with '.'
// are left out (hidden). An unreadable or missing folder gives the message and empty lists; never throws.
FolderListing listFolder(const std::filesystem::path& folder, const std::vector<std::string>& extensions);

// The user's home folder ($HOME when absolute), else the root.
std::filesystem::path homeFolder();

// What the browser's name field means, typed and accepted (Enter or the dialog's button).
struct TypedPath {
    enum class Kind { Folder, File, Empty } kind = Kind::Empty;
    std::filesystem::path path;  // absolute: the folder to show, or the file chosen
};
// "~" and "~/..." are the home folder; a relative path is taken from folder. An existing folder is a Folder (the
// browser goes there); anything else is a File. For saving (defaultExtension not empty), a file name without an
// extension gets defaultExtension (".json").
TypedPath interpretTypedPath(const std::string& typed, const std::filesystem::path& folder,
                             const std::string& defaultExtension = "");

// One browser: which folder it shows, its listing, the name field. Open, Save as and Export each fill it
// with their types.
struct FileBrowser {
    bool saving = false;                  // Save as, Export: the name may be a new file
    std::vector<std::string> extensions;  // the types shown (".json"); the first is a saved name's default
    std::filesystem::path folder;
    FolderListing listing;
    std::string name;                     // the name field: a file name, or any path typed
    std::string message;                  // what the last accept said (a missing file, ...)

    // Shows folder (a file's path: its folder, and its name in the field; empty or unreadable: the home folder).
    void start(const std::filesystem::path& where, bool forSaving, std::vector<std::string> types);
    void go(const std::filesystem::path& to);  // another folder (absolute), listed again
    void enter(const std::string& subfolder);
    void up();
    void home();
    void refresh() { go(folder); }
    // The name field accepted: a folder is entered (nullopt); a file is the answer. For opening, a file that is
    // not there is refused with a message (nullopt).
    std::optional<std::filesystem::path> accept();
    // A file of the listing was chosen (clicked twice): its path.
    std::filesystem::path fileIn(const std::string& file) const { return folder / file; }
};

}  // namespace splinelab
