// `splinelab measure` as a user runs it: the JSON shape, the text paragraphs, --curve, -o, and bad input (exit 2).
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "curves/joint_modes.hpp"
#include "io/document.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

// A straight cubic (the chord (0,0)-(3,4), length 5), a 3D quadratic Bezier, a chain with equal handles at its
// joint, and the cusp x' = 3 (1 - 2 mu)^2, y' = 3 (1 - 2 mu).
const char* kDoc = R"({"splinelab": 1, "curves": [
    {"name": "line", "kind": "bezier", "points": [[0, 0], [1, 1.3333333333333333], [2, 2.6666666666666665], [3, 4]]},
    {"kind": "bezier", "points": [[0, 0, 0], [1, 2, 4], [2, 0, 0]]},
    {"name": "s", "kind": "bezier-spline", "points": [[0, 0], [1, 1], [2, 1], [3, 0], [4, -1], [5, -1], [6, 0]]},
    {"name": "2", "kind": "bezier", "points": [[0, 0], [1, 1], [0, 1], [1, 0]]}]})";

class MeasureCli : public CommandOnDocument {
protected:
    MeasureCli() : CommandOnDocument(SPLINELAB_EXE, kDoc) {}
};

TEST_F(MeasureCli, JsonHasTheIssuesShapeAndTheMathematicsValues) {
    const RunResult r = run("measure " + doc() + " --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["splinelab_measure"], 1);
    ASSERT_EQ(j["curves"].size(), 4u);
    for (size_t i = 0; i < 4; ++i) {
        const auto& c = j["curves"][i];
        EXPECT_EQ(c["index"], i);
        for (const char* key : {"name", "kind", "domain", "length", "bounds", "extrema", "inflections", "joints", "curvature"})
            EXPECT_TRUE(c.contains(key)) << key;
    }
    const auto& line = j["curves"][0];
    EXPECT_EQ(line["name"], "line");
    EXPECT_EQ(line["kind"], "bezier");
    EXPECT_EQ(line["domain"], nlohmann::json::array({0, 1}));
    EXPECT_NEAR(line["length"].get<double>(), 5.0, 5e-9);
    EXPECT_EQ(line["bounds"]["min"], nlohmann::json::array({0, 0}));
    EXPECT_EQ(line["bounds"]["max"], nlohmann::json::array({3, 4}));
    EXPECT_LT(line["curvature"]["max"].get<double>(), 1e-12);  // straight, up to rounding
    // The 3D quadratic: z = 8 mu (1 - mu) peaks at mu = 1/2 with z = 2; y likewise with y = 1; three coordinates.
    const auto& q = j["curves"][1];
    EXPECT_EQ(q["bounds"]["max"], nlohmann::json::array({2, 1, 2}));
    ASSERT_EQ(q["extrema"].size(), 2u);
    EXPECT_EQ(q["extrema"][0]["t"], 0.5);
    EXPECT_EQ(q["extrema"][0]["axis"], "y");
    EXPECT_EQ(q["extrema"][1]["axis"], "z");
    EXPECT_EQ(q["extrema"][1]["point"], nlohmann::json::array({1, 1, 2}));
    EXPECT_TRUE(q["inflections"].empty());
    EXPECT_TRUE(q["joints"].empty());
    // The chain: one joint, C1 and G1, and an inflection at it.
    const auto& s = j["curves"][2];
    ASSERT_EQ(s["joints"].size(), 1u);
    EXPECT_EQ(s["joints"][0]["t"], 1);
    EXPECT_EQ(s["joints"][0]["point"], nlohmann::json::array({3, 0}));
    EXPECT_EQ(s["joints"][0]["continuity"], "C1");
    EXPECT_EQ(s["joints"][0]["geometric"], "G1");
    ASSERT_EQ(s["inflections"].size(), 1u);
    EXPECT_EQ(s["inflections"][0]["t"], 1);
    // The cusp: no maximum curvature.
    EXPECT_TRUE(j["curves"][3]["curvature"].is_null());
}

TEST_F(MeasureCli, TextIsOneParagraphPerCurve) {
    const RunResult r = run("measure " + doc());
    ASSERT_EQ(r.status, 0) << r.err;
    size_t paragraphs = 1, at = 0;
    while ((at = r.out.find("\n\n", at)) != std::string::npos) ++paragraphs, at += 2;
    EXPECT_EQ(paragraphs, 4u);
    EXPECT_EQ(r.out.rfind("curve 0 \"line\": bezier, 2D", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("length 5"), std::string::npos);
    EXPECT_NE(r.out.find("t = 1, (3, 0): C1, G1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("unbounded"), std::string::npos);
}

TEST_F(MeasureCli, CurveByNameThenIndexAndOutputFile) {
    RunResult r = run("measure " + doc() + " --curve s --format json");
    ASSERT_EQ(r.status, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["curves"].size(), 1u);
    EXPECT_EQ(j["curves"][0]["index"], 2);
    // "2" is a name first (curve 3 is called "2"), "1" an index.
    r = run("measure " + doc() + " --curve 2 --format json");
    EXPECT_EQ(nlohmann::json::parse(r.out)["curves"][0]["index"], 3);
    r = run("measure " + doc() + " --curve 1 --format json");
    EXPECT_EQ(nlohmann::json::parse(r.out)["curves"][0]["index"], 1);
    const auto out = dir_ / "m.json";
    r = run("measure " + doc() + " -f json -o " + shellQuote(out.string()));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(readText(out), run("measure " + doc() + " -f json").out);
    EXPECT_EQ(dir_.entries(), (std::vector<std::string>{"doc.json", "m.json"}));
}

TEST_F(MeasureCli, BadUsageAndBadDocuments) {
    expectBadInput(run("measure"), "DOC");
    expectBadInput(run("measure " + doc() + " --curve 4"), "--curve 4: no curve has that name, and it is not an index from 0 to 3");
    expectBadInput(run("measure " + doc() + " --curve nope"), "--curve nope");
    expectBadInput(run("measure " + doc() + " --format csv"), "--format");
    expectBadInput(run("measure " + doc() + " --no-such-flag"), "no-such-flag");
    const auto bad = dir_ / "bad.json";
    writeText(bad, "{\"splinelab\": 1, \"curves\": [{\"kind\": \"bezier\", \"points\": [[0, 0], [1]]}]}");
    expectBadInput(run("measure " + shellQuote(bad.string())), bad.string() + ": curves[0].points[1]: expected 2 or 3 numbers");
    expectBadInput(run("measure " + shellQuote((dir_ / "missing.json").string())), "missing.json: cannot open");
    expectBadInput(run("measure " + doc() + " -o " + shellQuote((dir_ / "no" / "m.txt").string())), "cannot write");
    writeText(bad, "{\"splinelab\": 1, \"curves\": []}");
    expectBadInput(run("measure " + shellQuote(bad.string()) + " --curve 0"), "the document has no curves");
    const RunResult empty = run("measure " + shellQuote(bad.string()) + " --format json");
    EXPECT_EQ(empty.status, 0);
    EXPECT_EQ(nlohmann::json::parse(empty.out)["curves"].size(), 0u);
}

}  // namespace

namespace {

// A document as the editor leaves it after the modes were set (joint_modes.hpp applies them): a smooth joint
// measures at least G1, a symmetric and an auto joint at least C1, a corner with a kink C0 and G0.
TEST(MeasureCliJointModes, SmoothIsAtLeastG1AndSymmetricAtLeastC1) {
    Curve c;
    c.kind = CurveKind::BezierSpline;
    c.name = "modes";
    c.points = {Point(0, 0, 0),    Point(10, 20, 0), Point(30, 25, 0), Point(40, 0, 0),   Point(55, -20, 0),
                Point(70, -5, 0),  Point(80, 10, 0), Point(90, 30, 0), Point(105, 20, 0), Point(120, 0, 0),
                Point(130, -9, 0), Point(140, 7, 0), Point(150, 0, 0)};
    setJointMode(c, 1, JointMode::Smooth);
    setJointMode(c, 2, JointMode::Symmetric);
    setJointMode(c, 3, JointMode::Auto);
    Document d;
    d.curves.push_back(c);
    ScratchDir dir;
    const std::string path = (dir / "modes.json").string();
    writeText(path, serializeDocument(d));
    const RunResult r = runShell(shellQuote(SPLINELAB_EXE) + " measure " + shellQuote(path) + " --format json", dir.path());
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json joints = nlohmann::json::parse(r.out)["curves"][0]["joints"];
    ASSERT_EQ(joints.size(), 3u);
    auto rank = [](const nlohmann::json& v) { return v.get<std::string>()[1] - '0'; };
    EXPECT_GE(rank(joints[0]["geometric"]), 1) << joints[0];
    EXPECT_EQ(joints[0]["continuity"], "C0") << "unequal handle lengths";
    EXPECT_GE(rank(joints[1]["continuity"]), 1) << joints[1];
    EXPECT_GE(rank(joints[2]["continuity"]), 1) << joints[2];
    // The same curve with every joint a corner (as typed): the kinks are there, C0 and G0.
    Document corners;
    corners.curves.push_back(c);
    corners.curves[0].jointModes.clear();
    corners.curves[0].points[2] = Point(30, 45, 0);
    writeText(path, serializeDocument(corners));
    const RunResult k = runShell(shellQuote(SPLINELAB_EXE) + " measure " + shellQuote(path) + " --format json", dir.path());
    ASSERT_EQ(k.status, 0) << k.err;
    EXPECT_EQ(nlohmann::json::parse(k.out)["curves"][0]["joints"][0]["geometric"], "G0");
}

}  // namespace
