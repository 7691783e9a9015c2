// The built-in file browser's listing and navigation: std::filesystem with error codes, never an exception.
#include "editor/files/file_browser.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <system_error>

namespace splinelab {

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool byName(const std::string& a, const std::string& b) {
    const std::string la = lower(a), lb = lower(b);
    return la != lb ? la < lb : a < b;
}

std::filesystem::path normalAbsolute(const std::filesystem::path& p) {
    std::error_code ec;
    std::filesystem::path a = std::filesystem::absolute(p, ec);
    if (ec) a = p;
    a = a.lexically_normal();
    // "/a/b/" normalises to "/a/b/": drop the empty last element, but keep the root itself.
    if (a.has_relative_path() && a.filename().empty()) a = a.parent_path();
    return a;
}

bool isFolder(const std::filesystem::path& p) {
    std::error_code ec;
    return std::filesystem::is_directory(p, ec);
}

}  // namespace

FolderListing listFolder(const std::filesystem::path& folder, const std::vector<std::string>& extensions) {
    FolderListing out;
    out.folder = normalAbsolute(folder);
    std::vector<std::string> wanted;
    for (const std::string& e : extensions) wanted.push_back(lower(e));
    std::error_code ec;
    std::filesystem::directory_iterator it(out.folder, std::filesystem::directory_options::skip_permission_denied, ec);
    if (ec) {
        out.error = "cannot read " + out.folder.string() + ": " + ec.message();
        return out;
    }
    for (const std::filesystem::directory_iterator end; it != end; it.increment(ec)) {
        if (ec) {
            out.error = "cannot read all of " + out.folder.string() + ": " + ec.message();
            break;
        }
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code typeError;
        if (it->is_directory(typeError)) {  // follows symbolic links: a link to a folder is a folder
            out.folders.push_back(name);
            continue;
        }
        if (!it->is_regular_file(typeError)) continue;  // sockets, broken links
        const std::string ext = lower(it->path().extension().string());
        if (wanted.empty() || std::find(wanted.begin(), wanted.end(), ext) != wanted.end()) out.files.push_back(name);
    }
    std::sort(out.folders.begin(), out.folders.end(), byName);
    std::sort(out.files.begin(), out.files.end(), byName);
    return out;
}

std::filesystem::path homeFolder() {
    const char* home = std::getenv("HOME");
    if (home && *home && std::filesystem::path(home).is_absolute()) return normalAbsolute(home);
    return "/";
}

TypedPath interpretTypedPath(const std::string& typed, const std::filesystem::path& folder, const std::string& defaultExtension) {
    std::string text = typed;
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    size_t start = 0;
    while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start]))) ++start;
    text = text.substr(start);
    if (text.empty()) return {};
    std::filesystem::path p;
    if (text == "~") p = homeFolder();
    else if (text.rfind("~/", 0) == 0) p = homeFolder() / text.substr(2);
    else p = std::filesystem::path(text).is_absolute() ? std::filesystem::path(text) : folder / text;
    const bool endsWithSlash = text.back() == '/';
    p = normalAbsolute(p);
    if (isFolder(p) || endsWithSlash) return {TypedPath::Kind::Folder, p};
    if (!defaultExtension.empty() && p.extension().empty()) p += defaultExtension;
    return {TypedPath::Kind::File, p};
}

void FileBrowser::start(const std::filesystem::path& where, bool forSaving, std::vector<std::string> types) {
    saving = forSaving;
    extensions = std::move(types);
    message.clear();
    name.clear();
    std::filesystem::path at = where.empty() ? std::filesystem::path() : normalAbsolute(where);
    if (!at.empty() && !isFolder(at)) {  // a file's path: its folder, its name in the field
        name = at.filename().string();
        at = at.parent_path();
    }
    if (at.empty() || !isFolder(at)) at = homeFolder();
    go(at);
}

void FileBrowser::go(const std::filesystem::path& to) {
    folder = normalAbsolute(to);
    listing = listFolder(folder, extensions);
}

void FileBrowser::enter(const std::string& subfolder) {
    message.clear();
    go(folder / subfolder);
}

void FileBrowser::up() {
    message.clear();
    if (folder.has_parent_path() && folder.parent_path() != folder) go(folder.parent_path());
}

void FileBrowser::home() {
    message.clear();
    go(homeFolder());
}

std::optional<std::filesystem::path> FileBrowser::accept() {
    message.clear();
    const TypedPath t = interpretTypedPath(name, folder, saving && !extensions.empty() ? extensions.front() : "");
    switch (t.kind) {
        case TypedPath::Kind::Empty:
            message = saving ? "type a file name" : "choose a file, or type its path";
            return std::nullopt;
        case TypedPath::Kind::Folder:
            go(t.path);
            name.clear();
            if (!listing.error.empty()) message = listing.error;
            return std::nullopt;
        case TypedPath::Kind::File: break;
    }
    std::error_code ec;
    if (!saving && !std::filesystem::exists(t.path, ec)) {
        message = "there is no file " + t.path.string();
        return std::nullopt;
    }
    if (saving && !isFolder(t.path.parent_path())) {
        message = "there is no folder " + t.path.parent_path().string();
        return std::nullopt;
    }
    return t.path;
}

}  // namespace splinelab
