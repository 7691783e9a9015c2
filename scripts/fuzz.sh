#!/bin/sh
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for a bounded time on a copy of the seed
# corpus in tests/fuzz/corpus. Usage: scripts/fuzz.sh [SECONDS per target, default 60]
set -eu
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-60}
BUILD=${SPLINELAB_FUZZ_BUILD:-build-fuzz}
CC=clang CXX=clang++ cmake -S . -B "$BUILD" -G Ninja -DSPLINELAB_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$BUILD" -j "$(nproc)" --target document_fuzz roundtrip_fuzz
for target in document_fuzz roundtrip_fuzz; do
  work="$BUILD/corpus-$target"
  rm -rf "$work" && mkdir -p "$work" && cp tests/fuzz/corpus/* "$work/"
  artifacts="$BUILD/artifacts-$target/" && mkdir -p "$artifacts"
  echo "fuzzing $target for ${SECONDS_EACH}s"
  "$BUILD/tests/fuzz/$target" -max_total_time="$SECONDS_EACH" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
    -dict=tests/fuzz/document.dict -print_final_stats=1 -artifact_prefix="$artifacts" "$work" 2>"$BUILD/$target.log" || {
    tail -50 "$BUILD/$target.log"; echo "fuzz: $target found a failure (input saved in $BUILD)"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$BUILD/$target.log" || true
done
echo "fuzz: no failures"
