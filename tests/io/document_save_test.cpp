// Saving documents: round trips, the written form (implicit tangents stay implicit), atomic saving, and the
// effective view.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "curves/kind_facts.hpp"
#include "io/document.hpp"
#include "io_test_support.hpp"

using namespace splinelab;
using namespace splinelab::iotest;

namespace {

Curve curve(CurveKind kind, std::vector<Point> points, int dim = 2) {
    Curve c;
    c.kind = kind;
    c.dim = dim;
    c.points = std::move(points);
    return c;
}

// Numbers that a careless writer would not bring back: thirds, 0.1, the smallest denormal, the largest
// allowed magnitude, 17 significant digits.
Document awkwardDocument() {
    Document d;
    d.view = Box2{{-0.1, 1.0 / 3}, {1e100, 123456789.12345679}};
    Curve h = curve(CurveKind::Hermite, {Point(0.1, 0.2, 0), Point(1.0 / 3, 2.0 / 3, 0), Point(M_PI, -M_E, 0), Point(5e-324, -1e100, 0)});
    h.name = "quote \" backslash \\ newline \n tab \t nul-free control \x01 unicode \xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80";
    h.tangents = {std::nullopt, Point(1e-17, -0.30000000000000004, 0), std::nullopt, Point(7, 8, 0)};
    h.closed = true;
    h.hidden = true;
    d.curves.push_back(h);
    Curve b3 = curve(CurveKind::Bezier, {Point(0, 0, -0.5), Point(1, 2, 3), Point(4.000000000000001, 5, 6)}, 3);
    b3.name = "3D";
    d.curves.push_back(b3);
    Curve h3 = curve(CurveKind::Hermite, {Point(0, 0, 0), Point(1, 1, 1), Point(2, 0, 3)}, 3);
    h3.tangents = {Point(0, 0, 1), std::nullopt, std::nullopt};
    d.curves.push_back(h3);
    d.curves.push_back(curve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 1, 0), Point(3, 0, 0)}));
    d.curves.push_back(curve(CurveKind::Quadratic, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 0)}));
    d.curves.push_back(curve(CurveKind::Parabola, {Point(0, 0, 0), Point(-1, 1, 0), Point(2, 4, 0)}));
    d.curves.push_back(curve(CurveKind::Polynomial, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 0), Point(3, 3, 0)}));
    return d;
}

TEST(SaveDocument, ProgrammaticDocumentLoadsBackEqual) {
    const Document d = awkwardDocument();
    const std::string text = serializeDocument(d);
    const LoadResult r = parseDocument(text, "saved.json");
    ASSERT_TRUE(r.document) << r.error << "\n" << text;
    EXPECT_EQ(*r.document, d);
    // Bit for bit, not merely ==: the sign of zero and the denormal survive.
    EXPECT_TRUE(std::signbit(r.document->curves[1].points[0].z));
    EXPECT_EQ(r.document->curves[0].points[3].x, 5e-324);
}

// Every kind's new curve ("Add curve"'s start points), open and, where the kind can close, closed: saved, it loads
// back equal; with one point fewer than its count rule allows, the loader refuses it at its points.
TEST(SaveDocument, EveryKindsNewCurveLoadsBackAndTooFewPointsAreRefused) {
    for (const KindFacts& f : allKindFacts()) {
        for (bool closed : {false, true}) {
            if (closed && !f.closable) continue;
            Document d;
            Curve c = curve(f.kind, {});
            for (const StartPoint& p : f.start) c.points.push_back(Point(p.x, p.y, 0));
            c.closed = closed;
            d.curves.push_back(c);
            const LoadResult r = parseDocument(serializeDocument(d), "doc.json");
            ASSERT_TRUE(r.document) << f.name << ": " << r.error;
            ASSERT_EQ(r.document->curves.size(), 1u);
            EXPECT_EQ(r.document->curves[0], c) << f.name;
        }
        Document d;
        d.curves.push_back(curve(f.kind, std::vector<Point>(f.count.min - 1, Point(0.0))));
        const LoadResult r = parseDocument(serializeDocument(d), "doc.json");
        EXPECT_FALSE(r.document) << f.name;
        EXPECT_EQ(r.error.rfind("doc.json: curves[0].points: ", 0), 0u) << r.error;
        EXPECT_NE(r.error.find(", got " + std::to_string(f.count.min - 1)), std::string::npos) << r.error;
    }
}

TEST(SaveDocument, LoadSaveLoadIsStable) {
    const std::string text = R"({"splinelab": 1, "curves": [
      {"kind": "hermite", "points": [[0, 0], [1, 1], [2, 0]], "tangents": [null, [1, 0], null], "closed": false},
      {"kind": "bezier", "points": [[0.1, 0.2, 0.3], [1e-7, 2.5e10, -3]], "name": "b"},
      {"kind": "parabola", "points": [[2, 4], [-1, 1], [0, 0]], "hidden": false, "extra": [1, 2]}]})";
    const LoadResult first = parseDocument(text, "a.json");
    ASSERT_TRUE(first.document) << first.error;
    const std::string saved = serializeDocument(*first.document);
    const LoadResult second = parseDocument(saved, "b.json");
    ASSERT_TRUE(second.document) << second.error;
    EXPECT_EQ(*second.document, *first.document);
    EXPECT_EQ(serializeDocument(*second.document), saved) << "saving is stable";
}

TEST(SaveDocument, ImplicitTangentsStayImplicit) {
    Document d;
    d.curves.push_back(curve(CurveKind::Hermite, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 0)}));
    Curve allDefault = d.curves[0];
    allDefault.tangents = {std::nullopt, std::nullopt, std::nullopt};
    d.curves.push_back(allDefault);
    Curve partial = d.curves[0];
    partial.tangents = {std::nullopt, Point(1, 0.5, 0), std::nullopt};
    d.curves.push_back(partial);

    const nlohmann::json j = nlohmann::json::parse(serializeDocument(d));
    EXPECT_FALSE(j["curves"][0].contains("tangents"));
    EXPECT_FALSE(j["curves"][1].contains("tangents"));
    EXPECT_EQ(j["curves"][2]["tangents"], nlohmann::json::parse("[null, [1, 0.5], null]"));
}

TEST(SaveDocument, WrittenForm) {
    Document d;
    d.view = Box2{{0, 0}, {800, 600}};
    Curve c2 = curve(CurveKind::Bezier, {Point(1, 2, 0), Point(3, 4, 0)});
    c2.name = "two";
    d.curves.push_back(c2);
    d.curves.push_back(curve(CurveKind::Polynomial, {Point(1, 2, 0), Point(3, 4, 5)}, 3));
    const std::string text = serializeDocument(d);
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j["splinelab"], 1);
    EXPECT_EQ(j["view"], nlohmann::json::parse(R"({"min": [0, 0], "max": [800, 600]})"));
    EXPECT_EQ(j["curves"][0]["points"], nlohmann::json::parse("[[1, 2], [3, 4]]")) << "2D points have 2 numbers";
    EXPECT_EQ(j["curves"][1]["points"], nlohmann::json::parse("[[1, 2, 0], [3, 4, 5]]")) << "3D points have 3";
    EXPECT_EQ(j["curves"][0]["name"], "two");
    EXPECT_EQ(j["curves"][0]["kind"], "bezier");
    EXPECT_FALSE(j["curves"][0].contains("hidden")) << "only written when true";
    EXPECT_FALSE(j["curves"][0].contains("closed")) << "only hermite curves carry closed";
    EXPECT_FALSE(j["curves"][1].contains("name")) << "an empty name is not written";
    EXPECT_NE(text.find("[1, 2], [3, 4]"), std::string::npos) << "points inline:\n" << text;
    EXPECT_EQ(text.back(), '\n');
}

TEST(SaveDocument, JointModesRoundTripAndAllCornersAreNotWritten) {
    Document d;
    Curve s = curve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 1, 0), Point(3, 0, 0), Point(4, -1, 0),
                                              Point(5, -1, 0), Point(6, 0, 0)});
    d.curves.push_back(s);  // no modes
    s.jointModes = {JointMode::Corner, JointMode::Smooth, JointMode::Auto};
    d.curves.push_back(s);
    const std::string text = serializeDocument(d);
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_FALSE(j["curves"][0].contains("joints")) << "all corners: the key is not written";
    EXPECT_EQ(j["curves"][1]["joints"], nlohmann::json::parse(R"(["corner", "smooth", "auto"])"));
    const LoadResult r = parseDocument(text, "modes.json");
    ASSERT_TRUE(r.document) << r.error;
    EXPECT_EQ(*r.document, d);
    // A document that spells out all corners is the same as one without the key, and saves without it.
    const std::string spelled = R"({"splinelab": 1, "curves": [{"kind": "bezier-spline", "points": [[0, 0], [1, 1], [2, 1], [3, 0]],
        "joints": ["corner", "corner"]}]})";
    const LoadResult corners = parseDocument(spelled, "corners.json");
    ASSERT_TRUE(corners.document) << corners.error;
    EXPECT_TRUE(corners.document->curves[0].jointModes.empty());
    Document plain;
    plain.curves.push_back(curve(CurveKind::BezierSpline, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 1, 0), Point(3, 0, 0)}));
    EXPECT_EQ(serializeDocument(*corners.document), serializeDocument(plain));
}

// Documents from before the modes are saved byte for byte as before: the bundled lecture documents load and save to
// text without a "joints" key.
TEST(SaveDocument, DocumentsWithoutModesHaveNoJointsKey) {
    const Document d = awkwardDocument();
    EXPECT_EQ(serializeDocument(d).find("joints"), std::string::npos);
}

TEST(SaveDocument, NumbersAreShortest) {
    Document d;
    d.curves.push_back(curve(CurveKind::Bezier, {Point(0.1, 100, 0), Point(1e21, 1.0 / 3, 0)}));
    const std::string text = serializeDocument(d);
    EXPECT_NE(text.find("[0.1, 100]"), std::string::npos) << text;
    EXPECT_NE(text.find("[1e+21, 0.3333333333333333]"), std::string::npos) << text;
}

// Issue 24 (found by the edit property test): a coordinate typed as "-0" was saved as -0, which JSON readers (the
// loader among them) read as the integer 0, so the document loaded back as other bytes. -0 and 0 are one coordinate:
// it is written as 0, and saving is stable.
TEST(SaveDocument, NegativeZeroIsWrittenAsZeroAndSavingIsStable) {
    Document d;
    d.curves.push_back(curve(CurveKind::Bezier, {Point(-0.0, 1, 0), Point(2, -0.0, 0)}));
    d.curves[0].name = "signed zeros";
    const std::string saved = serializeDocument(d);
    EXPECT_EQ(saved.find("-0"), std::string::npos) << saved;
    const LoadResult back = parseDocument(saved, "saved.json");
    ASSERT_TRUE(back.document) << back.error;
    EXPECT_TRUE(*back.document == d);  // -0 == 0
    EXPECT_EQ(serializeDocument(*back.document), saved);
}

TEST(SaveDocumentAtomic, WritesAFileThatLoadsBack) {
    ScratchDir dir;
    const auto path = (dir / "doc.json").string();
    const Document d = awkwardDocument();
    const SaveResult s = saveDocumentAtomic(d, path);
    ASSERT_TRUE(s.ok) << s.error;
    EXPECT_TRUE(s.error.empty());
    const LoadResult r = loadDocument(path);
    ASSERT_TRUE(r.document) << r.error;
    EXPECT_EQ(*r.document, d);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"doc.json"}) << "no temporary file left behind";
}

TEST(SaveDocumentAtomic, ReplacesAnExistingFile) {
    ScratchDir dir;
    const auto path = (dir / "doc.json").string();
    writeText(path, "old");
    Document d;
    d.curves.push_back(curve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 1, 0)}));
    ASSERT_TRUE(saveDocumentAtomic(d, path).ok);
    EXPECT_EQ(readText(path), serializeDocument(d));
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"doc.json"});
}

TEST(SaveDocumentAtomic, FailureInAMissingFolderCreatesNothing) {
    ScratchDir dir;
    const auto path = (dir / "no-such-folder" / "doc.json").string();
    const SaveResult s = saveDocumentAtomic(Document{}, path);
    EXPECT_FALSE(s.ok);
    EXPECT_EQ(s.error, "cannot write " + path + ": No such file or directory");
    EXPECT_TRUE(dir.entries().empty());
}

TEST(SaveDocumentAtomic, OverAFolderFails) {
    ScratchDir dir;
    std::filesystem::create_directory(dir / "sub");
    const SaveResult s = saveDocumentAtomic(Document{}, (dir / "sub").string());
    EXPECT_FALSE(s.ok);
    EXPECT_NE(s.error.find("it is a folder"), std::string::npos) << s.error;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"sub"});
}

TEST(SaveDocumentAtomic, UnsaveableDocumentLeavesTheOldFileIntact) {
    ScratchDir dir;
    const auto path = (dir / "doc.json").string();
    writeText(path, "the old contents");
    Document d;
    d.curves.push_back(curve(CurveKind::Bezier, {Point(0, 0, 0), Point(std::numeric_limits<double>::quiet_NaN(), 1, 0)}));
    const SaveResult s = saveDocumentAtomic(d, path);
    EXPECT_FALSE(s.ok);
    EXPECT_EQ(s.error, "cannot save " + path + ": curve 0 has a point that is not finite");
    EXPECT_EQ(readText(path), "the old contents");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"doc.json"});
}

TEST(SaveDocumentAtomic, ReadOnlyFolderLeavesTheOldFileIntact) {
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
    ScratchDir dir;
    const auto path = (dir / "doc.json").string();
    writeText(path, "the old contents");
    std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    const SaveResult s = saveDocumentAtomic(Document{}, path);
    std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_all);
    EXPECT_FALSE(s.ok);
    EXPECT_EQ(s.error, "cannot write " + path + ": Permission denied");
    EXPECT_EQ(readText(path), "the old contents");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"doc.json"});
}

// ---- effectiveView ----

TEST(EffectiveView, TheDocumentsViewWhenItHasOne) {
    Document d;
    d.view = Box2{{1, 2}, {3, 4}};
    d.curves.push_back(curve(CurveKind::Bezier, {Point(-100, -100, 0), Point(100, 100, 0)}));
    EXPECT_EQ(effectiveView(d), (Box2{{1, 2}, {3, 4}}));
}

TEST(EffectiveView, AllPointsWithTenPercentOfTheLargerExtent) {
    Document d;
    d.curves.push_back(curve(CurveKind::Bezier, {Point(0, 0, 0), Point(10, 5, 0)}));
    d.curves.push_back(curve(CurveKind::Quadratic, {Point(2, 1, 9), Point(3, -1, 9), Point(4, 1, 9)}, 3));
    const Box2 v = effectiveView(d);
    EXPECT_DOUBLE_EQ(v.min.x, -1);
    EXPECT_DOUBLE_EQ(v.min.y, -2);
    EXPECT_DOUBLE_EQ(v.max.x, 11);
    EXPECT_DOUBLE_EQ(v.max.y, 6);
}

TEST(EffectiveView, HiddenCurvesCount) {
    Document d;
    Curve c = curve(CurveKind::Bezier, {Point(0, 0, 0), Point(10, 10, 0)});
    c.hidden = true;
    d.curves.push_back(c);
    EXPECT_DOUBLE_EQ(effectiveView(d).max.x, 11);
}

TEST(EffectiveView, AHorizontalLineGetsHeight) {
    Document d;
    d.curves.push_back(curve(CurveKind::Bezier, {Point(0, 3, 0), Point(10, 3, 0)}));
    const Box2 v = effectiveView(d);
    EXPECT_DOUBLE_EQ(v.min.y, 2);
    EXPECT_DOUBLE_EQ(v.max.y, 4);
}

TEST(EffectiveView, ASinglePointGetsANonEmptyBox) {
    Document d;
    d.curves.push_back(curve(CurveKind::Bezier, {Point(3, 4, 0), Point(3, 4, 0)}));
    EXPECT_EQ(effectiveView(d), (Box2{{2, 3}, {4, 5}}));
}

TEST(EffectiveView, ASinglePointFarAwayStaysNonEmpty) {
    Document d;
    d.curves.push_back(curve(CurveKind::Bezier, {Point(1e60, -1e60, 0), Point(1e60, -1e60, 0)}));
    const Box2 v = effectiveView(d);
    EXPECT_LT(v.min.x, v.max.x);
    EXPECT_LT(v.min.y, v.max.y);
    EXPECT_LT(v.min.x, 1e60);
    EXPECT_GT(v.max.x, 1e60);
}

TEST(EffectiveView, NoPointsAtAll) {
    EXPECT_EQ(effectiveView(Document{}), (Box2{{-1, -1}, {1, 1}}));
}

}  // namespace

namespace {

// Every key of issue 12 with awkward numbers, 2D and 3D.
Document familiesDocument() {
    Document d;
    Curve b = curve(CurveKind::BSpline, {Point(0, 0, 0), Point(1, 2, 0), Point(3, 2, 0), Point(4, 0, 0), Point(5, 1.0 / 3, 0)});
    b.name = "clamped";
    d.curves.push_back(b);
    Curve n = curve(CurveKind::BSpline, {Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(-1, 1, 0), Point(-1, 0, 0)});
    n.degree = 2;
    n.knots = {0, 0, 0, 0.1, 0.1, 1.0 / 3, 1.0 / 3, 1.0 / 3};
    n.weights = {1, std::sqrt(0.5), 1, std::sqrt(0.5), 5e-100};
    d.curves.push_back(n);
    Curve p = curve(CurveKind::BSpline, {Point(0, 0, 1), Point(1, 0, 2), Point(1, 1, 3)}, 3);
    p.degree = 2;
    p.closed = true;
    p.hidden = true;
    p.weights = {1, 2, 3};
    d.curves.push_back(p);
    Curve nc = curve(CurveKind::NaturalCubic, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 0)});
    nc.endTangents = {std::nullopt, Point(0.1, -0.30000000000000004, 0)};
    d.curves.push_back(nc);
    Curve nc3 = curve(CurveKind::NaturalCubic, {Point(0, 0, 0), Point(1, 1, 1), Point(2, 0, 2)}, 3);
    nc3.endTangents = {Point(1, 2, 3), Point(-1, -2, -3)};
    d.curves.push_back(nc3);
    Curve ncClosed = curve(CurveKind::NaturalCubic, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 0)});
    ncClosed.closed = true;
    d.curves.push_back(ncClosed);
    Curve cr = curve(CurveKind::CatmullRom, {Point(0, 0, 0), Point(1, 1, 0), Point(2, 0, 0), Point(3, 1, 0)});
    cr.alpha = 1.0 / 3;
    cr.closed = true;
    d.curves.push_back(cr);
    d.curves.push_back(curve(CurveKind::CatmullRom, {Point(0, 0, 0), Point(1, 1, 0)}));
    return d;
}

TEST(SaveDocument, TheSplineFamiliesLoadBackEqual) {
    const Document d = familiesDocument();
    for (const Curve& c : d.curves) ASSERT_FALSE(curveProblem(c)) << *curveProblem(c);
    const std::string text = serializeDocument(d);
    const LoadResult r = parseDocument(text, "saved.json");
    ASSERT_TRUE(r.document) << r.error << "\n" << text;
    EXPECT_EQ(*r.document, d) << text;
    EXPECT_EQ(serializeDocument(*r.document), text) << "saving is stable";
}

TEST(SaveDocument, TheSplineFamiliesWrittenForm) {
    const Document d = familiesDocument();
    const nlohmann::json j = nlohmann::json::parse(serializeDocument(d));
    const nlohmann::json& c = j["curves"];
    EXPECT_EQ(c[0]["degree"], 3) << "a bspline's degree is always written";
    EXPECT_EQ(c[0]["closed"], false);
    EXPECT_FALSE(c[0].contains("knots")) << "the default knot vector stays implicit";
    EXPECT_FALSE(c[0].contains("weights"));
    EXPECT_FALSE(c[0].contains("alpha"));
    EXPECT_FALSE(c[0].contains("end_tangents"));
    EXPECT_EQ(c[1]["knots"].size(), 8u);
    EXPECT_EQ(c[1]["weights"][1].get<double>(), std::sqrt(0.5));
    EXPECT_EQ(c[2]["closed"], true);
    EXPECT_EQ(c[3]["end_tangents"], nlohmann::json::parse("[null, [0.1, -0.30000000000000004]]"));
    EXPECT_EQ(c[4]["end_tangents"], nlohmann::json::parse("[[1, 2, 3], [-1, -2, -3]]"));
    EXPECT_FALSE(c[5].contains("end_tangents"));
    EXPECT_FALSE(c[5].contains("degree"));
    EXPECT_EQ(c[6]["alpha"].get<double>(), 1.0 / 3);
    EXPECT_EQ(c[7]["alpha"], 0.5) << "alpha is always written on a catmull-rom";
    EXPECT_FALSE(c[7].contains("degree"));
}

TEST(SaveDocumentAtomic, AKnotOrWeightThatIsNotFiniteIsRefused) {
    ScratchDir dir;
    for (int which = 0; which < 4; ++which) {
        Document d = familiesDocument();
        if (which == 0) d.curves[1].knots[4] = std::numeric_limits<double>::infinity();
        if (which == 1) d.curves[1].weights[0] = std::numeric_limits<double>::quiet_NaN();
        if (which == 2) d.curves[6].alpha = std::numeric_limits<double>::quiet_NaN();
        if (which == 3) d.curves[3].endTangents[1] = Point(std::numeric_limits<double>::infinity(), 0, 0);
        const SaveResult r = saveDocumentAtomic(d, (dir / "x.json").string());
        EXPECT_FALSE(r.ok) << which;
        EXPECT_NE(r.error.find("not finite"), std::string::npos) << r.error;
    }
    EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
