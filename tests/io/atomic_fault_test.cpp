// Failed saves keep the previous file: write failures injected at every stage of writeFileAtomic (through
// SPLINELAB_TEST_FAIL_WRITE, a seam of test builds only), real obstacles (a folder in the way), and the export
// and render commands (splinelab-test, the program with the seam; the shipped splinelab has none).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>

#include "io/atomic_file.hpp"
#include "io/document.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

// Sets SPLINELAB_TEST_FAIL_WRITE for one scope.
class InjectedFault {
public:
    explicit InjectedFault(const char* spec) { ::setenv(kFailWriteEnv, spec, 1); }
    ~InjectedFault() { ::unsetenv(kFailWriteEnv); }
    InjectedFault(const InjectedFault&) = delete;
    InjectedFault& operator=(const InjectedFault&) = delete;
};

const std::string kOld = "the previous contents, which must survive byte for byte\n";

std::string newContents() {
    std::string s;
    for (int i = 0; i < 20000; ++i) s += static_cast<char>('a' + i % 26);  // more than one write's page
    return s;
}

struct FaultCase {
    const char* spec;
    const char* reason;  // strerror of the injected errno, as the message must say
    const char* verb;    // "write" or "replace"
};
void PrintTo(const FaultCase& f, std::ostream* os) { *os << f.spec; }

class AtomicFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(AtomicFault, KeepsThePreviousFileAndLeavesNoTemporary) {
    ScratchDir dir;
    const auto path = (dir / "doc.json").string();
    writeText(path, kOld);
    WriteResult r;
    {
        InjectedFault fault(GetParam().spec);
        r = writeFileAtomic(path, newContents());
    }
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, std::string("cannot ") + GetParam().verb + " " + path + ": " + GetParam().reason);
    EXPECT_EQ(readText(path), kOld);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"doc.json"}) << "no temporary file left behind";
    // Without the fault the same call succeeds: the injection, not the test's set-up, made it fail.
    ASSERT_TRUE(writeFileAtomic(path, newContents()).ok);
    EXPECT_EQ(readText(path), newContents());
}

INSTANTIATE_TEST_SUITE_P(Stages, AtomicFault,
                         ::testing::Values(FaultCase{"write@0:ENOSPC", "No space left on device", "write"},
                                           FaultCase{"write@1:ENOSPC", "No space left on device", "write"},
                                           FaultCase{"write@4096:ENOSPC", "No space left on device", "write"},
                                           FaultCase{"write@19999:EDQUOT", "Disk quota exceeded", "write"},
                                           FaultCase{"open:EACCES", "Permission denied", "write"},
                                           FaultCase{"open:EROFS", "Read-only file system", "write"},
                                           FaultCase{"fsync:EIO", "Input/output error", "write"},
                                           FaultCase{"close:EIO", "Input/output error", "write"},
                                           FaultCase{"rename:EACCES", "Permission denied", "replace"},
                                           FaultCase{"rename:EXDEV", "Invalid cross-device link", "replace"}),
                         [](const auto& info) {
                             std::string n = info.param.spec;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

TEST(AtomicFault, ANewFileIsNotCreatedWhenTheWriteFails) {
    ScratchDir dir;
    const auto path = (dir / "new.json").string();
    InjectedFault fault("write@10:ENOSPC");
    EXPECT_FALSE(writeFileAtomic(path, newContents()).ok);
    EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicFault, AMalformedSpecInjectsNothing) {
    for (const char* spec : {"", "write", "write@:ENOSPC", "write@x:ENOSPC", "write@1:ENOPE", "format:EIO", "rename"}) {
        SCOPED_TRACE(spec);
        ScratchDir dir;
        const auto path = (dir / "doc.json").string();
        InjectedFault fault(spec);
        EXPECT_TRUE(writeFileAtomic(path, "x").ok);
        EXPECT_EQ(readText(path), "x");
    }
}

TEST(AtomicFault, SaveDocumentAtomicReportsTheInjectedFailure) {
    ScratchDir dir;
    const auto path = (dir / "doc.json").string();
    writeText(path, kOld);
    InjectedFault fault("write@10:ENOSPC");  // inside the 40 bytes an empty document takes
    const SaveResult s = saveDocumentAtomic(Document{}, path);
    EXPECT_FALSE(s.ok);
    EXPECT_EQ(s.error, "cannot write " + path + ": No space left on device");
    EXPECT_EQ(readText(path), kOld);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"doc.json"});
}

// ---- Real obstacles (no injection) ----

TEST(AtomicObstacle, AFolderAtThePathStaysWithItsContents) {
    ScratchDir dir;
    std::filesystem::create_directory(dir / "doc.json");
    writeText(dir / "doc.json" / "inside.txt", kOld);
    const WriteResult r = writeFileAtomic((dir / "doc.json").string(), "new");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, "cannot write " + (dir / "doc.json").string() + ": it is a folder");
    EXPECT_EQ(readText(dir / "doc.json" / "inside.txt"), kOld);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"doc.json"});
}

TEST(AtomicObstacle, AFileWhereTheFolderShouldBe) {
    ScratchDir dir;
    writeText(dir / "notafolder", kOld);
    const auto path = (dir / "notafolder" / "doc.json").string();
    const WriteResult r = writeFileAtomic(path, "new");
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, "cannot write " + path + ": Not a directory");
    EXPECT_EQ(readText(dir / "notafolder"), kOld);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"notafolder"});
}

TEST(AtomicObstacle, NoPermissionForAnUnprivilegedUser) {
    if (::geteuid() == 0) GTEST_SKIP() << "root bypasses permissions; AtomicFault/open_EACCES injects the same failure";
    ScratchDir dir;
    const auto path = (dir / "doc.json").string();
    writeText(path, kOld);
    std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    const WriteResult r = writeFileAtomic(path, "new");
    std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_all);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, "cannot write " + path + ": Permission denied");
    EXPECT_EQ(readText(path), kOld);
}

// ---- The commands: a failed output leaves the old file, one line on stderr, exit 2 ----

class CommandWriteFault : public ::testing::Test {
protected:
    void SetUp() override {
        writeText(dir_ / "doc.json", R"({"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0, 0], [1, 2], [3, 0]]}]})");
        writeText(dir_ / "old.out", kOld);
    }
    RunResult run(const std::string& fault, const std::string& args) {
        return runShell("cd " + shellQuote(dir_.path().string()) + " && " + std::string(kFailWriteEnv) + "=" + shellQuote(fault) + " timeout 60 " + shellQuote(SPLINELAB_TEST_EXE) +
                            " " + args,
                        dir_.path());
    }
    void expectOldKept(const RunResult& r, const std::string& reason) {
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(r.err, "splinelab: cannot write " + (dir_ / "old.out").string() + ": " + reason + "\n");
        EXPECT_EQ(readText(dir_ / "old.out"), kOld);
        EXPECT_EQ(dir_.entries(), (std::vector<std::string>{"doc.json", "old.out"}));
    }
    ScratchDir dir_;
};

TEST_F(CommandWriteFault, ExportOnAFullDisk) {
    const auto out = shellQuote((dir_ / "old.out").string());
    expectOldKept(run("write@50:ENOSPC", "export doc.json -f svg -o " + out), "No space left on device");
}

TEST_F(CommandWriteFault, ExportWithoutPermission) {
    const auto out = shellQuote((dir_ / "old.out").string());
    expectOldKept(run("open:EACCES", "export doc.json -o " + out), "Permission denied");
}

TEST_F(CommandWriteFault, RenderOnAFullDisk) {
    const auto out = shellQuote((dir_ / "old.out").string());
    expectOldKept(run("write@8:ENOSPC", "render doc.json --size 64x48 -o " + out), "No space left on device");
}

// ---- The shipped program has no seam ----

TEST(ShippedProgram, IgnoresTheFaultVariable) {
    ScratchDir dir;
    writeText(dir / "doc.json", R"({"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0, 0], [1, 2], [3, 0]]}]})");
    const auto out = dir / "out.csv";
    const RunResult r = runShell("cd " + shellQuote(dir.path().string()) + " && " + kFailWriteEnv +
                                     "=open:EACCES timeout 60 " + shellQuote(SPLINELAB_EXE) + " export doc.json -o " +
                                     shellQuote(out.string()),
                                 dir.path());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(readText(out).rfind("curve,t,x,y\n", 0), 0u) << "written, as if the variable were not set";
}

TEST(ShippedProgram, NamesNoTestVariable) {
    // What `strings splinelab | grep SPLINELAB_TEST` would find: the seams' variable names are in
    // splinelab-test (the control: this search can find them) and nowhere in splinelab.
    const std::string shipped = readText(SPLINELAB_EXE), seamed = readText(SPLINELAB_TEST_EXE);
    ASSERT_FALSE(shipped.empty());
    EXPECT_NE(seamed.find("SPLINELAB_TEST_FAIL_WRITE"), std::string::npos);
    EXPECT_NE(seamed.find("SPLINELAB_TEST_DROP"), std::string::npos);
    EXPECT_EQ(shipped.find("SPLINELAB_TEST"), std::string::npos);
}

}  // namespace
