// The built-in file browser: a folder's listing (sorted, filtered by type, hidden files hidden, unreadable folders
// a message), moving between folders, and what a typed path means.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <unistd.h>

#include "editor/files/file_browser.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p) { std::ofstream(p) << "{}"; }

// A folder: b.json, A.JSON, c.json, notes.txt, .hidden.json, and the folders Zeta, alpha, .git.
fs::path sampleFolder() {
    const fs::path dir = test::tempDir("browser");
    for (const char* f : {"b.json", "A.JSON", "c.json", "notes.txt", ".hidden.json"}) touch(dir / f);
    for (const char* d : {"Zeta", "alpha", ".git"}) fs::create_directory(dir / d);
    return dir;
}

TEST(FileBrowser, ListsFoldersAndTheWantedTypesSortedWithoutHiddenOnes) {
    const fs::path dir = sampleFolder();
    const FolderListing l = listFolder(dir, {".json"});
    EXPECT_TRUE(l.error.empty()) << l.error;
    EXPECT_EQ(l.folders, (std::vector<std::string>{"alpha", "Zeta"}));  // by name, case aside
    EXPECT_EQ(l.files, (std::vector<std::string>{"A.JSON", "b.json", "c.json"}));  // the extension's case aside
    EXPECT_EQ(listFolder(dir, {".txt"}).files, (std::vector<std::string>{"notes.txt"}));
    EXPECT_EQ(listFolder(dir, {".svg"}).files, (std::vector<std::string>{}));
    EXPECT_EQ(listFolder(dir, {}).files.size(), 4u);  // no filter: every file but the hidden one
    fs::remove_all(dir);
}

TEST(FileBrowser, AnUnreadableOrMissingFolderIsAMessageNotACrash) {
    const fs::path dir = test::tempDir("browser-missing");
    const FolderListing missing = listFolder(dir / "nowhere", {".json"});
    EXPECT_NE(missing.error.find("cannot read " + (dir / "nowhere").string()), std::string::npos) << missing.error;
    EXPECT_TRUE(missing.folders.empty() && missing.files.empty());
    if (::geteuid() != 0) {  // root reads any folder
        fs::create_directory(dir / "locked");
        touch(dir / "locked" / "x.json");
        fs::permissions(dir / "locked", fs::perms::none);
        const FolderListing locked = listFolder(dir / "locked", {".json"});
        EXPECT_NE(locked.error.find("Permission denied"), std::string::npos) << locked.error;
        EXPECT_TRUE(locked.files.empty());
        FileBrowser b;
        b.start(dir, false, {".json"});
        b.enter("locked");  // the browser shows the message and stays usable
        EXPECT_FALSE(b.listing.error.empty());
        b.up();
        EXPECT_EQ(b.folder, dir);
        fs::permissions(dir / "locked", fs::perms::owner_all);
    }
    fs::remove_all(dir);
}

TEST(FileBrowser, TypedPathsAreFoldersOrFilesFromTheShownFolder) {
    const fs::path dir = sampleFolder();
    EXPECT_EQ(interpretTypedPath("", dir).kind, TypedPath::Kind::Empty);
    EXPECT_EQ(interpretTypedPath("  ", dir).kind, TypedPath::Kind::Empty);
    TypedPath t = interpretTypedPath("alpha", dir);
    EXPECT_EQ(t.kind, TypedPath::Kind::Folder);
    EXPECT_EQ(t.path, dir / "alpha");
    t = interpretTypedPath("alpha/../b.json", dir);
    EXPECT_EQ(t.kind, TypedPath::Kind::File);
    EXPECT_EQ(t.path, dir / "b.json");
    t = interpretTypedPath((dir / "c.json").string(), "/");  // an absolute path, from anywhere
    EXPECT_EQ(t.path, dir / "c.json");
    EXPECT_EQ(interpretTypedPath("new", dir, ".json").path, dir / "new.json");  // saving: the type's extension
    EXPECT_EQ(interpretTypedPath("new.csv", dir, ".json").path, dir / "new.csv");
    EXPECT_EQ(interpretTypedPath("new", dir).path, dir / "new");
    {
        const test::ScopedEnv home("HOME", dir.c_str());
        EXPECT_EQ(interpretTypedPath("~", "/").path, dir);
        EXPECT_EQ(interpretTypedPath("~/b.json", "/").path, dir / "b.json");
    }
    fs::remove_all(dir);
}

TEST(FileBrowser, NavigatesAndAcceptsWhatIsTyped) {
    const fs::path dir = sampleFolder();
    touch(dir / "alpha" / "inside.json");
    FileBrowser b;
    b.start(dir / "b.json", false, {".json"});  // a file: its folder, its name in the field
    EXPECT_EQ(b.folder, dir);
    EXPECT_EQ(b.name, "b.json");
    b.enter("alpha");
    EXPECT_EQ(b.folder, dir / "alpha");
    EXPECT_EQ(b.listing.files, (std::vector<std::string>{"inside.json"}));
    b.up();
    EXPECT_EQ(b.folder, dir);
    b.name = "alpha";  // a folder typed: entered, nothing chosen
    EXPECT_FALSE(b.accept());
    EXPECT_EQ(b.folder, dir / "alpha");
    EXPECT_TRUE(b.name.empty());
    b.name = "missing.json";  // opening: a file that is not there is refused with a message
    EXPECT_FALSE(b.accept());
    EXPECT_NE(b.message.find("there is no file"), std::string::npos);
    b.name = "inside.json";
    EXPECT_EQ(b.accept(), dir / "alpha" / "inside.json");
    FileBrowser save;
    save.start(dir, true, {".json"});
    save.name = "fresh";  // saving: a new name, given the type's extension
    EXPECT_EQ(save.accept(), dir / "fresh.json");
    save.name = "nofolder/x.json";
    EXPECT_FALSE(save.accept());
    EXPECT_NE(save.message.find("there is no folder"), std::string::npos);
    FileBrowser nowhere;
    nowhere.start(dir / "gone" / "x.json", false, {".json"});  // a folder that is gone: home instead
    EXPECT_EQ(nowhere.folder, homeFolder());
    fs::remove_all(dir);
}

}  // namespace
}  // namespace splinelab
