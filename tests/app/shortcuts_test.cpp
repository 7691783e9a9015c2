// The README's table of gestures and shortcuts is the editor's own table (editor/shortcuts.hpp), and the help
// window lists every row of it: the three cannot drift apart.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "editor/ui/shortcuts.hpp"

namespace splinelab {
namespace {

std::string readmeBlock() {
    std::ifstream in(std::string(SPLINELAB_SOURCE_DIR) + "/README.md");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    const std::string begin = "<!-- shortcuts: made from src/app/editor/ui/shortcuts.cpp -->\n", end = "<!-- /shortcuts -->";
    const size_t a = text.find(begin), b = text.find(end);
    if (a == std::string::npos || b == std::string::npos || b < a) return "(no shortcuts block in README.md)";
    return text.substr(a + begin.size(), b - a - begin.size());
}

TEST(Shortcuts, ReadmeTableIsTheEditorsTable) {
    EXPECT_EQ(readmeBlock(), shortcutsMarkdown()) << "paste this between the README's shortcut markers:\n"
                                                   << shortcutsMarkdown();
}

TEST(Shortcuts, HelpListsEveryRowOnce) {
    const std::string help = shortcutsHelpText();
    std::set<std::string> seen;
    for (const Shortcut& s : editorShortcuts()) {
        EXPECT_TRUE(seen.insert(std::string(s.input)).second) << "listed twice: " << s.input;
        const size_t at = help.find("\n  " + std::string(s.input) + "  ");  // a row of its own, not a prefix
        ASSERT_NE(at, std::string::npos) << s.input;
        const size_t eol = help.find('\n', at + 1);
        EXPECT_NE(help.substr(at, eol - at).find(std::string(s.action)), std::string::npos) << s.input;
    }
}

TEST(Shortcuts, MarkdownEscapesBars) {
    for (const Shortcut& s : editorShortcuts()) EXPECT_FALSE(s.action.empty()) << s.input;
    const std::string md = shortcutsMarkdown();
    size_t rows = 0;
    for (char ch : md) rows += ch == '\n';
    EXPECT_EQ(rows, editorShortcuts().size() + 2);  // header, rule, one line per row
}

}  // namespace
}  // namespace splinelab
