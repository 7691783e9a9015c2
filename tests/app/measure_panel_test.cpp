// The Measure panel's rows and the worker that measures: measure's facts, rounded for reading, and measuring that never holds up
// a frame.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <future>
#include <thread>

#include "editor/ui/measure_panel.hpp"
#include "io/number_format.hpp"

using namespace splinelab;

namespace {

Curve curve(CurveKind kind, std::vector<Point> pts) {
    Curve c;
    c.kind = kind;
    c.points = std::move(pts);
    return c;
}

const MeasureRow* find(const std::vector<MeasureRow>& rows, MeasureRow::Group g, const std::string& label, size_t nth = 0) {
    for (const MeasureRow& r : rows)
        if (r.group == g && r.label == label && nth-- == 0) return &r;
    return nullptr;
}

}  // namespace

TEST(MeasureRows, TheFactsOfMeasureRoundedForReading) {
    // A quarter-symmetric arch: x from 0 to 100, its top at x = 50, y = 75; length and the rest as measure has them.
    const Curve arch = curve(CurveKind::Bezier, {{0, 0, 0}, {0, 100, 0}, {100, 100, 0}, {100, 0, 0}});
    const CurveMeasurements m = measureCurve(arch);
    const std::vector<MeasureRow> rows = measureRows(arch, m);
    const MeasureRow* top = find(rows, MeasureRow::Group::Extremum, "y max");
    ASSERT_NE(top, nullptr);
    ASSERT_TRUE(top->t);
    EXPECT_DOUBLE_EQ(*top->t, 0.5);
    EXPECT_EQ(top->value, "t 0.5  (50, 75)");  // no 49.99999999999999 or -2e-14
    EXPECT_EQ(top->point, Point(50, 75, 0));
    const MeasureRow* bounds = find(rows, MeasureRow::Group::Summary, "bounds");
    ASSERT_NE(bounds, nullptr);
    EXPECT_EQ(bounds->value, "(0, 0) to (100, 75)");
    EXPECT_EQ(find(rows, MeasureRow::Group::Summary, "length")->value,
              formatForReading(m.length, m.length, 6));
    EXPECT_EQ(find(rows, MeasureRow::Group::Extremum, "y max", 1), nullptr) << "one extremum";
    // The largest curvature is at the ends (radius 100 / 3 ... the row gives it at t 0 or 1, clickable there).
    const MeasureRow* k = find(rows, MeasureRow::Group::Curvature, "max curvature");
    ASSERT_NE(k, nullptr);
    EXPECT_TRUE(k->t);
}

TEST(MeasureRows, JointsReadTheirClassesAndACuspIsUnbounded) {
    // Equal handles at P3 (C1), collinear unequal at P6 (G1 only).
    const Curve chain = curve(CurveKind::BezierSpline, {{0, 0, 0}, {1, 2, 0}, {2, 2, 0}, {3, 1, 0}, {4, 0, 0}, {5, 0, 0},
                                                        {6, 1, 0}, {8, 3, 0}, {9, 3, 0}, {10, 2, 0}});
    const std::vector<MeasureRow> rows = measureRows(chain, measureCurve(chain));
    const MeasureRow* c1 = find(rows, MeasureRow::Group::Joint, "C1 G1");
    const MeasureRow* g1 = find(rows, MeasureRow::Group::Joint, "C0 G1");
    ASSERT_NE(c1, nullptr);
    ASSERT_NE(g1, nullptr);
    EXPECT_EQ(c1->value, "t 1  (3, 1)");
    EXPECT_EQ(g1->value, "t 2  (6, 1)");
    // A cusp: handles on the ends' own points make the speed vanish there.
    const Curve cusp = curve(CurveKind::Bezier, {{0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {2, 0, 0}});
    const std::vector<MeasureRow> cuspRows = measureRows(cusp, measureCurve(cusp));  // find points into it: kept alive
    const MeasureRow* k = find(cuspRows, MeasureRow::Group::Curvature, "max curvature");
    ASSERT_NE(k, nullptr);
    EXPECT_FALSE(k->t);
}

TEST(MeasureWorker, ALongCurveIsMeasuredOffTheFrame) {
    Curve wave;
    wave.kind = CurveKind::Hermite;
    for (int i = 0; i < 10000; ++i) wave.points.push_back(Point(i, 50 * std::sin(i * 0.37), 0));
    MeasureWorker worker;
    worker.beginFrame(std::chrono::milliseconds(0));  // a frame with no time to spare
    MeasureWorker::Answer a = worker.get(wave, 0);
    EXPECT_FALSE(a.current);
    EXPECT_EQ(a.measured, nullptr) << "nothing yet";
    EXPECT_TRUE(worker.busy());
    // It arrives; then asking again for the same curve answers at once and does not measure again.
    for (int i = 0; i < 600 && !a.current; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        worker.beginFrame(std::chrono::milliseconds(0));
        a = worker.get(wave, 0);
    }
    ASSERT_TRUE(a.current);
    EXPECT_EQ(worker.jobsStarted(), 1);
    const unsigned generation = a.generation;
    EXPECT_EQ(a.measured->measurements.joints.size(), 9998u);
    std::printf("measuring a 10^4-knot hermite took %.0f ms on the worker\n", a.measured->seconds * 1e3);
    // A drag: the curve changes; the last measurements stay, marked stale, until the new ones are made.
    Curve dragged = wave;
    dragged.points[5000].y += 10;
    worker.beginFrame(std::chrono::milliseconds(0));
    a = worker.get(dragged, 0);
    EXPECT_FALSE(a.current);
    ASSERT_NE(a.measured, nullptr);
    EXPECT_EQ(a.generation, generation);
    EXPECT_EQ(a.measured->curve, wave);
    a = worker.get(dragged, 0, true);  // headless: waits
    EXPECT_TRUE(a.current);
    EXPECT_EQ(a.measured->curve, dragged);
    EXPECT_NE(a.generation, generation);
    // Another curve is never shown another's measurements, stale or not.
    const Curve small = curve(CurveKind::Bezier, {{0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 0}});
    worker.beginFrame(std::chrono::milliseconds(0));
    const MeasureWorker::Answer other = worker.get(small, 0);
    if (other.measured) {
        EXPECT_EQ(other.measured->curve, small);
    }
    EXPECT_TRUE(worker.get(small, 1, true).current);
}

TEST(MeasureWorker, ADragShowsTheLastMeasurementsWhileTheNewOnesAreMade) {
    // The measuring is held on a gate the test opens: were get to wait for it, the test would hang here.
    std::promise<void> gate;
    std::shared_future<void> open = gate.get_future().share();
    int measured = 0;
    MeasureWorker worker([&, open](const Curve& c) {
        ++measured;
        if (measured > 1) open.wait();  // the first measuring is quick; the second is held
        MeasuredCurve m = measureForEditor(c);
        m.seconds = 1.0;  // as if it took a second: longer than any frame's budget
        return m;
    });
    const Curve arch = curve(CurveKind::Bezier, {{0, 0, 0}, {0, 100, 0}, {100, 100, 0}, {100, 0, 0}});
    worker.beginFrame(std::chrono::milliseconds(100000));
    ASSERT_TRUE(worker.get(arch, 0).current) << "a first measuring is waited for within the budget";
    Curve moved = arch;
    moved.points[1].y = 120;
    worker.beginFrame(kMeasureBudget);  // the window's budget; the last measuring took 1 s: not waited for
    const MeasureWorker::Answer a = worker.get(moved, 0);
    EXPECT_FALSE(a.current);
    ASSERT_NE(a.measured, nullptr);
    EXPECT_EQ(a.measured->curve, arch) << "the last version, stale";
    gate.set_value();
    EXPECT_TRUE(worker.get(moved, 0, true).current);
}

TEST(MeasureWorker, TheLayersMarksAreMeasuresOwn) {
    // The marks the layers draw from the worker are those render measures synchronously (one home: measureMarks).
    EditorState s;
    s.doc.curves.push_back(curve(CurveKind::Bezier, {{0, 0, 0}, {0, 100, 0}, {100, 100, 0}, {100, 0, 0}}));
    s.doc.curves.push_back(curve(CurveKind::Hermite, {{0, 0, 0}, {40, 80, 0}, {90, -30, 0}, {150, 10, 0}}));
    MeasureWorker worker;
    worker.beginFrame(std::chrono::milliseconds(100000));
    EXPECT_TRUE(measureLayerMarks(s, worker).empty()) << "no measure layer on: nothing measured";
    EXPECT_EQ(worker.jobsStarted(), 0);
    s.style.layers.extrema = true;
    s.focus.selection.curve = -1;
    std::vector<CurveMarks> marks = measureLayerMarks(s, worker);
    ASSERT_EQ(marks.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        ASSERT_TRUE(marks[i].marks) << i;
        EXPECT_FALSE(marks[i].stale);
        const MeasureMarks direct = measureMarks(s.doc.curves[i]);
        EXPECT_EQ(marks[i].marks->extrema, direct.extrema) << i;
        EXPECT_EQ(marks[i].marks->bounds.min, direct.bounds.min) << i;
        EXPECT_EQ(marks[i].marks->bounds.max, direct.bounds.max) << i;
        ASSERT_EQ(marks[i].marks->inflections.size(), direct.inflections.size()) << i;
    }
    EXPECT_FALSE(marks[1].marks->inflections.empty()) << "the hermite has an inflection";
    s.focus.selection.curve = 1;  // a selected curve: only its marks
    marks = measureLayerMarks(s, worker);
    EXPECT_FALSE(marks[0].marks);
    EXPECT_TRUE(marks[1].marks);
}
