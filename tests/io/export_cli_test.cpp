// `splinelab export` as a user runs it: exit status 0 or 2, one line on stderr, nothing written on failure.
#include <gtest/gtest.h>

#include "io/document.hpp"
#include "io/export.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

const char* kDoc = R"({"splinelab": 1, "curves": [
    {"kind": "bezier", "points": [[0, 0], [1, 2], [3, 2], [4, 0]]},
    {"kind": "hermite", "points": [[0, 0, 0], [1, 1, 1], [2, 0, 2]]}]})";

class ExportCli : public CommandOnDocument {
protected:
    ExportCli() : CommandOnDocument(SPLINELAB_EXE, kDoc) {}
};

TEST_F(ExportCli, CsvToStdout) {
    const RunResult r = run("export " + doc() + " --samples 3");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    // Bezier at t = 1/2: (2, 1.5), the Bernstein sum; Hermite of 3 knots: t in [0, 2], knots at 0, 1, 2.
    EXPECT_EQ(r.out, "curve,t,x,y,z\n0,0,0,0,0\n0,0.5,2,1.5,0\n0,1,4,0,0\n1,0,0,0,0\n1,1,1,1,1\n1,2,2,0,2\n");
}

TEST_F(ExportCli, EveryFormatMatchesTheLibrary) {
    const Document d = *parseDocument(kDoc, "x").document;
    const std::pair<const char*, ExportFormat> formats[] = {
        {"csv", ExportFormat::Csv}, {"json", ExportFormat::Json}, {"svg", ExportFormat::Svg}, {"obj", ExportFormat::Obj}};
    for (const auto& [name, format] : formats) {
        SCOPED_TRACE(name);
        const RunResult r = run("export " + doc() + " --format " + name + " --tolerance 0.01");
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.out, exportDocument(d, format, ExportSampling{0, 0.01}));
    }
}

TEST_F(ExportCli, DefaultIsCsvAtTheDefaultTolerance) {
    const Document d = *parseDocument(kDoc, "x").document;
    const RunResult r = run("export " + doc());
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, exportDocument(d, ExportFormat::Csv, ExportSampling{0, defaultExportTolerance(effectiveView(d))}));
}

TEST_F(ExportCli, OutputFileIsWrittenAndNothingElse) {
    const auto out = dir_ / "out.svg";
    const RunResult r = run("export " + doc() + " -f svg -o " + shellQuote(out.string()));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(readText(out), exportDocument(*parseDocument(kDoc, "x").document, ExportFormat::Svg, ExportSampling{}));
    EXPECT_EQ(dir_.entries(), (std::vector<std::string>{"doc.json", "out.svg"})) << "no temporary file left";
}

TEST_F(ExportCli, HelpAndVersion) {
    const RunResult help = run("export --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--samples"), std::string::npos);
    EXPECT_NE(help.out.find("diagonal / 6000"), std::string::npos) << "the default tolerance is documented";
    const RunResult top = run("--help");
    EXPECT_EQ(top.status, 0);
    EXPECT_NE(top.out.find("export"), std::string::npos);
    const RunResult version = run("--version");
    EXPECT_EQ(version.status, 0);
    EXPECT_EQ(version.out.rfind("splinelab ", 0), 0u) << version.out;
}

TEST_F(ExportCli, BadUsage) {
    expectBadInput(run("export"), "DOC");
    expectBadInput(run("export " + doc() + " --samples 1"), "--samples");
    expectBadInput(run("export " + doc() + " --samples 0"), "--samples");
    expectBadInput(run("export " + doc() + " --samples -5"), "--samples");
    expectBadInput(run("export " + doc() + " --samples many"), "--samples");
    expectBadInput(run("export " + doc() + " --samples 3 --tolerance 0.1"), "excludes");
    expectBadInput(run("export " + doc() + " --tolerance 0"), "--tolerance");
    expectBadInput(run("export " + doc() + " --tolerance -1"), "--tolerance");
    expectBadInput(run("export " + doc() + " --tolerance inf"), "--tolerance");
    expectBadInput(run("export " + doc() + " --tolerance nan"), "--tolerance");
    expectBadInput(run("export " + doc() + " --tolerance 1x"), "--tolerance");
    expectBadInput(run("export " + doc() + " --format png"), "--format");
    expectBadInput(run("export " + doc() + " --no-such-flag"), "no-such-flag");
}

TEST_F(ExportCli, ByArcLength) {
    // The bezier (0,0), (1,2), (3,2), (4,0) as the library places its rows; the run writes those exact rows.
    const Document d = *parseDocument(kDoc, "x").document;
    ExportSampling spacing;
    spacing.spacing = 0.75;
    RunResult r = run("export " + doc() + " --spacing 0.75");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, exportDocument(d, ExportFormat::Csv, spacing));
    EXPECT_EQ(r.out.rfind("curve,t,x,y,z\n0,0,0,0,0\n", 0), 0u) << r.out;
    ExportSampling even;
    even.samples = 5;
    even.arcLength = true;
    r = run("export " + doc() + " --samples 5 --arc-length --format json");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, exportDocument(d, ExportFormat::Json, even));
    EXPECT_NE(r.out, exportDocument(d, ExportFormat::Json, ExportSampling{5, 0}));
    r = run("export " + doc() + " --spacing 0.5 -f obj");
    EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(ExportCli, ArcLengthUsageErrors) {
    expectBadInput(run("export " + doc() + " --spacing 1 --format svg"), "svg keeps the exact path");
    expectBadInput(run("export " + doc() + " --samples 4 --arc-length --format svg"), "svg keeps the exact path");
    expectBadInput(run("export " + doc() + " --spacing 1 --samples 4"), "excludes");
    expectBadInput(run("export " + doc() + " --spacing 1 --tolerance 0.1"), "excludes");
    expectBadInput(run("export " + doc() + " --arc-length"), "requires --samples");
    expectBadInput(run("export " + doc() + " --arc-length --tolerance 0.1"), "--arc-length");
    expectBadInput(run("export " + doc() + " --spacing 0"), "spacing must be a finite number > 0, got 0");
    expectBadInput(run("export " + doc() + " --spacing -2"), "spacing must be a finite number > 0");
    expectBadInput(run("export " + doc() + " --spacing nan"), "spacing must be a finite number > 0");
    expectBadInput(run("export " + doc() + " --spacing inf"), "spacing must be a finite number > 0");
    expectBadInput(run("export " + doc() + " --spacing wide"), "spacing must be a number, got wide");
    expectBadInput(run("export " + doc() + " --spacing 1e-9"), "more than 10000000 points");
}

TEST_F(ExportCli, InvalidDocument) {
    const auto bad = dir_ / "bad.json";
    writeText(bad, "{\"splinelab\": 1, \"curves\": [{\"kind\": \"bezier\", \"points\": [[0, 0], [1]]}]}");
    expectBadInput(run("export " + shellQuote(bad.string())), bad.string() + ": curves[0].points[1]: expected 2 or 3 numbers");
    writeText(bad, "{\"splinelab\": 1,\n\"curves\": [");
    expectBadInput(run("export " + shellQuote(bad.string())), bad.string() + ": line 2, column 12: not valid JSON");
}

TEST_F(ExportCli, UnreadableDocument) {
    expectBadInput(run("export " + shellQuote((dir_ / "missing.json").string())), "missing.json: cannot open");
    expectBadInput(run("export " + shellQuote(dir_.path().string())), "it is a folder");
}

TEST_F(ExportCli, UnwritableOutputWritesNothing) {
    const auto target = dir_ / "no-such-folder" / "out.csv";
    expectBadInput(run("export " + doc() + " -o " + shellQuote(target.string())), "cannot write " + target.string());
    EXPECT_FALSE(std::filesystem::exists(dir_ / "no-such-folder"));
    std::filesystem::create_directory(dir_ / "folder");
    expectBadInput(run("export " + doc() + " -o " + shellQuote((dir_ / "folder").string())), "it is a folder");
    EXPECT_TRUE(std::filesystem::is_empty(dir_ / "folder"));
    EXPECT_EQ(dir_.entries(), (std::vector<std::string>{"doc.json", "folder"}));
}

TEST_F(ExportCli, ReadOnlyFolderWritesNothing) {
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
    const auto ro = dir_ / "ro";
    std::filesystem::create_directory(ro);
    writeText(ro / "out.csv", "old");
    std::filesystem::permissions(ro, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    const RunResult r = run("export " + doc() + " -o " + shellQuote((ro / "out.csv").string()));
    std::filesystem::permissions(ro, std::filesystem::perms::owner_all);
    expectBadInput(r, "Permission denied");
    EXPECT_EQ(readText(ro / "out.csv"), "old");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(ro), std::filesystem::directory_iterator()), 1);
}

TEST_F(ExportCli, InvalidDocumentLeavesAnExistingOutputAlone) {
    const auto bad = dir_ / "bad.json";
    writeText(bad, "{\"splinelab\": 3, \"curves\": []}");
    const auto out = dir_ / "out.csv";
    writeText(out, "previous export");
    expectBadInput(run("export " + shellQuote(bad.string()) + " -o " + shellQuote(out.string())), "version 3 is newer");
    EXPECT_EQ(readText(out), "previous export");
}

}  // namespace
