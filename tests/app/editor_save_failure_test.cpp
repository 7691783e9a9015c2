// A save that fails in the editor (no space, no permission, a folder in the way): the file on disk keeps
// its bytes, no temporary file stays, the document stays dirty, its recovery copy stays, and the status says why.
#include <gtest/gtest.h>

#include <cstdlib>

#include "editor/edits/edits.hpp"
#include "editor/files/document_files.hpp"
#include "editor/files/recovery.hpp"
#include "io/atomic_file.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

const char* kDoc = R"({"splinelab": 1, "curves": [{"kind": "hermite", "points": [[0, 0], [1, 2], [3, 0]]}]})";

struct SaveFailure {
    const char* name;
    const char* fault;   // SPLINELAB_TEST_FAIL_WRITE, or "" for the real obstacle below
    std::string reason;  // the end of the status line
};
void PrintTo(const SaveFailure& f, std::ostream* os) { *os << f.name; }

class EditorSaveFailure : public ::testing::TestWithParam<SaveFailure> {};

TEST_P(EditorSaveFailure, KeepsTheFileTheEditsAndTellsTheUser) {
    ScratchDir dir;
    const std::string path = (dir / "doc.json").string();
    writeText(path, kDoc);
    EditorState s = makeEditorState(*loadDocument(path).document, path, {640, 480});
    ASSERT_TRUE(setPoint(s, PointRef{0, 1}, Point(1.5, 2.5, 0)));
    const Document edited = s.doc;
    RecoveryKeeper keeper(dir / "state", 0);
    keeper.update(s, 0);
    ASSERT_TRUE(keeper.currentFile());

    bool saved = true;
    if (*GetParam().fault) {
        ::setenv(kFailWriteEnv, GetParam().fault, 1);
        saved = saveDocument(s);
        ::unsetenv(kFailWriteEnv);
    } else {  // a real folder in the way: Save as onto a folder's name
        std::filesystem::create_directory(dir / "taken");
        saved = saveDocumentAs(s, (dir / "taken").string());
    }
    EXPECT_FALSE(saved);
    EXPECT_TRUE(s.dirty());
    EXPECT_EQ(s.doc, edited);
    EXPECT_EQ(s.path, path) << "a failed Save as does not move the document";
    EXPECT_TRUE(s.status.error);
    EXPECT_GE(s.status.text.size(), GetParam().reason.size());
    EXPECT_EQ(s.status.text.substr(s.status.text.size() - std::min(s.status.text.size(), GetParam().reason.size())),
              GetParam().reason)
        << s.status.text;
    EXPECT_EQ(readText(path), kDoc) << "the previous file, byte for byte";
    std::vector<std::string> expected{"doc.json", "state"};
    if (!*GetParam().fault) expected.push_back("taken");
    EXPECT_EQ(dir.entries(), expected) << "no temporary file";
    keeper.update(s, 1);
    EXPECT_TRUE(std::filesystem::exists(*keeper.currentFile())) << "the recovery copy stays while the edits are unsaved";

    // Once the disk has room again, the same Save works and the copy goes.
    ASSERT_TRUE(saveDocument(s)) << s.status.text;
    EXPECT_EQ(*loadDocument(path).document, edited);
    keeper.update(s, 2);
    EXPECT_FALSE(keeper.currentFile());
}

INSTANTIATE_TEST_SUITE_P(
    Causes, EditorSaveFailure,
    ::testing::Values(SaveFailure{"NoSpace", "write@64:ENOSPC", ": No space left on device"},
                      SaveFailure{"NoSpaceAtOnce", "write@0:ENOSPC", ": No space left on device"},
                      SaveFailure{"QuotaExceeded", "write@10:EDQUOT", ": Disk quota exceeded"},
                      SaveFailure{"NoPermission", "open:EACCES", "doc.json: Permission denied"},
                      SaveFailure{"ReadOnlyFileSystem", "open:EROFS", ": Read-only file system"},
                      SaveFailure{"ReplaceRefused", "rename:EACCES", "doc.json: Permission denied"},
                      SaveFailure{"FlushFails", "fsync:EIO", ": Input/output error"},
                      SaveFailure{"FolderInTheWay", "", "taken: it is a folder"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
