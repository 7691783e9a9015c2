// What the editor remembers between runs: the recent files' order, cap and file format, the XDG rules for where.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <sys/stat.h>

#include "editor/files/recovery.hpp"
#include "editor/files/remembered.hpp"
#include "editor/files/state_folder.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

namespace fs = std::filesystem;

using test::ScopedEnv;

TEST(Remembered, TheStateFolderFollowsXdgThenHome) {
    ScopedEnv home("HOME", "/home/someone");
    {
        ScopedEnv state("XDG_STATE_HOME", "/var/state");
        EXPECT_EQ(stateFolder(), fs::path("/var/state/splinelab"));
        EXPECT_EQ(rememberedFile(), fs::path("/var/state/splinelab/remembered.json"));
        EXPECT_EQ(recoveryFolder(), fs::path("/var/state/splinelab/recovery"));  // one home for both
    }
    {
        ScopedEnv state("XDG_STATE_HOME", "relative/state");  // relative values are ignored (the XDG spec)
        EXPECT_EQ(rememberedFile(), fs::path("/home/someone/.local/state/splinelab/remembered.json"));
    }
    {
        ScopedEnv state("XDG_STATE_HOME", nullptr);
        EXPECT_EQ(stateFolder(), fs::path("/home/someone/.local/state/splinelab"));
        ScopedEnv noHome("HOME", nullptr);
        EXPECT_TRUE(rememberedFile().empty());
        EXPECT_FALSE(writeRemembered(rememberedFile(), {}).ok);
    }
}

TEST(Remembered, RecentFilesAreMostRecentFirstOnceEachAndCapped) {
    Remembered r;
    noteRecentFile(r, "/d/a.json");
    noteRecentFile(r, "/d/b.json");
    noteRecentFile(r, "/d/./a.json");  // the same file again: moved to the front, not repeated
    EXPECT_EQ(r.recent, (std::vector<std::string>{"/d/a.json", "/d/b.json"}));
    for (int i = 0; i < 15; ++i) noteRecentFile(r, "/d/f" + std::to_string(i) + ".json");
    ASSERT_EQ(r.recent.size(), kMaxRecentFiles);
    EXPECT_EQ(r.recent.front(), "/d/f14.json");
    EXPECT_EQ(r.recent.back(), "/d/f5.json");
    Remembered rel;
    noteRecentFile(rel, "doc.json");  // a relative path is made absolute from the working folder
    EXPECT_EQ(rel.recent.front(), (fs::current_path() / "doc.json").string());
}

TEST(Remembered, TheFileFormatRoundTripsAndForgivesDamage) {
    Remembered r;
    r.recent = {"/x/b.json", "/x/a.json"};
    r.folder = "/x";
    r.fontSize = FontSize::Large;
    const std::string text = serializeRemembered(r);
    EXPECT_EQ(text, "{\n  \"splinelab-remembered\": 1,\n  \"recent\": [\n    \"/x/b.json\",\n    \"/x/a.json\"\n  ],\n"
                    "  \"folder\": \"/x\",\n  \"font_size\": \"large\"\n}\n");
    EXPECT_EQ(parseRemembered(text), r);
    EXPECT_EQ(parseRemembered("not json"), Remembered{});
    EXPECT_EQ(parseRemembered("{\"splinelab-remembered\": 2, \"recent\": [\"/a.json\"]}"), Remembered{});  // a newer format
    const Remembered odd = parseRemembered(
        "{\"splinelab-remembered\": 1, \"recent\": [\"/a.json\", 3, \"rel.json\", \"/a.json\", \"/b.json\"], "
        "\"folder\": \"rel\", \"font_size\": \"huge\"}");
    EXPECT_EQ(odd.recent, (std::vector<std::string>{"/a.json", "/b.json"}));
    EXPECT_TRUE(odd.folder.empty());
    EXPECT_EQ(odd.fontSize, FontSize::Medium);
    std::string many = "{\"splinelab-remembered\": 1, \"recent\": [";
    for (int i = 0; i < 20; ++i) many += (i ? ", \"/f" : "\"/f") + std::to_string(i) + "\"";
    EXPECT_EQ(parseRemembered(many + "]}").recent.size(), kMaxRecentFiles);
}

TEST(Remembered, WrittenAtomicallyIntoAPrivateFolder) {
    const fs::path dir = test::tempDir("remembered");
    const fs::path file = dir / "state" / "splinelab" / "remembered.json";
    EXPECT_EQ(readRemembered(file), Remembered{});  // nothing yet: the defaults
    Remembered r;
    noteRecentFile(r, "/y/doc.json");
    ASSERT_TRUE(writeRemembered(file, r).ok);
    EXPECT_EQ(readRemembered(file), r);
    struct stat st {};
    ASSERT_EQ(::stat(file.parent_path().c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u);
    for (const auto& e : fs::directory_iterator(file.parent_path()))  // no temporary file left beside it
        EXPECT_EQ(e.path().filename(), "remembered.json");
    fs::remove_all(dir);
}

}  // namespace
}  // namespace splinelab
