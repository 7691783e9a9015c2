// Flattening on 10,000 random cubics at 0.25, in one run: ours, Wang's uniform, Cairo and AGG, with the segment
// count, its ratio to the optimum, the worst deviation and the curves that miss the tolerance as counters.
#include <benchmark/benchmark.h>
#include <cairo.h>

#include <agg_curves.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

#include "cubic_set.hpp"
#include "curves/flatten.hpp"
#include "curves/flatten_reference.hpp"

namespace {

using namespace splinelab;
using namespace splinelab::bench;

const std::vector<Cubic>& curves() {
    static const std::vector<Cubic> cs = randomCubics();
    return cs;
}

double optimumTotal() {
    static const double total = [] {
        double s = 0;
        for (const Cubic& c : curves()) s += flatteningOptimumSegments(c, kTolerance);
        return s;
    }();
    return total;
}

// AGG's curve4_div stops subdividing when d1 + d2 < 0.5 / approximation_scale, d1 and d2 the distances of the inner
// control points from the chord line. The curve then strays at most 4/9 (d1 + d2) from it (the Bernstein blend
// 3t(1-t)^2 d1 + 3t^2(1-t) d2 peaks at 4/9 when one of them is 0), so scale 8/9 is the loosest setting whose own
// criterion promises 0.25 (its collinear branch and recursion limit aside); scale 1, AGG's default, promises 0.222.
constexpr double kAggScaleFor025 = 8.0 / 9.0;

// One method: flattens a cubic into points (x, y), first and last included.
using Method = std::function<void(const Cubic&, std::vector<XY>&)>;

struct Cairo {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(surface);
    Cairo() { cairo_set_tolerance(cr, kTolerance); }
    ~Cairo() {
        cairo_destroy(cr);
        cairo_surface_destroy(surface);
    }
    // cairo_copy_path_flat returns MOVE_TO then LINE_TOs; Cairo keeps coordinates in 24.8 fixed point.
    template <class Sink>
    void flatten(const Cubic& c, Sink&& sink) {
        cairo_new_path(cr);
        cairo_move_to(cr, c[0].x, c[0].y);
        cairo_curve_to(cr, c[1].x, c[1].y, c[2].x, c[2].y, c[3].x, c[3].y);
        cairo_path_t* path = cairo_copy_path_flat(cr);
        for (int i = 0; i < path->num_data; i += path->data[i].header.length) {
            const cairo_path_data_t* d = &path->data[i];
            if (d->header.type == CAIRO_PATH_MOVE_TO || d->header.type == CAIRO_PATH_LINE_TO) sink(d[1].point.x, d[1].point.y);
        }
        cairo_path_destroy(path);
    }
};

Cairo& cairo() {
    static Cairo c;
    return c;
}

template <class Sink>
void aggFlatten(const Cubic& c, double scale, Sink&& sink) {
    agg::curve4_div curve;
    curve.approximation_scale(scale);
    curve.init(c[0].x, c[0].y, c[1].x, c[1].y, c[2].x, c[2].y, c[3].x, c[3].y);
    curve.rewind(0);
    double x, y;
    unsigned cmd;
    while (!agg::is_stop(cmd = curve.vertex(&x, &y))) sink(x, y);
}

void toXY(const std::vector<FlatVertex>& v, std::vector<XY>& out) {
    out.clear();
    for (const FlatVertex& f : v) out.push_back({f.p.x, f.p.y});
}

// Quality counters, measured once outside the timed loop.
struct Quality {
    double segments = 0, worst = 0, worstParam = 0;
    int misses = 0;
};

Quality measure(const Method& m, bool withParams, void (*flat)(std::span<const Point>, double, double, double,
                                                               std::vector<FlatVertex>&, bool)) {
    Quality q;
    std::vector<XY> poly;
    std::vector<FlatVertex> v;
    for (const Cubic& c : curves()) {
        m(c, poly);
        q.segments += static_cast<double>(poly.size() - 1);
        double dev = hausdorffDeviation(c, poly);
        if (withParams) {
            v.clear();
            flat(c, kTolerance, 0, 1, v, true);
            const double dp = flatteningDeviation(c, v, 0, 1, 64);
            q.worstParam = std::max(q.worstParam, dp);
            dev = std::max(dev, dp);
        }
        q.worst = std::max(q.worst, dev);
        if (dev > kTolerance * (1 + 1e-9)) ++q.misses;
    }
    return q;
}

void setCounters(benchmark::State& state, const Quality& q) {
    state.counters["segments"] = q.segments;
    state.counters["optimum"] = optimumTotal();
    state.counters["seg_per_opt"] = q.segments / optimumTotal();
    state.counters["worst_dev"] = q.worst;
    state.counters["misses"] = q.misses;
    // Seconds per curve (Google Benchmark prints it scaled, e.g. "120n/s" is read as 120 ns per curve).
    state.counters["per_curve"] =
        benchmark::Counter(kCurveCount, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Ours(benchmark::State& state) {
    static const Quality q = measure(
        [](const Cubic& c, std::vector<XY>& out) {
            std::vector<FlatVertex> v;
            flattenBezier(c, kTolerance, 0, 1, v);
            toXY(v, out);
        },
        true, &flattenBezier);
    std::vector<FlatVertex> out;
    out.reserve(4096);
    for (auto _ : state) {
        for (const Cubic& c : curves()) {
            out.clear();
            flattenBezier(c, kTolerance, 0, 1, out);
            benchmark::DoNotOptimize(out.data());
        }
        benchmark::ClobberMemory();
    }
    setCounters(state, q);
}

void BM_WangUniform(benchmark::State& state) {
    static const Quality q = measure(
        [](const Cubic& c, std::vector<XY>& out) {
            std::vector<FlatVertex> v;
            flattenBezierUniformWang(c, kTolerance, 0, 1, v);
            toXY(v, out);
        },
        true, &flattenBezierUniformWang);
    std::vector<FlatVertex> out;
    out.reserve(4096);
    for (auto _ : state) {
        for (const Cubic& c : curves()) {
            out.clear();
            flattenBezierUniformWang(c, kTolerance, 0, 1, out);
            benchmark::DoNotOptimize(out.data());
        }
        benchmark::ClobberMemory();
    }
    setCounters(state, q);
}

void BM_Cairo(benchmark::State& state) {
    static const Quality q = measure(
        [](const Cubic& c, std::vector<XY>& out) {
            out.clear();
            cairo().flatten(c, [&](double x, double y) { out.push_back({x, y}); });
        },
        false, nullptr);
    std::vector<XY> out;
    out.reserve(4096);
    for (auto _ : state) {
        for (const Cubic& c : curves()) {
            out.clear();
            cairo().flatten(c, [&](double x, double y) { out.push_back({x, y}); });
            benchmark::DoNotOptimize(out.data());
        }
        benchmark::ClobberMemory();
    }
    setCounters(state, q);
}

void aggBench(benchmark::State& state, double scale) {
    const Quality q = measure(
        [scale](const Cubic& c, std::vector<XY>& out) {
            out.clear();
            aggFlatten(c, scale, [&](double x, double y) { out.push_back({x, y}); });
        },
        false, nullptr);
    std::vector<XY> out;
    out.reserve(4096);
    for (auto _ : state) {
        for (const Cubic& c : curves()) {
            out.clear();
            aggFlatten(c, scale, [&](double x, double y) { out.push_back({x, y}); });
            benchmark::DoNotOptimize(out.data());
        }
        benchmark::ClobberMemory();
    }
    setCounters(state, q);
    state.counters["agg_scale"] = scale;
}

void BM_AggCurve4Div(benchmark::State& state) { aggBench(state, kAggScaleFor025); }
void BM_AggCurve4DivScale1(benchmark::State& state) { aggBench(state, 1.0); }

// Interleaved: the same run measures all of them on the same machine state.
BENCHMARK(BM_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WangUniform)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cairo)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AggCurve4Div)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AggCurve4DivScale1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
