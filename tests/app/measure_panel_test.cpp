// The Measure panel's rows and its cache: measure's facts, rounded for reading, and measuring that never holds up
// a frame.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "editor/measure_panel.hpp"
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

TEST(MeasureCache, ALongCurveIsMeasuredOffTheFrame) {
    Curve wave;
    wave.kind = CurveKind::Hermite;
    for (int i = 0; i < 10000; ++i) wave.points.push_back(Point(i, 50 * std::sin(i * 0.37), 0));
    MeasureCache cache;
    const auto start = std::chrono::steady_clock::now();
    MeasureCache::Answer a = cache.get(wave, 0, std::chrono::milliseconds(0));
    const double askMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    EXPECT_FALSE(a.current);
    EXPECT_EQ(a.measurements, nullptr) << "nothing yet";
    EXPECT_LT(askMs, 50) << "asking does not measure";
    // It arrives; then asking again for the same curve is immediate and does not measure again.
    for (int i = 0; i < 600 && !a.current; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        a = cache.get(wave, 0, std::chrono::milliseconds(0));
    }
    ASSERT_TRUE(a.current);
    const unsigned generation = a.generation;
    EXPECT_EQ(a.measurements->joints.size(), 9998u);
    std::printf("measuring a 10^4-knot hermite took %.0f ms on the worker\n", a.seconds * 1e3);
    // A drag: the curve changes; the last measurements stay until the new ones are made.
    Curve dragged = wave;
    dragged.points[5000].y += 10;
    a = cache.get(dragged, 0, std::chrono::milliseconds(0));
    EXPECT_FALSE(a.current);
    ASSERT_NE(a.measurements, nullptr);
    EXPECT_EQ(a.generation, generation);
    EXPECT_EQ(*a.measured, wave);
    a = cache.get(dragged, 0, std::chrono::hours(1));  // headless: waits
    EXPECT_TRUE(a.current);
    EXPECT_EQ(*a.measured, dragged);
    EXPECT_NE(a.generation, generation);
    // A small curve is measured within the frame's wait.
    const Curve small = curve(CurveKind::Bezier, {{0, 0, 0}, {1, 2, 0}, {3, 2, 0}, {4, 0, 0}});
    EXPECT_TRUE(cache.get(small, 1, std::chrono::milliseconds(200)).current);
}
