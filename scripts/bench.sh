#!/bin/sh
# Reproduces the tables of docs/benchmarks.md in the README's own build (RelWithDebInfo, in build-bench or
# $BUILD): the flattening benchmark (ours, Wang's uniform, Cairo, AGG on the same 10,000 seeded cubics, in one
# run), then the whole `splinelab export DOC --tolerance 0.25 --format csv` against the same job done with Cairo,
# and `splinelab --version` for the part of both that is process start (needs hyperfine).
# BUILD_TYPE=Release scripts/bench.sh measures a Release (-O3) build instead, in build-bench-release.
set -eu
cd "$(dirname "$0")/.."
BUILD_TYPE=${BUILD_TYPE:-RelWithDebInfo}
if [ "$BUILD_TYPE" = RelWithDebInfo ]; then BUILD=${BUILD:-build-bench}; else BUILD=${BUILD:-build-bench-release}; fi
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DSPLINELAB_BENCH=ON >/dev/null
cmake --build "$BUILD" -j2 --target flatten_bench make_cubic_document cairo_export_csv splinelab >/dev/null
echo "build: $BUILD_TYPE ($BUILD)"
"$BUILD/bench/flatten_bench" --benchmark_repetitions=8 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
    --benchmark_out="$BUILD/flatten_bench.json" --benchmark_out_format=json
"$BUILD/bench/make_cubic_document" "$BUILD/cubics.json"
if command -v hyperfine >/dev/null 2>&1; then
    hyperfine -N -w 3 -r 30 --output=null --export-json "$BUILD/export_bench.json" \
        "$BUILD/splinelab export $BUILD/cubics.json --tolerance 0.25 --format csv" \
        "$BUILD/bench/cairo_export_csv $BUILD/cubics.json 0.25" \
        "$BUILD/splinelab --version"
    python3 bench/bench_table.py "$BUILD/flatten_bench.json" "$BUILD/export_bench.json"
else
    echo "hyperfine not found (apt-get install hyperfine): export comparison skipped" >&2
    python3 bench/bench_table.py "$BUILD/flatten_bench.json"
fi
# Startup of the commands that do not draw (docs/benchmarks-startup.md), in the README's build.
sh scripts/bench-startup.sh
