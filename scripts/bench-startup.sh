#!/bin/sh
# Reproduces the startup table of docs/benchmarks-startup.md (scripts/bench.sh runs it last): whole processes,
# hyperfine, in the README's own build (RelWithDebInfo) in build-bench like bench.sh (or $STARTUP_BUILD):
# `--version`, `export` and `render` of a two-point document, against /bin/true and a C++ hello-world.
set -eu
cd "$(dirname "$0")/.."
if ! command -v hyperfine >/dev/null 2>&1; then
    echo "hyperfine not found (apt-get install hyperfine): startup table skipped" >&2
    exit 0
fi
SB=${STARTUP_BUILD:-build-bench}
cmake -S . -B "$SB" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPLINELAB_BENCH=ON >/dev/null
cmake --build "$SB" -j2 --target splinelab startup_hello >/dev/null
printf '{"splinelab": 1, "curves": [{"kind": "hermite", "points": [[0, 0], [100, 50]]}]}\n' >"$SB/two-points.json"
# Many runs for the millisecond commands, whose spread on a shared machine is larger than their cost.
hyperfine -N -w 10 -r 200 --output=null --export-json "$SB/startup_bench.json" \
    /bin/true "$SB/bench/startup_hello" "$SB/splinelab --version" "$SB/splinelab export $SB/two-points.json"
hyperfine -N -w 2 -r 20 --output=null --export-json "$SB/startup_render_bench.json" \
    "$SB/splinelab render $SB/two-points.json -o $SB/two-points.png"
python3 bench/startup_table.py "$SB/startup_bench.json" "$SB/startup_render_bench.json"
