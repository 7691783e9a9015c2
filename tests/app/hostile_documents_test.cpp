// Hostile documents through every command that reads one: `splinelab export`, `splinelab render`, the
// editor's command line, and the editor's open (what File > Open and a dropped file call). Each answers with
// exit status 2 (in the editor: an error status and the open document untouched), exactly one line that
// names the file and the place, no output file, and no crash or hang (each run has a timeout).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <functional>

#include "editor/edits/edits.hpp"
#include "editor/files/document_files.hpp"
#include "editor/model/editor_state.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

// A hostile file and the message that must follow "<path>: " (the start of it: place and reason).
struct Hostile {
    const char* name;
    std::function<void(const std::filesystem::path&)> make;
    std::string expected;
};
void PrintTo(const Hostile& h, std::ostream* os) { *os << h.name; }  // ctest's names: no byte dumps

std::function<void(const std::filesystem::path&)> text(std::string t) {
    return [t = std::move(t)](const std::filesystem::path& p) { writeText(p, t); };
}
std::string doc(const std::string& curves) { return "{\"splinelab\": 1, \"curves\": [" + curves + "]}"; }
std::string curve(const std::string& kind, const std::string& points) {
    return doc("{\"kind\": \"" + kind + "\", \"points\": " + points + "}");
}
std::string manyPoints(int n) {
    std::string s = "[";
    for (int i = 0; i < n; ++i) s += (i ? ", [" : "[") + std::to_string(i) + ", " + std::to_string(i % 7) + "]";
    return s + "]";
}
// A file of `size` bytes that starts with `head`, the rest a hole (sparse: instant, no disk space).
std::function<void(const std::filesystem::path&)> sparse(std::string head, off_t size) {
    return [head = std::move(head), size](const std::filesystem::path& p) {
        writeText(p, head);
        ASSERT_EQ(::truncate(p.c_str(), size), 0);
    };
}
// Bytes that are no text at all: a PNG signature, then NULs and high bytes from a fixed LCG.
void binaryJunk(const std::filesystem::path& p) {
    std::string bytes = "\x89PNG\r\n\x1a\n";
    std::uint32_t x = 12345;
    for (int i = 0; i < 4096; ++i) {
        x = x * 1664525u + 1013904223u;
        bytes += static_cast<char>(x >> 24);
    }
    writeText(p, bytes);
}

const std::string kKinds = "bezier, bezier-spline, hermite, quadratic, parabola, polynomial, bspline, natural-cubic, catmull-rom";
const std::string kValid = R"({"splinelab": 1, "view": {"min": [0, 0], "max": [4, 3]},
  "curves": [{"kind": "bezier", "points": [[0, 0], [1, 2], [3, 2], [4, 0]]}]})";  // cut in half: line 2, column 11

std::vector<Hostile> hostileDocuments() {
    std::string truncated = kValid.substr(0, kValid.size() / 2);  // cut inside the first curve's points
    std::string deepObjects;
    for (int i = 0; i < 100000; ++i) deepObjects += "{\"a\":";
    return {
        {"Empty", text(""), "the file is empty (expected a splinelab JSON document)"},
        {"Whitespace", text("\n \t\r\n"), "the file is empty"},
        {"NotJson", text("splinelab 1\ncurves: none\n"), "line 1, column 1: not valid JSON"},
        {"Truncated", text(truncated), "line 2, column 11: not valid JSON"},
        {"BinaryJunk", binaryJunk, "line 1, column 1: not valid JSON"},
        {"Nul", text(std::string("{\"splinelab\": 1,\0 \"curves\": []}", 31)), "line 1, column 17: not valid JSON"},
        {"TopLevelArray", text("[" + kValid + "]"), "expected a splinelab document (a JSON object with \"splinelab\" and \"curves\"), got an array"},
        {"TopLevelNumber", text("1"), "expected a splinelab document (a JSON object with \"splinelab\" and \"curves\"), got a number"},
        {"TopLevelNull", text("null"), "expected a splinelab document"},
        {"MissingVersion", text("{\"curves\": []}"), "splinelab: missing (the format version, 1;"},
        {"FutureVersion", text("{\"splinelab\": 7, \"curves\": []}"), "splinelab: version 7 is newer than this program reads (1)"},
        {"VersionNotNumber", text("{\"splinelab\": true, \"curves\": []}"), "splinelab: expected the format version as a whole number (1), got a boolean"},
        {"UnknownKind", text(curve("nurbs", "[[0, 0], [1, 1]]")), "curves[0].kind: unknown kind \"nurbs\" (expected one of " + kKinds + ")"},
        {"BezierOnePoint", text(curve("bezier", "[[0, 0]]")), "curves[0].points: a bezier needs at least 2 control points, got 1"},
        {"BezierSplineFive", text(curve("bezier-spline", manyPoints(5))), "curves[0].points: a bezier-spline needs 3k+1 points (4, 7, 10, ...), got 5"},
        {"QuadraticTwo", text(curve("quadratic", "[[0, 0], [1, 1]]")), "curves[0].points: a quadratic needs exactly 3 points, got 2"},
        {"ParabolaFour", text(curve("parabola", manyPoints(4))), "curves[0].points: a parabola needs exactly 3 points, got 4"},
        {"HermiteOne", text(curve("hermite", "[[0, 0]]")), "curves[0].points: a hermite curve needs at least 2 knots, got 1"},
        {"PolynomialOverKnotLimit", text(curve("polynomial", manyPoints(65))), "curves[0]: polynomial through more than 64 knots (got 65)"},
        {"BezierOverPointLimit", text(curve("bezier", manyPoints(1026))), "curves[0]: bezier of more than 1025 points (got 1026)"},
        // The spline families' keys (issue 12)
        {"BSplineDegreeFraction", text(doc("{\"kind\": \"bspline\", \"degree\": 1.5, \"points\": " + manyPoints(4) + "}")),
         "curves[0].degree: expected an integer from 1 to 20, got 1.5"},
        {"BSplineTooFewPoints", text(doc("{\"kind\": \"bspline\", \"degree\": 20, \"points\": " + manyPoints(20) + "}")),
         "curves[0].points: a bspline of degree 20 needs at least 21 control points (degree + 1), got 20"},
        {"BSplineKnotsDecrease", text(doc("{\"kind\": \"bspline\", \"points\": " + manyPoints(4) + ", \"knots\": [0, 0, 0, 0, 1, 1, 0.5, 1]}")),
         "curves[0].knots[6]: decreases: 0.5 after 1 (knots are non-decreasing)"},
        {"BSplineKnotsTooRepeated", text(doc("{\"kind\": \"bspline\", \"degree\": 1, \"points\": " + manyPoints(4) + ", \"knots\": [0, 0, 1, 1, 2, 2]}")),
         "curves[0].knots[2]: the interior knot 1 is repeated 2 times; at most the degree (1)"},
        {"BSplineKnotsOnClosed", text(doc("{\"kind\": \"bspline\", \"closed\": true, \"points\": " + manyPoints(4) + ", \"knots\": [0, 0, 0, 0, 1, 1, 1, 1]}")),
         "curves[0].knots: a closed bspline is periodic uniform: knots are not allowed"},
        {"NurbsNegativeWeight", text(doc("{\"kind\": \"bspline\", \"points\": " + manyPoints(4) + ", \"weights\": [1, 1, -1, 1]}")),
         "curves[0].weights[2]: expected a positive weight, got -1"},
        {"NurbsWeightOverflows", text(doc("{\"kind\": \"bspline\", \"points\": " + manyPoints(4) + ", \"weights\": [1, 1e999, 1, 1]}")),
         "curves[0].weights[1]: 1e999 is out of range for a number"},
        {"CatmullRomAlpha", text(doc("{\"kind\": \"catmull-rom\", \"alpha\": 2, \"points\": " + manyPoints(3) + "}")),
         "curves[0].alpha: expected a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got 2"},
        {"NaturalCubicEndTangents", text(doc("{\"kind\": \"natural-cubic\", \"end_tangents\": [[1, 2, 3], null], \"points\": " + manyPoints(3) + "}")),
         "curves[0].end_tangents[0]: expected 2 numbers (the curve is 2D), got 3"},
        {"KnotsOnHermite", text(doc("{\"kind\": \"hermite\", \"knots\": [0, 1], \"points\": " + manyPoints(3) + "}")),
         "curves[0].knots: only bspline curves have knots (this one is hermite)"},
        {"CurvesNotArray", text("{\"splinelab\": 1, \"curves\": \"all of them\"}"), "curves: expected an array of curves, got a string"},
        {"PointsNotArray", text(curve("bezier", "{\"x\": [0, 1]}")), "curves[0].points: expected an array of points, got an object"},
        {"CoordinateString", text(curve("bezier", "[[0, 0], [\"1\", 1]]")), "curves[0].points[1][0]: expected a number, got a string"},
        {"SecondCurveWrongType", text(doc("{\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]]}, [1, 2]")),
         "curves[1]: expected a curve (an object), got an array"},
        {"JointModesCount", text(doc("{\"kind\": \"bezier-spline\", \"points\": [[0, 0], [1, 1], [2, 1], [3, 0]], \"joints\": [\"smooth\"]}")),
         "curves[0].joints: expected 2 modes (one per joint: k + 1 for 1 patch), got 1"},
        {"JointModeUnknown", text(doc("{\"kind\": \"bezier-spline\", \"points\": [[0, 0], [1, 1], [2, 1], [3, 0]], \"joints\": [\"corner\", \"tangent\\n\"]}")),
         "curves[0].joints[1]: unknown joint mode \"tangent\\n\" (expected one of corner, smooth, symmetric, auto)"},
        {"OneDimensional", text(curve("hermite", "[[0, 0], [1], [2, 2]]")), "curves[0].points[1]: expected 2 or 3 numbers, got 1 number"},
        {"FourDimensional", text(curve("hermite", "[[0, 0, 0, 0], [1, 1, 1, 1]]")), "curves[0].points[0]: expected 2 or 3 numbers, got 4 numbers"},
        {"MixedDimensions", text(curve("bezier", "[[0, 0], [1, 1, 1]]")), "curves[0].points[1]: 3D point in a curve whose first point is 2D"},
        {"Overflow", text(curve("bezier", "[[0, 0], [1e309, 1]]")), "curves[0].points[1][0]: 1e309 is out of range for a number"},
        {"NegativeOverflow", text(curve("bezier", "[[0, -1e400], [1, 1]]")), "curves[0].points[0][1]: -1e400 is out of range for a number"},
        {"BeyondCoordinateLimit", text(curve("bezier", "[[0, 0], [1, 2e100]]")),
         "curves[0].points[1][1]: 2e+100 is out of range (coordinates are limited to 1e100 in magnitude)"},
        {"NaNLiteral", text(curve("bezier", "[[0, 0], [NaN, 1]]")), "line 1, column 68: not valid JSON"},
        {"InfinityLiteral", text(curve("bezier", "[[0, 0], [Infinity, 1]]")), "line 1, column 68: not valid JSON"},
        {"InvertedView", text("{\"splinelab\": 1, \"view\": {\"min\": [5, 5], \"max\": [0, 0]}, \"curves\": []}"),
         "view: min must be below and left of max (y up), got min [5, 5] and max [0, 0]"},
        // Text from the document inside a message stays on one line and short (found by document_fuzz).
        {"DuplicateKeyWithNewline", text(doc("{\"kind\": \"bezier\", \"points\": [[0, 0], [1, 1]], \"a\\nb\": 1, \"a\\nb\": 2}")),
         "curves[0]: duplicate key \"a\\nb\""},
        {"UnknownKeyWithEscapeOverflows", text("{\"splinelab\": 1, \"curves\": [], \"x\\u001by\": 1e999}"),
         "x\\u001by: 1e999 is out of range for a number"},
        {"KindWithNewlineAndLength", text(curve("line\\n" + std::string(200, 'k'), "[[0, 0], [1, 1]]")),
         "curves[0].kind: unknown kind \"line\\n" + std::string(58, 'k') + "...\" (expected one of"},
        {"DeepArrays", text(std::string(100000, '[')), "line 1, column 65: nested deeper than 64 levels"},
        {"DeepObjects", text(deepObjects), "line 1, column 321: nested deeper than 64 levels"},
        {"OverTheSizeLimit", sparse("{\"splinelab\": 1, \"curves\": [", off_t(300) << 20),
         "the file is 300 MiB, larger than the 256 MiB a document may be"},
        {"LargeHoleWithinTheLimit", sparse("", off_t(24) << 20), "line 1, column 1: not valid JSON"},
        {"Folder", [](const std::filesystem::path& p) { std::filesystem::create_directory(p); },
         "cannot open: it is a folder, not a document"},
        {"Missing", [](const std::filesystem::path&) {}, "cannot open: no such file"},
    };
}

class HostileDocument : public ::testing::TestWithParam<Hostile> {
protected:
    void SetUp() override {
        file_ = dir_ / "hostile.json";
        GetParam().make(file_);
        expected_ = file_.string() + ": " + GetParam().expected;
        before_ = dir_.entries();
    }
    RunResult run(const std::string& args) {
        // No display: the editor must refuse the document before it would open a window.
        return runShell("cd " + shellQuote(dir_.path().string()) + " && env -u DISPLAY -u WAYLAND_DISPLAY timeout -k 5 60 " + shellQuote(SPLINELAB_EXE) + " " + args, dir_.path());
    }
    // Exit 2 (not 124: no hang; not a signal: no crash), nothing on stdout, one line naming file and place,
    // and the folder as it was: no output and no temporary file.
    void expectRefused(const RunResult& r) {
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(r.out, "");
        const std::string prefix = "splinelab: " + expected_;
        EXPECT_EQ(r.err.substr(0, prefix.size()), prefix) << r.err;
        ASSERT_FALSE(r.err.empty());
        EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "exactly one line: " << r.err;
        EXPECT_EQ(dir_.entries(), before_) << "nothing written";
    }
    std::string file() const { return shellQuote(file_.string()); }

    ScratchDir dir_;
    std::filesystem::path file_;
    std::string expected_;
    std::vector<std::string> before_;
};

TEST_P(HostileDocument, ExportToAFile) { expectRefused(run("export " + file() + " -f svg -o out.svg")); }
TEST_P(HostileDocument, ExportToStandardOutput) { expectRefused(run("export " + file())); }
TEST_P(HostileDocument, Render) { expectRefused(run("render " + file() + " --size 64x48 -o out.png")); }
TEST_P(HostileDocument, EditorCommandLine) {
    if (std::string(GetParam().name) != "Missing") return expectRefused(run(file()));
    // Issue 24, item 4: a missing file is a new document in the editor (EditorNewDocument below): here, without a
    // display, the editor gets past the document and stops at the window, and writes nothing.
    const RunResult r = run(file());
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err.find("no such file"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("window"), std::string::npos) << r.err;
    EXPECT_EQ(dir_.entries(), before_) << "nothing written";
}

TEST_P(HostileDocument, EditorOpenLeavesTheOpenDocumentUntouched) {
    Document original = *parseDocument(kValid, "original.json").document;
    EditorState s = makeEditorState(original, (dir_ / "original.json").string(), {640, 480});
    ASSERT_TRUE(setPoint(s, PointRef{0, 1}, Point(1.5, 2.5, 0)));  // an unsaved edit that must survive
    const Document edited = s.doc;
    const std::uint64_t id = s.history.currentId();
    const std::string path = s.path, name = s.displayName;
    EXPECT_FALSE(openDocument(s, file_.string()));
    EXPECT_EQ(s.doc, edited);
    EXPECT_EQ(s.path, path);
    EXPECT_EQ(s.displayName, name);
    EXPECT_EQ(s.history.currentId(), id);
    EXPECT_EQ(s.history.undoCount(), 1u);
    EXPECT_TRUE(s.dirty());
    EXPECT_TRUE(s.status.error);
    EXPECT_EQ(s.status.text.substr(0, expected_.size()), expected_) << s.status.text;
    EXPECT_EQ(s.status.text.find('\n'), std::string::npos) << s.status.text;
    // And undo still reaches the document as it was before the edit.
    ASSERT_TRUE(undo(s));
    EXPECT_EQ(s.doc, original);
    EXPECT_EQ(dir_.entries(), before_);
}

INSTANTIATE_TEST_SUITE_P(EveryKind, HostileDocument, ::testing::ValuesIn(hostileDocuments()),
                         [](const auto& info) { return std::string(info.param.name); });

// Issue 24, item 4: `splinelab missing.json` starts a new, empty document there, which saving creates.
TEST(EditorNewDocument, AMissingFileStartsANewDocumentThatSavingCreates) {
    ScratchDir dir;
    const std::string path = (dir / "new.json").string();
    EditLoadResult r = loadDocumentOrStartNew(path);
    ASSERT_TRUE(r.loaded.document.has_value()) << r.loaded.error;
    EXPECT_TRUE(r.isNew);
    EXPECT_TRUE(r.loaded.document->curves.empty());
    EditorState s = makeEditorState(std::move(*r.loaded.document), path, {640, 480});
    newDocumentAt(s, path);
    EXPECT_EQ(s.path, path);
    EXPECT_EQ(s.displayName, "new.json");
    EXPECT_EQ(s.status.text, "a new document: add a curve from the Curve menu; saving (Ctrl+S) creates " + path);
    EXPECT_TRUE(dir.entries().empty()) << "nothing written before the save";
    ASSERT_TRUE(addCurve(s, CurveKind::Bezier)) << s.status.text;
    ASSERT_TRUE(saveDocument(s)) << s.status.text;
    const LoadResult back = loadDocument(path);
    ASSERT_TRUE(back.document.has_value()) << back.error;
    EXPECT_EQ(*back.document, s.doc);
    EXPECT_EQ(back.document->curves.size(), 1u);
    // An existing document loads as before, and is not new.
    const EditLoadResult again = loadDocumentOrStartNew(path);
    EXPECT_FALSE(again.isNew);
    ASSERT_TRUE(again.loaded.document.has_value());
    EXPECT_EQ(*again.loaded.document, s.doc);
}

// Where no new document can start, the editor's command line refuses, located, with exit status 2 and nothing
// written: a missing folder, a path through a file, a dangling link (something is there), an unreadable file.
TEST(EditorNewDocument, WhereNoneCanStartTheCommandLineRefusesLocated) {
    ScratchDir dir;
    writeText(dir / "plain.txt", "not a folder");
    std::filesystem::create_symlink(dir / "gone.json", dir / "link.json");
    writeText(dir / "locked.json", kValid);
    std::filesystem::permissions(dir / "locked.json", std::filesystem::perms::none);
    const std::vector<std::string> before = dir.entries();
    auto run = [&](const std::string& doc) {
        return runShell("cd " + shellQuote(dir.path().string()) + " && env -u DISPLAY -u WAYLAND_DISPLAY timeout -k 5 60 " +
                            shellQuote(SPLINELAB_EXE) + " " + shellQuote(doc),
                        dir.path());
    };
    expectBadInput(run("no-folder/new.json"), "no-folder/new.json: cannot start a new document: no folder no-folder");
    expectBadInput(run("plain.txt/new.json"), "plain.txt/new.json: cannot open: ");
    expectBadInput(run("link.json"), "link.json: cannot open: no such file");
    if (::geteuid() != 0) expectBadInput(run("locked.json"), "locked.json: cannot open: Permission denied");  // root reads it
    EXPECT_EQ(dir.entries(), before) << "nothing written";
    for (const char* doc : {"no-folder/new.json", "plain.txt/new.json", "link.json"})
        EXPECT_FALSE(loadDocumentOrStartNew((dir / doc).string()).loaded.document.has_value()) << doc;
}

// The harness itself: a valid document passes each command, so the refusals above are the documents' doing.
TEST(HostileDocumentControl, AValidDocumentIsAccepted) {
    ScratchDir dir;
    writeText(dir / "ok.json", kValid);
    const std::string exe = "cd " + shellQuote(dir.path().string()) + " && timeout -k 5 60 " + shellQuote(SPLINELAB_EXE);
    EXPECT_EQ(runShell(exe + " export ok.json -f svg -o out.svg", dir.path()).status, 0);
    EXPECT_EQ(runShell(exe + " render ok.json --size 64x48 -o out.png", dir.path()).status, 0);
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"ok.json", "out.png", "out.svg"}));
    EditorState s = makeEditorState(Document{}, "", {640, 480});
    EXPECT_TRUE(openDocument(s, (dir / "ok.json").string()));
    EXPECT_EQ(s.doc.curves.size(), 1u);
}

}  // namespace
