// Saving, reopening and exporting from the editor; a document that fails to load changes nothing.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "editor/edits/edits.hpp"
#include "editor/files/document_files.hpp"
#include "editor/model/editor_state.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;
using test::stateWith;

std::string readAll(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

EditorState edited() {
    EditorState s = stateWith({makeCurve(CurveKind::Hermite, {Point(100, 100, 0), Point(400, 400, 0), Point(700, 150, 0)}, "h")});
    s.focus.selection.points = {PointRef{0, 1, false}};
    nudgeSelection(s, {0.5, -0.25});
    return s;
}

TEST(EditorFiles, SaveAsThenSaveAndReload) {
    const auto dir = test::tempDir("save");
    EditorState s = edited();
    EXPECT_FALSE(saveDocument(s));  // no file yet
    EXPECT_TRUE(s.status.error);
    const std::string path = (dir / "doc.json").string();
    ASSERT_TRUE(saveDocumentAs(s, path)) << s.status.text;
    EXPECT_FALSE(s.dirty());
    EXPECT_EQ(s.path, path);
    EXPECT_EQ(windowTitle(s), "doc.json - splinelab");
    LoadResult back = loadDocument(path);
    ASSERT_TRUE(back.document) << back.error;
    EXPECT_EQ(*back.document, s.doc);
    EXPECT_EQ(back.document->curves[0].points[1], Point(400.5, 400.25, 0));
    nudgeSelection(s, {1, 0});
    EXPECT_TRUE(s.dirty());
    ASSERT_TRUE(saveDocument(s));
    back = loadDocument(path);
    ASSERT_TRUE(back.document);
    EXPECT_EQ(back.document->curves[0].points[1], Point(401.5, 400.25, 0));
    std::filesystem::remove_all(dir);
}

TEST(EditorFiles, AFailedSaveKeepsTheUnsavedMark) {
    EditorState s = edited();
    EXPECT_FALSE(saveDocumentAs(s, "/nonexistent-folder-splinelab/doc.json"));
    EXPECT_TRUE(s.status.error);
    EXPECT_TRUE(s.dirty());
    EXPECT_TRUE(s.path.empty());
}

TEST(EditorFiles, ABadDocumentLeavesTheOpenOneAsItWas) {
    const auto dir = test::tempDir("open");
    EditorState s = edited();
    const Document before = s.doc;
    const auto bad = dir / "bad.json";
    std::ofstream(bad) << R"({"splinelab": 1, "curves": [{"kind": "parabola", "points": [[0, 0], [0, 1], [2, 0]]}]})";
    EXPECT_FALSE(openDocument(s, bad.string()));
    EXPECT_TRUE(s.status.error);
    EXPECT_NE(s.status.text.find("bad.json"), std::string::npos) << s.status.text;
    EXPECT_EQ(s.doc, before);
    EXPECT_TRUE(s.dirty());
    EXPECT_TRUE(s.history.canUndo());
    EXPECT_FALSE(openDocument(s, (dir / "missing.json").string()));
    EXPECT_EQ(s.doc, before);
    std::filesystem::remove_all(dir);
}

TEST(EditorFiles, OpenReplacesTheDocumentWithAFreshHistory) {
    const auto dir = test::tempDir("open2");
    const auto good = dir / "good.json";
    std::ofstream(good) << R"({"splinelab": 1, "view": {"min": [0, 0], "max": [10, 10]},
                               "curves": [{"kind": "bezier", "points": [[1, 1], [5, 9], [9, 1]]}]})";
    EditorState s = edited();
    ASSERT_TRUE(openDocument(s, good.string())) << s.status.text;
    EXPECT_EQ(s.doc.curves.size(), 1u);
    EXPECT_EQ(s.doc.curves[0].kind, CurveKind::Bezier);
    EXPECT_FALSE(s.dirty());
    EXPECT_FALSE(s.history.canUndo());
    EXPECT_EQ(s.view, ViewTransform::fit(Box2{{0, 0}, {10, 10}}, {test::kW, test::kH}));
    std::filesystem::remove_all(dir);
}

TEST(EditorFiles, ExportWritesWhatExportWrites) {
    const auto dir = test::tempDir("export");
    EditorState s = edited();
    const auto csv = dir / "out.csv";
    ASSERT_TRUE(exportTo(s, csv.string(), ExportFormat::Csv)) << s.status.text;
    const std::string text = readAll(csv);
    EXPECT_EQ(text.rfind("curve,t,x,y\n", 0), 0u);
    EXPECT_EQ(text, exportDocument(s.doc, ExportFormat::Csv, {0, defaultExportTolerance(effectiveView(s.doc))}));
    const auto svg = dir / "out.svg";
    ASSERT_TRUE(exportTo(s, svg.string(), ExportFormat::Svg));
    EXPECT_NE(readAll(svg).find("<svg"), std::string::npos);
    EXPECT_FALSE(s.dirty() == false);  // exporting is not saving
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace splinelab
