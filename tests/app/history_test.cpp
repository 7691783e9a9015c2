// The undo history: changes applied both ways, ids naming document states, and the step and byte bounds.
#include <gtest/gtest.h>

#include "editor/edits/edits.hpp"
#include "editor/model/history.hpp"
#include "editor_test_support.hpp"

namespace splinelab {
namespace {

using test::makeCurve;

Document twoPointDoc() {
    Document d;
    d.curves.push_back(makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 0, 0)}));
    return d;
}

TEST(History, PointEditUndoRedo) {
    Document doc = twoPointDoc();
    const Document original = doc;
    History h;
    const PointEdit e{PointRef{0, 1, false}, Point(1, 0, 0), Point(5, 6, 0)};
    applyChange(doc, e, true);
    h.record("move", {e});
    const Document moved = doc;
    ASSERT_TRUE(h.undo(doc));
    EXPECT_EQ(doc, original);
    ASSERT_TRUE(h.redo(doc));
    EXPECT_EQ(doc, moved);
    EXPECT_FALSE(h.redo(doc));
}

TEST(History, CurveInsertAndRemoveAreInverse) {
    Document doc = twoPointDoc();
    const Document original = doc;
    History h;
    const Curve extra = makeCurve(CurveKind::Hermite, {Point(0, 0, 0), Point(2, 2, 0)}, "new");
    const CurveEdit insert{0, std::nullopt, extra};
    applyChange(doc, insert, true);
    h.record("add", {insert});
    ASSERT_EQ(doc.curves.size(), 2u);
    EXPECT_EQ(doc.curves[0], extra);
    const CurveEdit remove{1, doc.curves[1], std::nullopt};
    applyChange(doc, remove, true);
    h.record("remove", {remove});
    ASSERT_EQ(doc.curves.size(), 1u);
    EXPECT_EQ(doc.curves[0], extra);
    h.undo(doc);
    h.undo(doc);
    EXPECT_EQ(doc, original);
}

TEST(History, IdsNameStatesAndRecordClearsRedo) {
    Document doc = twoPointDoc();
    History h;
    const auto base = h.currentId();
    const PointEdit e{PointRef{0, 0, false}, Point(0, 0, 0), Point(1, 1, 0)};
    applyChange(doc, e, true);
    const auto first = h.record("a", {e});
    EXPECT_NE(first, base);
    h.undo(doc);
    EXPECT_EQ(h.currentId(), base);
    h.redo(doc);
    EXPECT_EQ(h.currentId(), first);
    h.undo(doc);
    applyChange(doc, e, true);
    const auto second = h.record("b", {e});
    EXPECT_NE(second, first);  // a different state, although the same numbers
    EXPECT_FALSE(h.canRedo());
    EXPECT_EQ(h.record("nothing", {}), second);  // empty steps are not recorded
    EXPECT_EQ(h.undoCount(), 1u);
}

TEST(History, KeepsAtMostMaxStepsAndTheNewest) {
    Document doc = twoPointDoc();
    History h;  // default: 256 steps
    for (int i = 0; i < 300; ++i) {
        const PointEdit e{PointRef{0, 1, false}, Point(i, 0, 0), Point(i + 1, 0, 0)};
        applyChange(doc, e, true);
        h.record("step", {e});
    }
    EXPECT_EQ(h.undoCount(), 256u);
    int undone = 0;
    while (h.undo(doc)) ++undone;
    EXPECT_EQ(undone, 256);
    EXPECT_EQ(doc.curves[0].points[1], Point(300 - 256, 0, 0));  // the 44 oldest steps are gone
}

TEST(History, KeepsWithinMaxBytes) {
    Document doc;
    History h(HistoryLimits{1000, 200000});
    std::vector<Point> pts(1000, Point(1, 2, 0));  // ~24 kB per curve, two per step
    doc.curves.push_back(makeCurve(CurveKind::Polynomial, pts));
    for (int i = 0; i < 50; ++i) {
        Curve before = doc.curves[0];
        Curve after = before;
        after.points[0].x += 1;
        doc.curves[0] = after;
        h.record("edit", {CurveEdit{0, before, after}});
        EXPECT_LE(h.bytes(), 200000u);
    }
    EXPECT_GE(h.undoCount(), 1u);
    EXPECT_LT(h.undoCount(), 50u);
}

TEST(History, TheNewestStepStaysEvenWhenAloneTooLarge) {
    Document doc;
    History h(HistoryLimits{10, 100});
    doc.curves.push_back(makeCurve(CurveKind::Bezier, {Point(0, 0, 0), Point(1, 0, 0)}));
    h.record("add", {CurveEdit{0, std::nullopt, doc.curves[0]}});
    EXPECT_EQ(h.undoCount(), 1u);
}

}  // namespace
}  // namespace splinelab
