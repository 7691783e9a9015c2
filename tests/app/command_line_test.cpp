// The command line as a user meets it: every option's check through the real executable, with its one-line
// message and exit status 2 before anything is read or drawn, the values at the edges of each range accepted,
// and --help naming every command the README's "Command line" section lists.
#include <gtest/gtest.h>

#include <cstdint>
#include <regex>
#include <set>
#include <sstream>

#include "io_test_support.hpp"

using namespace splinelab::iotest;

namespace {

const char* kDoc = R"({"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0, 0], [1, 2], [3, 0]]}]})";
const std::string kHelpHint = " (see splinelab --help)";
const std::string kLayers = "curve, points, polygon, construction, tangents, grid, labels, comb, badges, weights, influence, bounds, extrema, inflections, ui";

class CommandLine : public ::testing::Test {
protected:
    void SetUp() override { writeText(dir_ / "doc.json", kDoc); }
    // Run in the scratch folder with no display, so that no editor window can open.
    RunResult run(const std::string& args) {
        return runShell("cd " + shellQuote(dir_.path().string()) + " && env -u DISPLAY -u WAYLAND_DISPLAY timeout 60 " +
                            shellQuote(SPLINELAB_EXE) + " " + args,
                        dir_.path());
    }
    // Exit 2, nothing on stdout, exactly "splinelab: <message>\n" on stderr, and no output file.
    void expectRefused(const std::string& args, const std::string& message) {
        SCOPED_TRACE(args);
        const RunResult r = run(args);
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err, "splinelab: " + message + "\n");
        EXPECT_EQ(dir_.entries(), std::vector<std::string>{"doc.json"}) << "nothing written";
    }
    // The width and height a PNG's IHDR chunk states (bytes 16..23, big-endian).
    std::pair<std::uint32_t, std::uint32_t> pngSize(const std::string& name) {
        const std::string png = readText(dir_ / name);
        if (png.size() < 24) return {0, 0};
        auto be32 = [&](std::size_t at) {
            std::uint32_t v = 0;
            for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(png[at + i]);
            return v;
        };
        return {be32(16), be32(20)};
    }
    ScratchDir dir_;
};

// ---- WxH: render --size and the editor's --window share one check ----

TEST_F(CommandLine, SizeOutsideWxHIsRefused) {
    for (const std::string size : {"0x10", "10x0", "10", "x10", "10x", "20000x10", "10x16385", "-5x10", "1e3x10",
                                   "10x10x10", "10X10", " 10x10", "10x10 ", "000001x10", "abc", ""}) {
        const std::string expected = "expected WxH with W and H in 1..16384, got '" + size + "'" + kHelpHint;
        expectRefused("render doc.json -o out.png --size " + shellQuote(size), "--size: " + expected);
        expectRefused("doc.json --window " + shellQuote(size), "--window: " + expected);
    }
}

TEST_F(CommandLine, SizeAtTheEdgesIsDrawnAtThatSize) {
    const std::pair<const char*, std::pair<std::uint32_t, std::uint32_t>> cases[] = {
        {"1x1", {1, 1}}, {"16384x1", {16384, 1}}, {"1x16384", {1, 16384}}, {"00017x9", {17, 9}}};
    for (const auto& [size, expected] : cases) {
        SCOPED_TRACE(size);
        const RunResult r = run("render doc.json -o out.png --size " + std::string(size));
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(pngSize("out.png"), expected);
    }
    ASSERT_EQ(run("render doc.json -o out.png").status, 0);
    EXPECT_EQ(pngSize("out.png"), (std::pair<std::uint32_t, std::uint32_t>{1280, 720})) << "the default size";
}

TEST_F(CommandLine, HelpShowsTheDefaultSizes) {
    EXPECT_NE(run("render --help").out.find("--size WxH=1280x720"), std::string::npos);
    EXPECT_NE(run("--help").out.find("--window WxH=1280x720"), std::string::npos);
}

// ---- render --mu, --show, --theme ----

TEST_F(CommandLine, MuOutsideTheUnitIntervalIsRefused) {
    for (const std::string mu : {"1.5", "-0.1", "1.0000001", "nan", "inf", "abc", "0.5x", "0.5 ", ""})
        expectRefused("render doc.json -o out.png --mu " + shellQuote(mu),
                      "--mu: mu must be in [0, 1], got '" + mu + "'" + kHelpHint);
    for (const char* mu : {"0", "1", "0.25"}) {
        SCOPED_TRACE(mu);
        EXPECT_EQ(run("render doc.json -o out.png --size 40x30 --mu " + std::string(mu)).status, 0);
    }
}

TEST_F(CommandLine, UnknownOrEmptyLayersAreRefused) {
    const std::pair<const char*, std::string> cases[] = {
        {"curve,bogus", "unknown layer 'bogus' (expected a comma list of " + kLayers + ")"},
        {"Curve", "unknown layer 'Curve' (expected a comma list of " + kLayers + ")"},
        {",curve", "unknown layer '' (expected a comma list of " + kLayers + ")"},
        {"curve,,points", "unknown layer '' (expected a comma list of " + kLayers + ")"},
        {"curve,", "empty layer name in 'curve,'"},
        {"", "empty layer name in ''"},
    };
    for (const auto& [list, message] : cases)
        expectRefused("render doc.json -o out.png --show " + shellQuote(list), "--show: " + message + kHelpHint);
    for (const char* list : {"curve", "curve,points,polygon,construction,tangents,grid,ui", "ui", "grid,grid",
                             "labels,comb,badges"}) {
        SCOPED_TRACE(list);
        EXPECT_EQ(run("render doc.json -o out.png --size 40x30 --show " + std::string(list)).status, 0);
    }
}

TEST_F(CommandLine, CombScaleMustBeAPositiveNumber) {
    for (const char* scale : {"0", "-1", "inf", "nan", "1e400"})
        expectRefused("render doc.json -o out.png --show comb --comb-scale " + std::string(scale),
                      "--comb-scale: comb scale must be a finite number > 0, got " + std::string(scale) + kHelpHint);
    expectRefused("render doc.json -o out.png --comb-scale x", "--comb-scale: comb scale must be a number, got x" + kHelpHint);
    EXPECT_EQ(run("render doc.json -o out.png --size 40x30 --show curve,comb --comb-scale 0.5").status, 0);
}

TEST_F(CommandLine, ShowCurveAloneDrawsOnlyTheCurve) {
    // With --show naming no grid, points or polygon, a view far from the curve leaves the image one colour;
    // with the grid named, it does not: the list is what is drawn.
    writeText(dir_ / "doc.json", R"({"splinelab": 1, "view": {"min": [100, 100], "max": [140, 130]},
        "curves": [{"kind": "bezier", "points": [[0, 0], [1, 2], [3, 0]]}]})");
    ASSERT_EQ(run("render doc.json -o curve.png --size 40x30 --show curve").status, 0);
    ASSERT_EQ(run("render doc.json -o grid.png --size 40x30 --show curve,grid").status, 0);
    EXPECT_NE(readText(dir_ / "curve.png"), readText(dir_ / "grid.png"));
}

TEST_F(CommandLine, ThemeOtherThanLightOrDarkIsRefused) {
    for (const std::string theme : {"purple", "Dark", "dark ", ""})
        expectRefused("render doc.json -o out.png --theme " + shellQuote(theme),
                      "--theme: expected light or dark, got '" + theme + "'" + kHelpHint);
    ASSERT_EQ(run("render doc.json -o light.png --size 40x30 --theme light").status, 0);
    ASSERT_EQ(run("render doc.json -o default.png --size 40x30").status, 0);
    ASSERT_EQ(run("render doc.json -o dark.png --size 40x30 --theme dark").status, 0);
    EXPECT_EQ(readText(dir_ / "light.png"), readText(dir_ / "default.png")) << "light is the default";
    EXPECT_NE(readText(dir_ / "light.png"), readText(dir_ / "dark.png"));
}

// ---- export --format, --samples, --tolerance ----

TEST_F(CommandLine, UnknownFormatIsRefused) {
    for (const std::string format : {"png", "CSV", ""})
        expectRefused("export doc.json --format " + shellQuote(format),
                      "--format: " + format + " not in {csv,json,svg,obj}" + kHelpHint);
}

TEST_F(CommandLine, SamplesOutsideTheRangeAreRefused) {
    for (const char* n : {"1", "0", "-5", "10000001", "2.5", "many"})
        expectRefused("export doc.json --samples " + std::string(n),
                      "--samples: Value " + std::string(n) + " not in range 2 to 10000000" + kHelpHint);
    // Both ends of the range: 2 points are the curve's ends.
    const RunResult two = run("export doc.json --samples 2");
    EXPECT_EQ(two.status, 0) << two.err;
    EXPECT_EQ(two.out, "curve,t,x,y\n0,0,0,0\n0,1,3,0\n");
}

TEST_F(CommandLine, SamplesAndToleranceExcludeEachOther) {
    expectRefused("export doc.json --samples 3 --tolerance 0.1", "--samples excludes --tolerance" + kHelpHint);
    expectRefused("export doc.json -t 0.1 -n 3", "--samples excludes --tolerance" + kHelpHint);
}

TEST_F(CommandLine, ToleranceThatIsNotAPositiveNumberIsRefused) {
    for (const char* t : {"0", "-1", "-0", "inf", "nan", "1e400", "-1e400"})
        expectRefused("export doc.json --tolerance " + std::string(t),
                      "--tolerance: tolerance must be a finite number > 0, got " + std::string(t) + kHelpHint);
    for (const std::string t : {"1x", "abc", "0.1 ", ""})
        expectRefused("export doc.json --tolerance " + shellQuote(t),
                      "--tolerance: tolerance must be a number, got " + t + kHelpHint);
}

TEST_F(CommandLine, OptionsAreCheckedBeforeTheDocumentIsRead) {
    expectRefused("render missing.json -o out.png --size 0x0",
                  "--size: expected WxH with W and H in 1..16384, got '0x0'" + kHelpHint);
    expectRefused("export missing.json --format png", "--format: png not in {csv,json,svg,obj}" + kHelpHint);
    expectRefused("missing.json --window 1", "--window: expected WxH with W and H in 1..16384, got '1'" + kHelpHint);
}

// ---- convert --to, --keep, --curve ----

TEST_F(CommandLine, ConvertOptionsAreChecked) {
    const std::string kinds = "bezier,bezier-spline,hermite,quadratic,parabola,polynomial,bspline,natural-cubic,catmull-rom";
    for (const std::string kind : {"spline", "nurbs", "BSpline", ""})
        expectRefused("convert doc.json --to " + shellQuote(kind), "--to: " + kind + " not in {" + kinds + "}" + kHelpHint);
    expectRefused("convert doc.json", "--to is required" + kHelpHint);
    expectRefused("convert --to bspline", "DOC is required" + kHelpHint);
    for (const std::string keep : {"both", "Shape", ""})
        expectRefused("convert doc.json --to bspline --keep " + shellQuote(keep), "--keep: " + keep + " not in {shape,points}" + kHelpHint);
    expectRefused("convert doc.json --to bspline --curve", "--curve: 1 required NAME|INDEX missing" + kHelpHint);
    expectRefused("convert doc.json --to bspline --curve 1", "--curve 1: no curve has that name, and it is not an index from 0 to 0");
    expectRefused("convert doc.json --to bspline --bogus", "The following argument was not expected: --bogus" + kHelpHint);
    expectRefused("convert doc.json --to bspline -o out.json --keep nothing", "--keep: nothing not in {shape,points}" + kHelpHint);
    // The edges accepted: every kind, both keeps, the curve by index.
    for (const std::string kind : {"bezier", "bspline", "hermite", "bezier-spline"}) {
        const RunResult r = run("convert doc.json --to " + kind + " --keep shape --curve 0");
        EXPECT_EQ(r.status, 0) << kind << ": " << r.err;
    }
    EXPECT_EQ(run("convert doc.json --to catmull-rom --keep points").status, 0);
}

// ---- --help ----

// The commands the README's "Command line" block shows: "splinelab NAME ..." lines whose NAME is a word.
std::set<std::string> readmeCommands() {
    const std::string readme = readText(std::string(SPLINELAB_SOURCE_DIR) + "/README.md");
    const std::size_t section = readme.find("\n## Command line");
    const std::size_t open = readme.find("```\n", section), close = readme.find("\n```", open + 4);
    std::istringstream block(readme.substr(open + 4, close - open - 4));
    std::set<std::string> names;
    const std::regex command(R"(^splinelab ([a-z][a-z-]*)\b)");
    std::smatch m;
    for (std::string line; std::getline(block, line);)
        if (std::regex_search(line, m, command)) names.insert(m[1]);
    return names;
}

TEST_F(CommandLine, HelpListsEveryCommand) {
    const std::set<std::string> commands = readmeCommands();
    ASSERT_TRUE(commands.count("export") && commands.count("render")) << "the README's block was found";
    const RunResult help = run("--help");
    ASSERT_EQ(help.status, 0) << help.err;
    const std::size_t list = help.out.find("Subcommands:");
    ASSERT_NE(list, std::string::npos) << help.out;
    std::set<std::string> listed;
    std::istringstream lines(help.out.substr(list));
    const std::regex entry(R"(^  ([a-z][a-z-]*)\s)");
    std::smatch m;
    for (std::string line; std::getline(lines, line);)
        if (std::regex_search(line, m, entry)) listed.insert(m[1]);
    EXPECT_EQ(listed, commands);
    for (const std::string& name : commands) {
        SCOPED_TRACE(name);
        const RunResult own = run(name + " --help");
        EXPECT_EQ(own.status, 0) << own.err;
        EXPECT_NE(own.out.find("Usage:"), std::string::npos);
    }
}

}  // namespace
