// `splinelab convert` as a user runs it: the document written back with the curve (or every curve) converted, the
// shape kept exactly (dense evaluation of the loaded result against the original), --curve by name and index,
// stdout against -o (atomic), --keep points, and every refusal with its one-line message and exit status 2.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/document.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

const char* kDoc = R"({"splinelab": 1, "view": {"min": [-10, -10], "max": [410, 210]}, "curves": [
    {"name": "s", "kind": "bezier-spline", "points": [[0, 0], [50, 100], [100, 100], [150, 0], [200, -100], [250, -100], [300, 0]]},
    {"kind": "natural-cubic", "points": [[0, 0], [100, 150], [250, 100], [300, 0]], "end_tangents": [null, [0, -50]]},
    {"name": "nurbs", "kind": "bspline", "degree": 2, "points": [[1, 0], [1, 1], [0, 1]], "weights": [1, 0.7071067811865476, 1]},
    {"kind": "catmull-rom", "points": [[0, 0, 0], [10, 15, 5], [11, 15, 5], [25, 10, -5]]},
    {"name": "2", "kind": "catmull-rom", "alpha": 0, "closed": true, "points": [[0, 0], [100, 0], [100, 100], [0, 100]]}]})";

double sizeOf(const Curve& c) {
    double s = 1;
    for (const Point& p : c.points) s = std::max({s, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return s;
}

// The largest distance between the curves at 200 parameters per unit of a domain both share, in units of a's size.
double shapeError(const Curve& a, const Curve& b) {
    const Domain d = curveDomain(a);
    double worst = 0;
    const int n = 200 * static_cast<int>(std::ceil(d.t1 - d.t0));
    for (int k = 0; k <= n; ++k) {
        const double t = d.t0 + (d.t1 - d.t0) * k / n;
        worst = std::max(worst, dist(curveEval(a, t), curveEval(b, t)));
    }
    return worst / sizeOf(a);
}

class ConvertCli : public ::testing::Test {
protected:
    void SetUp() override {
        docPath_ = (dir_ / "doc.json").string();
        writeText(docPath_, kDoc);
        original_ = *parseDocument(kDoc, "doc.json").document;
    }
    // Run in the scratch folder, so that -o out.json lands there.
    RunResult run(const std::string& args) {
        return runShell("cd " + shellQuote(dir_.path().string()) + " && " + shellQuote(SPLINELAB_EXE) + " convert " + args, dir_.path());
    }
    std::string doc() const { return shellQuote(docPath_); }
    Document converted(const RunResult& r) {
        EXPECT_EQ(r.status, 0) << r.err;
        EXPECT_EQ(r.err, "");
        const LoadResult loaded = parseDocument(r.out, "stdout");
        EXPECT_TRUE(loaded.document) << loaded.error << "\n" << r.out;
        return loaded.document ? *loaded.document : Document{};
    }
    void expectRefused(const RunResult& r, const std::string& message) {
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(r.out, "");
        EXPECT_EQ(r.err, "splinelab: " + message + "\n");
        EXPECT_EQ(dir_.entries(), std::vector<std::string>{"doc.json"}) << "nothing written";
    }
    ScratchDir dir_;
    std::string docPath_;
    Document original_;
};

TEST_F(ConvertCli, OneCurveByNameKeepsItsShapeAndTheRestOfTheDocument) {
    const Document d = converted(run(doc() + " --to bspline --curve s"));
    ASSERT_EQ(d.curves.size(), 5u);
    EXPECT_EQ(d.view, original_.view);
    const Curve& b = d.curves[0];
    EXPECT_EQ(b.kind, CurveKind::BSpline);
    EXPECT_EQ(b.name, "s") << "a converted curve keeps its name";
    EXPECT_EQ(b.degree, 3);
    EXPECT_EQ(b.knots, (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2}));
    EXPECT_LT(shapeError(original_.curves[0], b), 1e-12);
    for (size_t i = 1; i < 5; ++i) EXPECT_EQ(d.curves[i], original_.curves[i]) << "only the named curve changes";
}

TEST_F(ConvertCli, ANameThatLooksLikeAnIndexIsANameFirst) {
    const Document byName = converted(run(doc() + " --to hermite --curve 2"));
    EXPECT_EQ(byName.curves[4].kind, CurveKind::Hermite) << "the curve called \"2\", not curves[2]";
    EXPECT_TRUE(byName.curves[4].closed);
    EXPECT_TRUE(byName.curves[4].tangents.empty()) << "uniform catmull-rom is hermite's default gradients";
    EXPECT_LT(shapeError(original_.curves[4], byName.curves[4]), 1e-12);
    EXPECT_EQ(byName.curves[2], original_.curves[2]);
    const Document byIndex = converted(run(doc() + " --to hermite --curve 1"));
    EXPECT_EQ(byIndex.curves[1].kind, CurveKind::Hermite);
    EXPECT_LT(shapeError(original_.curves[1], byIndex.curves[1]), 1e-12);
}

TEST_F(ConvertCli, EveryCurveOrNone) {
    // The NURBS cannot be a bezier-spline: nothing is written, the message names the file and the curve.
    expectRefused(run(doc() + " --to bezier-spline"),
                  docPath_ + ": curves[2]: cannot keep the shape as a bezier-spline: a rational bspline (NURBS: weights that "
                             "differ) is not a polynomial curve, and the target's pieces are polynomials");
    expectRefused(run(doc() + " --to bezier-spline -o out.json"),
                  docPath_ + ": curves[2]: cannot keep the shape as a bezier-spline: a rational bspline (NURBS: weights that "
                             "differ) is not a polynomial curve, and the target's pieces are polynomials");
    expectRefused(run(doc() + " --to hermite --curve 3"),
                  docPath_ + ": curves[3]: cannot keep the shape as a hermite curve: a catmull-rom with alpha > 0 has a "
                             "derivative in t that jumps at its knots, which one gradient per knot cannot hold (alpha 0 "
                             "converts exactly)");
    expectRefused(run(doc() + " --to bezier --curve s"),
                  docPath_ + ": curves[0]: cannot keep the shape as a bezier: a bezier is one polynomial piece, and this "
                             "bezier-spline has 2 pieces");
    // Without the NURBS every curve converts, each exactly.
    const Document d = converted(run(doc() + " --to bspline"));
    ASSERT_EQ(d.curves.size(), 5u);
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(d.curves[i].kind, CurveKind::BSpline) << i;
        EXPECT_EQ(d.curves[i].name, original_.curves[i].name);
        EXPECT_LT(shapeError(original_.curves[i], d.curves[i]), 1e-12) << i;
    }
}

TEST_F(ConvertCli, OutputFileHasTheBytesOfStandardOutput) {
    const RunResult toStdout = run(doc() + " --to bezier-spline --curve 1");
    ASSERT_EQ(toStdout.status, 0) << toStdout.err;
    const RunResult toFile = run(doc() + " --to bezier-spline --curve 1 -o out.json");
    ASSERT_EQ(toFile.status, 0) << toFile.err;
    EXPECT_EQ(toFile.out, "");
    EXPECT_EQ(readText(dir_ / "out.json"), toStdout.out);
    EXPECT_EQ(dir_.entries(), (std::vector<std::string>{"doc.json", "out.json"})) << "no temporary file left";
    // Over an existing file, and over the document itself.
    EXPECT_EQ(run(doc() + " --to hermite --curve 1 -o out.json").status, 0);
    EXPECT_EQ(converted(RunResult{0, readText(dir_ / "out.json"), ""}).curves[1].kind, CurveKind::Hermite);
    EXPECT_EQ(run(doc() + " --to bezier-spline --curve 1 -o " + doc()).status, 0);
    EXPECT_EQ(readText(dir_ / "doc.json"), toStdout.out);
}

TEST_F(ConvertCli, AnUnwritableOutputIsRefused) {
    const RunResult r = run(doc() + " --to bspline --curve s -o " + shellQuote((dir_ / "missing" / "out.json").string()));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err.rfind("splinelab: cannot ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1);
    EXPECT_EQ(dir_.entries(), std::vector<std::string>{"doc.json"});
}

TEST_F(ConvertCli, KeepPointsReadsTheSamePointsAsTheNewKind) {
    const Document d = converted(run(doc() + " --to bspline --keep points --curve 1"));
    EXPECT_EQ(d.curves[1].kind, CurveKind::BSpline);
    EXPECT_EQ(d.curves[1].points, original_.curves[1].points);
    EXPECT_GT(shapeError(original_.curves[1], d.curves[1]), 1e-3) << "approximating now: the shape moved";
    const Document same = converted(run(doc() + " --to natural-cubic --keep points --curve 1"));
    EXPECT_EQ(same.curves[1], original_.curves[1]) << "the same kind: unchanged";
    // Every curve as a catmull-rom through its points.
    const Document all = converted(run(doc() + " --to catmull-rom --keep points"));
    for (size_t i = 0; i < 5; ++i) EXPECT_EQ(all.curves[i].kind, CurveKind::CatmullRom);
}

TEST_F(ConvertCli, BadArgumentsAndDocuments) {
    expectRefused(run(doc() + " --to bspline --curve 7"), "--curve 7: no curve has that name, and it is not an index from 0 to 4");
    expectRefused(run(doc() + " --to bspline --curve nobody"), "--curve nobody: no curve has that name, and it is not an index from 0 to 4");
    expectRefused(run(shellQuote((dir_ / "absent.json").string()) + " --to bspline"),
                  (dir_ / "absent.json").string() + ": cannot open: no such file");
    writeText(dir_ / "bad.json", R"({"splinelab": 1, "curves": [{"kind": "bspline", "degree": 0, "points": [[0, 0], [1, 1]]}]})");
    const RunResult bad = run(shellQuote((dir_ / "bad.json").string()) + " --to bezier-spline");
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(bad.err, "splinelab: " + (dir_ / "bad.json").string() + ": curves[0].degree: expected an integer from 1 to 20, got 0\n");
    std::filesystem::remove(dir_ / "bad.json");
    writeText(dir_ / "parabola.json", R"({"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0, 0], [0, 1], [0, 2]]}]})");
    const RunResult parabola = run(shellQuote((dir_ / "parabola.json").string()) + " --to parabola --keep points");
    EXPECT_EQ(parabola.status, 2);
    EXPECT_EQ(parabola.err.rfind("splinelab: " + (dir_ / "parabola.json").string() + ": curves[0]: cannot read its points as a parabola: ", 0), 0u)
        << parabola.err;
}

}  // namespace

// A bezier-spline from a smoother kind carries the joints' handle modes its continuity calls for, in the file: the
// natural cubic's interior joints (C2) symmetric, its ends corners; the closed uniform catmull-rom (C1) symmetric
// all round, its closing joint at both ends.
TEST_F(ConvertCli, ABezierSplineFromASmoothCurveWritesItsJointModes) {
    const RunResult r = run(doc() + " --to bezier-spline --curve 1");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find(R"("joints": ["corner", "symmetric", "symmetric", "corner"])"), std::string::npos) << r.out;
    const Document d = converted(r);
    EXPECT_EQ(d.curves[1].jointModes, (std::vector<JointMode>{JointMode::Corner, JointMode::Symmetric,
                                                               JointMode::Symmetric, JointMode::Corner}));
    const Document closed = converted(run(doc() + " --to bezier-spline --curve 4"));
    EXPECT_EQ(closed.curves[4].jointModes, std::vector<JointMode>(5, JointMode::Symmetric));
}
