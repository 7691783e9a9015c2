// The recovery store: where copies live, write/read/remove, damaged copies ignored with a message, the
// throttled keeper, giving a copy back as one undo step, and never touching the user's document.
#include <gtest/gtest.h>

#include <regex>

#include <csignal>
#include <fstream>
#include <string>

#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "editor/edits/edits.hpp"
#include "editor/files/document_files.hpp"
#include "editor/files/recovery.hpp"
#include "editor/tour/tour.hpp"
#include "editor_test_support.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

using test::ScopedEnv;

Curve bezier(std::vector<Point> pts) {
    Curve c;
    c.kind = CurveKind::Bezier;
    c.points = std::move(pts);
    return c;
}

Document sample() {
    Document d;
    d.view = Box2{{0, 0}, {10, 10}};
    d.curves.push_back(bezier({Point(0, 0, 0), Point(1.0 / 3, 2, 0), Point(4, 0.1, 0)}));
    d.curves.push_back(bezier({Point(5, 5, 0), Point(6, 7, 0)}));
    d.curves.back().name = "second \"quoted\"\nname";
    return d;
}

RecoveryCopy copyOf(Document d, std::string path) {
    RecoveryCopy c;
    c.documentPath = absoluteDocumentPath(path);
    c.savedAt = 1700000000;
    c.pid = 999999999;  // no such process
    c.document = std::move(d);
    return c;
}

// ---- Where copies live ----

TEST(RecoveryFolder, XdgStateHomeFirst) {
    ScopedEnv state("XDG_STATE_HOME", "/tmp/state"), home("HOME", "/home/u");
    EXPECT_EQ(recoveryFolder(), std::filesystem::path("/tmp/state/splinelab/recovery"));
}

TEST(RecoveryFolder, HomeWhenXdgIsUnsetOrRelative) {
    ScopedEnv home("HOME", "/home/u");
    {
        ScopedEnv state("XDG_STATE_HOME", nullptr);
        EXPECT_EQ(recoveryFolder(), std::filesystem::path("/home/u/.local/state/splinelab/recovery"));
    }
    ScopedEnv state("XDG_STATE_HOME", "relative/state");  // the XDG spec: relative paths are invalid, ignored
    EXPECT_EQ(recoveryFolder(), std::filesystem::path("/home/u/.local/state/splinelab/recovery"));
}

TEST(RecoveryFolder, NoneWithoutEither) {
    ScopedEnv state("XDG_STATE_HOME", nullptr), home("HOME", nullptr);
    EXPECT_TRUE(recoveryFolder().empty());
    EXPECT_FALSE(writeRecovery(recoveryFolder(), copyOf(sample(), "")).ok);
}

TEST(RecoveryFileName, OnePerAbsolutePath) {
    const std::string a = recoveryFileName("/data/doc.json");
    EXPECT_TRUE(std::regex_match(a, std::regex("[0-9a-f]{16}\\.json"))) << a;
    EXPECT_EQ(recoveryFileName("/data/./x/../doc.json"), a);
    EXPECT_NE(recoveryFileName("/data/doc2.json"), a);
    EXPECT_NE(recoveryFileName("/data/doc.json "), a);
    EXPECT_EQ(recoveryFileName(""), "untitled.json");
    const std::string relative = recoveryFileName("doc.json");
    EXPECT_EQ(relative, recoveryFileName((std::filesystem::current_path() / "doc.json").string()));
}

// ---- Write, read, remove ----

TEST(RecoveryStore, WriteThenReadGivesTheSameCopy) {
    ScratchDir dir;
    const RecoveryCopy c = copyOf(sample(), "/data/doc.json");
    const WriteResult w = writeRecovery(dir / "recovery", c);
    ASSERT_TRUE(w.ok) << w.error;
    const auto file = dir / "recovery" / recoveryFileName("/data/doc.json");
    const RecoveryReadResult r = readRecovery(file);
    ASSERT_TRUE(r.copy) << r.error;
    EXPECT_EQ(*r.copy, c);  // exact: 1/3 and the name with a quote and a newline survive
    // The header is one line; after it, the document exactly as a save writes it.
    const std::string text = readText(file);
    EXPECT_EQ(text.substr(text.find('\n') + 1), serializeDocument(c.document));
    EXPECT_EQ(text.substr(0, 23), "{\"splinelab-recovery\":1");
}

TEST(RecoveryStore, TheFolderIsPrivateAndHoldsOnlyTheCopy) {
    ScratchDir dir;
    ASSERT_TRUE(writeRecovery(dir / "a" / "b", copyOf(sample(), "")).ok);
    struct stat st {};
    ASSERT_EQ(::stat((dir / "a" / "b").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u);
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir / "a" / "b")) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"untitled.json"});
}

TEST(RecoveryStore, RemoveDeletesTheCopyAndToleratesAMissingOne) {
    ScratchDir dir;
    ASSERT_TRUE(writeRecovery(dir.path(), copyOf(sample(), "")).ok);
    removeRecovery(dir / "untitled.json");
    EXPECT_TRUE(dir.entries().empty());
    removeRecovery(dir / "untitled.json");
}

struct DamagedCopy {
    const char* name;
    std::string text;
    std::string reason;  // follows "<file>"
};
void PrintTo(const DamagedCopy& d, std::ostream* os) { *os << d.name; }

class DamagedRecovery : public ::testing::TestWithParam<DamagedCopy> {};

TEST_P(DamagedRecovery, IsIgnoredWithAMessageAndLeftInPlace) {
    ScratchDir dir;
    const auto file = dir / "untitled.json";
    writeText(file, GetParam().text);
    const RecoveryLookup r = findRecovery(dir.path(), "", Document{});
    EXPECT_FALSE(r.offer);
    const std::string expected = "ignored the damaged recovery copy " + file.string() + GetParam().reason;
    EXPECT_EQ(r.warning.substr(0, expected.size()), expected) << r.warning;
    EXPECT_EQ(r.warning.find('\n'), std::string::npos);
    EXPECT_EQ(readText(file), GetParam().text) << "a damaged copy is not destroyed: the user may want it";
}

std::string goodHeader() { return "{\"splinelab-recovery\": 1, \"document\": \"\", \"saved\": 5, \"pid\": 1}\n"; }

INSTANTIATE_TEST_SUITE_P(
    Kinds, DamagedRecovery,
    ::testing::Values(
        DamagedCopy{"Empty", "", ": line 1: not a splinelab recovery copy (no header line)"},
        DamagedCopy{"HeaderOnlyCut", "{\"splinelab-recovery\": 1, \"docu", ": line 1: not a splinelab recovery copy (no header line)"},
        DamagedCopy{"HeaderNotJson", "junk\n{}", ": header: line 1, column 1: not valid JSON"},
        DamagedCopy{"HeaderWrongType", "[1]\n{}", ": line 1: not a splinelab recovery copy"},
        DamagedCopy{"HeaderFutureVersion", "{\"splinelab-recovery\": 2, \"document\": \"\", \"saved\": 5, \"pid\": 1}\n{}",
                    ": line 1: splinelab-recovery: expected version 1"},
        DamagedCopy{"HeaderPathNotString", "{\"splinelab-recovery\": 1, \"document\": 3, \"saved\": 5, \"pid\": 1}\n{}",
                    ": line 1: document: expected the document's path (a string)"},
        DamagedCopy{"DocumentTruncated", goodHeader() + "{\"splinelab\": 1, \"curves\": [", " (after the header): line 1, column 29: not valid JSON"},
        DamagedCopy{"DocumentMissing", goodHeader(), " (after the header): the file is empty"},
        DamagedCopy{"DocumentBadCurve", goodHeader() + "{\"splinelab\": 1, \"curves\": [{\"kind\": \"bezier\", \"points\": [[0, 0]]}]}",
                    " (after the header): curves[0].points: a bezier needs at least 2 control points, got 1"},
        DamagedCopy{"BinaryJunk", std::string("\x00\xff\xfe\n\x01\x02", 6), ": header: line 1, column 1: not valid JSON"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(FindRecovery, NothingWithoutACopy) {
    ScratchDir dir;
    const RecoveryLookup r = findRecovery(dir.path(), "/data/doc.json", Document{});
    EXPECT_FALSE(r.offer);
    EXPECT_EQ(r.warning, "");
}

TEST(FindRecovery, OffersACopyLeftByAnEditorThatIsGone) {
    ScratchDir dir;
    RecoveryCopy c = copyOf(sample(), "/data/doc.json");
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    c.pid = child;  // a process that has exited
    ASSERT_TRUE(writeRecovery(dir.path(), c).ok);
    const RecoveryLookup r = findRecovery(dir.path(), "/data/doc.json", Document{});
    ASSERT_TRUE(r.offer) << r.warning;
    EXPECT_EQ(r.offer->copy, c);
    EXPECT_EQ(r.offer->file, dir / recoveryFileName("/data/doc.json"));
}

// A child editor that keeps the copy of doc at folder (its lock, its pid in the header, a name like the editor's),
// then waits to be killed. Returns its pid once the copy is written.
pid_t startKeepingEditor(const std::filesystem::path& folder, RecoveryCopy c) {
    int ready[2];
    if (::pipe(ready) != 0) return -1;
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(ready[0]);
        ::prctl(PR_SET_NAME, "splinelab");  // what /proc/PID/comm says of a real editor
        std::filesystem::create_directories(folder);
        const std::shared_ptr<RecoveryLock> lock = RecoveryLock::acquire(folder / recoveryFileName(c.documentPath));
        c.pid = ::getpid();
        const bool ok = lock && writeRecovery(folder, c).ok;
        const char byte = ok ? '1' : '0';
        if (::write(ready[1], &byte, 1) != 1) ::_exit(1);
        for (;;) ::pause();
    }
    ::close(ready[1]);
    char byte = 0;
    const bool ok = ::read(ready[0], &byte, 1) == 1 && byte == '1';
    ::close(ready[0]);
    return ok ? child : -1;
}

char processState(pid_t pid) {  // the third field of /proc/PID/stat: R, S, Z, ...
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    std::getline(stat, line);
    const std::size_t close = line.rfind(')');
    return close == std::string::npos || close + 2 >= line.size() ? '?' : line[close + 2];
}

TEST(FindRecovery, NotACopyKeptByAnEditorThatIsRunning) {
    ScratchDir dir;
    const pid_t child = startKeepingEditor(dir.path(), copyOf(sample(), "/data/doc.json"));
    ASSERT_GT(child, 0);
    const RecoveryLookup r = findRecovery(dir.path(), "/data/doc.json", Document{});
    EXPECT_FALSE(r.offer) << "the running editor's copy is its own";
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    EXPECT_TRUE(findRecovery(dir.path(), "/data/doc.json", Document{}).offer) << "and a crash's leftover once it is gone";
}

TEST(FindRecovery, OffersTheCopyOfAnEditorKilledButNotYetReaped) {
    // SIGKILL, then a restart within half a second: the killed editor is a zombie (its pid answers kill(pid, 0), its
    // comm still says splinelab), but its descriptors, and so its lock, are gone.
    ScratchDir dir;
    const RecoveryCopy c = copyOf(sample(), "/data/doc.json");
    const pid_t child = startKeepingEditor(dir.path(), c);
    ASSERT_GT(child, 0);
    ::kill(child, SIGKILL);
    for (int i = 0; i < 500 && processState(child) != 'Z'; ++i) ::usleep(2000);
    ASSERT_EQ(processState(child), 'Z') << "the test needs the killed editor unreaped";
    const RecoveryLookup r = findRecovery(dir.path(), "/data/doc.json", Document{});
    ::waitpid(child, nullptr, 0);
    ASSERT_TRUE(r.offer) << "a zombie keeps no copy";
    EXPECT_EQ(r.offer->copy.document, c.document);
    EXPECT_TRUE(r.offer->lock) << "held while offered: no other editor offers or writes it meanwhile";
    EXPECT_FALSE(RecoveryLock::acquire(r.offer->file));
}

TEST(FindRecovery, NotACopyWrittenForAnotherPath) {
    ScratchDir dir;
    // As if two paths hashed to one name: the header's path decides.
    RecoveryCopy c = copyOf(sample(), "/data/other.json");
    writeText(dir / recoveryFileName("/data/doc.json"), serializeRecovery(c));
    EXPECT_FALSE(findRecovery(dir.path(), "/data/doc.json", Document{}).offer);
}

TEST(FindRecovery, ACopyEqualToTheOpenDocumentIsRemoved) {
    ScratchDir dir;
    ASSERT_TRUE(writeRecovery(dir.path(), copyOf(sample(), "/data/doc.json")).ok);
    EXPECT_FALSE(findRecovery(dir.path(), "/data/doc.json", sample()).offer);
    EXPECT_TRUE(dir.entries().empty());
}

TEST(FindRecovery, TheQuestionNamesTheFileAndTheTime) {
    RecoveryOffer offer{"x", copyOf(sample(), "/data/doc.json"), -1, nullptr};
    const std::string q = recoveryQuestion(offer);
    EXPECT_TRUE(std::regex_match(q, std::regex("Recover unsaved changes to doc\\.json from \\d{4}-\\d\\d-\\d\\d \\d\\d:\\d\\d:\\d\\d\\?"))) << q;
    offer.copy.documentPath.clear();
    EXPECT_EQ(recoveryQuestion(offer).rfind("Recover unsaved changes to an untitled document from ", 0), 0u);
}

// ---- The keeper ----

class Keeper : public ::testing::Test {
protected:
    void SetUp() override {
        docPath_ = (dir_ / "doc.json").string();
        ASSERT_TRUE(saveDocumentAtomic(sample(), docPath_).ok);
        docBytes_ = readText(docPath_);
        s_ = makeEditorState(sample(), docPath_, {640, 480});
    }
    std::filesystem::path copyFile() const { return dir_ / "recovery" / recoveryFileName(docPath_); }
    void edit(double x) { ASSERT_TRUE(setPoint(s_, PointRef{0, 1}, Point(x, 1, 0))); }
    double copiedX() {
        const RecoveryReadResult r = readRecovery(copyFile());
        EXPECT_TRUE(r.copy) << r.error;
        return r.copy ? r.copy->document.curves[0].points[1].x : -1;
    }

    ScratchDir dir_;
    std::string docPath_, docBytes_;
    EditorState s_;
    RecoveryKeeper keeper_{dir_ / "recovery", 1.0};
};

TEST_F(Keeper, NothingIsWrittenForACleanDocument) {
    keeper_.update(s_, 0);
    keeper_.update(s_, 10);
    EXPECT_FALSE(std::filesystem::exists(dir_ / "recovery"));
}

TEST_F(Keeper, WritesAtMostOncePerThrottleAndCatchesUpWhenIdle) {
    edit(2);
    keeper_.update(s_, 100.0);
    EXPECT_EQ(copiedX(), 2);
    edit(3);
    keeper_.update(s_, 100.5);  // within the second: the copy still holds the first edit
    EXPECT_EQ(copiedX(), 2);
    keeper_.update(s_, 101.0);  // idle frames after the throttle: the latest edit goes out
    EXPECT_EQ(copiedX(), 3);
    const auto written = std::filesystem::last_write_time(copyFile());
    keeper_.update(s_, 105.0);  // no change since: no rewrite
    EXPECT_EQ(std::filesystem::last_write_time(copyFile()), written);
    EXPECT_EQ(readText(docPath_), docBytes_) << "the user's document is never written by the keeper";
}

TEST_F(Keeper, TheCopyGoesOnSave) {
    edit(2);
    keeper_.update(s_, 0);
    ASSERT_TRUE(std::filesystem::exists(copyFile()));
    ASSERT_TRUE(saveDocument(s_));
    keeper_.update(s_, 0.1);
    EXPECT_FALSE(std::filesystem::exists(copyFile()));
    EXPECT_FALSE(keeper_.currentFile());
}

TEST_F(Keeper, TheCopyGoesWhenUndoReachesTheSavedState) {
    edit(2);
    keeper_.update(s_, 0);
    ASSERT_TRUE(undo(s_));
    keeper_.update(s_, 0.1);
    EXPECT_FALSE(std::filesystem::exists(copyFile()));
}

TEST_F(Keeper, TheCopyGoesOnACleanQuit) {
    edit(2);
    keeper_.update(s_, 0);
    keeper_.discard();
    EXPECT_FALSE(std::filesystem::exists(copyFile()));
}

TEST_F(Keeper, SaveAsMovesTheCopyToTheNewPath) {
    edit(2);
    keeper_.update(s_, 0);
    const std::string other = (dir_ / "other.json").string();
    s_.path = other;  // as after opening another file or a Save as that is still dirty
    keeper_.update(s_, 5);
    EXPECT_FALSE(std::filesystem::exists(copyFile()));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "recovery" / recoveryFileName(other)));
}

TEST_F(Keeper, AFailedWriteIsReportedOnceAndRetried) {
    writeText(dir_ / "blocker", "a file where the recovery folder should be");
    RecoveryKeeper blocked(dir_ / "blocker" / "recovery", 1.0);
    edit(2);
    blocked.update(s_, 0);
    EXPECT_TRUE(s_.status.error);
    EXPECT_EQ(s_.status.text.rfind("cannot keep a recovery copy of the unsaved changes: ", 0), 0u) << s_.status.text;
    setStatus(s_, "something else");
    blocked.update(s_, 2);
    EXPECT_EQ(s_.status.text, "something else") << "reported once, not every second";
    std::filesystem::remove(dir_ / "blocker");
    std::filesystem::create_directories(dir_ / "blocker");
    blocked.update(s_, 4);
    EXPECT_TRUE(blocked.currentFile());
}

TEST_F(Keeper, ACopyInTheDocumentsOwnFolderLeavesTheDocumentAlone) {
    RecoveryKeeper beside(dir_.path(), 0);
    edit(2);
    beside.update(s_, 0);
    EXPECT_EQ(readText(docPath_), docBytes_);
    EXPECT_NE(dir_ / recoveryFileName(docPath_), std::filesystem::path(docPath_));
    EXPECT_TRUE(std::filesystem::exists(dir_ / recoveryFileName(docPath_)));
}

// ---- Giving a copy back ----

TEST_F(Keeper, NeverWritesOverACopyThatWasNotOfferedAndRefused) {
    // A copy an earlier session left, not offered to this editor (it was started before the crash).
    Document earlier = sample();
    earlier.curves[0].points[1].x = 77;
    ASSERT_TRUE(writeRecovery(dir_ / "recovery", copyOf(earlier, docPath_)).ok);
    edit(5);
    keeper_.update(s_, 100);
    EXPECT_EQ(copiedX(), 77) << "the earlier copy is kept";
    EXPECT_TRUE(s_.status.error);
    EXPECT_NE(s_.status.text.find("kept the recovery copy an earlier session left"), std::string::npos) << s_.status.text;
    // Offered and accepted, it is this editor's to write over.
    const RecoveryLookup found = findRecovery(dir_ / "recovery", docPath_, sample());
    ASSERT_TRUE(found.offer);
    keeper_.adopt({*found.offer});
    keeper_.update(s_, 200);
    EXPECT_EQ(copiedX(), 5);
}

TEST_F(Keeper, ARunningEditorsCopyIsNeverWrittenOver) {
    Document other = sample();
    other.curves[0].points[1].x = 66;
    const pid_t child = startKeepingEditor(dir_ / "recovery", copyOf(other, docPath_));
    ASSERT_GT(child, 0);
    edit(5);
    keeper_.update(s_, 100);
    EXPECT_EQ(copiedX(), 66);
    EXPECT_NE(s_.status.text.find("another splinelab that is running keeps the recovery copy"), std::string::npos)
        << s_.status.text;
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
}

TEST_F(Keeper, ACleanQuitLeavesNoLockBehind) {
    edit(5);
    keeper_.update(s_, 100);
    ASSERT_TRUE(std::filesystem::exists(recoveryLockFile(copyFile())));
    EXPECT_FALSE(RecoveryLock::acquire(copyFile())) << "held while the copy is kept";
    keeper_.discard();
    EXPECT_TRUE(std::filesystem::is_empty(dir_ / "recovery"));
}

TEST_F(Keeper, ApplyRecoveryIsOneUndoStepAndLeavesTheFileAlone) {
    Document recovered = sample();
    recovered.curves[0].points[1] = Point(7, 7, 0);
    recovered.curves.push_back(bezier({Point(1, 1, 0), Point(2, 3, 0), Point(3, 1, 0)}));
    applyRecovery(s_, copyOf(recovered, docPath_));
    EXPECT_EQ(s_.doc, recovered);
    EXPECT_TRUE(s_.dirty());
    EXPECT_EQ(s_.path, docPath_);
    EXPECT_EQ(s_.history.undoLabel(), "recover unsaved changes");
    EXPECT_EQ(readText(docPath_), docBytes_);
    ASSERT_TRUE(undo(s_));
    EXPECT_EQ(s_.doc, sample());
    EXPECT_FALSE(s_.dirty());
    ASSERT_TRUE(redo(s_));
    EXPECT_EQ(s_.doc, recovered);
    ASSERT_TRUE(saveDocument(s_));
    EXPECT_EQ(*loadDocument(docPath_).document, recovered);
}

TEST_F(Keeper, ApplyRecoveryWithFewerCurves) {
    Document recovered = sample();
    recovered.curves.erase(recovered.curves.begin());
    recovered.view = Box2{{-1, -1}, {1, 1}};
    applyRecovery(s_, copyOf(recovered, docPath_));
    EXPECT_EQ(s_.doc, recovered);
    ASSERT_TRUE(undo(s_));
    EXPECT_EQ(s_.doc.curves, sample().curves);
}

TEST(ApplyRecovery, AnUntitledCopyLeavesTheTour) {
    EditorState s = makeEditorState(Document{}, "", {640, 480});
    TourStop stop;
    stop.title = "stop";
    stop.document = sample();
    startTour(s, {stop});
    ASSERT_FALSE(s.tour.empty());
    applyRecovery(s, copyOf(sample(), ""));
    EXPECT_TRUE(s.tour.empty());
    EXPECT_EQ(s.doc, sample());
    EXPECT_TRUE(s.dirty());
    EXPECT_EQ(s.path, "");
}

// ---- The tour: one copy per edited stop ----

class TourKeeper : public ::testing::Test {
protected:
    void SetUp() override {
        s_ = makeEditorState(Document{}, "", {640, 480});
        std::vector<TourStop> stops;
        for (const char* name : {"lecture/a.json", "lecture/b.json", "lecture/c.json"}) {
            TourStop t;
            t.title = name;
            t.sourceName = name;
            t.document = sample();
            stops.push_back(std::move(t));
        }
        startTour(s_, std::move(stops));
    }
    // Moves P1 of the first curve of stop `stop` to x (the stop is shown first).
    void editStop(int stop, double x) {
        goToTourStop(s_, stop);
        ASSERT_TRUE(setPoint(s_, PointRef{0, 1}, Point(x, 1, 0)));
    }
    std::filesystem::path stopFile(const char* name) const {
        return dir_ / "recovery" / recoveryFileName(std::string(kTourKeyPrefix) + name);
    }
    // P1's x in the copy at file, or -1 when there is none.
    double copiedX(const std::filesystem::path& file) const {
        if (!std::filesystem::exists(file)) return -1;
        const RecoveryReadResult r = readRecovery(file);
        return r.copy ? r.copy->document.curves[0].points[1].x : -2;
    }

    ScratchDir dir_;
    EditorState s_;
    RecoveryKeeper keeper_{dir_ / "recovery", 1.0};
};

TEST_F(TourKeeper, EachEditedStopHasItsOwnCopy) {
    editStop(0, 2);
    keeper_.update(s_, 100);
    editStop(1, 3);
    keeper_.update(s_, 200);
    editStop(2, 4);
    keeper_.update(s_, 300);
    EXPECT_EQ(copiedX(stopFile("lecture/a.json")), 2);
    EXPECT_EQ(copiedX(stopFile("lecture/b.json")), 3);
    EXPECT_EQ(copiedX(stopFile("lecture/c.json")), 4);
    EXPECT_EQ(keeper_.files().size(), 3u);
    EXPECT_EQ(dir_.entries().size(), 1u) << "only the recovery folder";
}

TEST_F(TourKeeper, AStopLeftWithinTheThrottleIsWrittenWhenStashed) {
    editStop(0, 2);
    keeper_.update(s_, 100);
    editStop(0, 5);  // within the throttle: not written yet
    keeper_.update(s_, 100.2);
    EXPECT_EQ(copiedX(stopFile("lecture/a.json")), 2);
    goToTourStop(s_, 1);  // stop 0 is stashed with its last edit
    keeper_.update(s_, 100.3);
    EXPECT_EQ(copiedX(stopFile("lecture/a.json")), 5);
}

TEST_F(TourKeeper, SavingOneStopRemovesOnlyItsCopy) {
    editStop(0, 2);
    keeper_.update(s_, 100);
    editStop(1, 3);
    keeper_.update(s_, 200);
    const std::string saved = (dir_ / "a-saved.json").string();
    ASSERT_TRUE(saveTourStopAs(s_, 0, saved));  // a stashed stop
    keeper_.update(s_, 300);
    EXPECT_FALSE(std::filesystem::exists(stopFile("lecture/a.json")));
    EXPECT_EQ(copiedX(stopFile("lecture/b.json")), 3);
    EXPECT_EQ(loadDocument(saved).document->curves[0].points[1].x, 2);
}

TEST_F(TourKeeper, UndoingAStopToItsStateRemovesItsCopy) {
    editStop(0, 2);
    keeper_.update(s_, 100);
    editStop(1, 3);
    keeper_.update(s_, 200);
    goToTourStop(s_, 0);
    ASSERT_TRUE(undo(s_));
    keeper_.update(s_, 300);
    EXPECT_FALSE(std::filesystem::exists(stopFile("lecture/a.json")));
    EXPECT_EQ(copiedX(stopFile("lecture/b.json")), 3);
}

TEST_F(TourKeeper, LeavingTheTourRemovesEveryStopsCopy) {
    editStop(0, 2);
    keeper_.update(s_, 100);
    editStop(2, 4);
    keeper_.update(s_, 200);
    newDocument(s_);  // the user chose to discard the edited stops
    keeper_.update(s_, 300);
    EXPECT_TRUE(keeper_.files().empty());
    EXPECT_TRUE(std::filesystem::is_empty(dir_ / "recovery"));
}

TEST_F(TourKeeper, ACrashedTourOffersEveryStopBackIntoItsOwnStop) {
    editStop(0, 2);
    keeper_.update(s_, 100);
    editStop(2, 4);
    keeper_.update(s_, 200);
    // A new editor on the bundled tour, as after a crash: the crashed editor's locks went with it.
    keeper_ = RecoveryKeeper(dir_ / "recovery", 1.0);
    TourKeeper::SetUp();
    goToTourStop(s_, 1);
    const RecoveryOffers found = findRecoveries(dir_ / "recovery", s_, "");
    ASSERT_EQ(found.offers.size(), 2u) << found.warning;
    EXPECT_EQ(found.offers[0].tourStop, 0);
    EXPECT_EQ(found.offers[1].tourStop, 2);
    const std::string q = recoveryQuestion(found.offers);
    EXPECT_TRUE(std::regex_match(q, std::regex("Recover unsaved changes to stops 1 and 3 of the tour \\(the latest from .*\\)\\?"))) << q;
    EXPECT_EQ(recoveryQuestion(found.offers[1]).rfind("Recover unsaved changes to stop 3 of the tour (lecture/c.json) from ", 0), 0u);

    applyRecoveries(s_, found.offers);
    EXPECT_EQ(s_.tourIndex, 1) << "the stop shown stays shown";
    EXPECT_FALSE(s_.dirty());
    EXPECT_EQ(editedTourStops(s_), (std::vector<int>{0, 2}));
    EXPECT_EQ(s_.tour[0].document.curves[0].points[1].x, 2);
    EXPECT_EQ(s_.tour[2].document.curves[0].points[1].x, 4);
    goToTourStop(s_, 2);
    ASSERT_TRUE(undo(s_)) << "the recovery is one undo step in its stop";
    EXPECT_EQ(s_.doc, sample());
}

TEST_F(TourKeeper, AnUntitledCopyIsStillOfferedWhenNoStopHasOne) {
    Document untitled = sample();
    untitled.curves.pop_back();
    ASSERT_TRUE(writeRecovery(dir_ / "recovery", copyOf(untitled, "")).ok);
    const RecoveryOffers found = findRecoveries(dir_ / "recovery", s_, "");
    ASSERT_EQ(found.offers.size(), 1u);
    EXPECT_EQ(found.offers[0].tourStop, -1);
}

}  // namespace
