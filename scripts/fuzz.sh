#!/bin/sh
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs them one after another within one time budget,
# shared equally: the document loader, save and load, `convert` and `measure` in process (each from a copy of the
# document corpus in tests/fuzz/corpus, with its dictionary), and the editor's edits (from fuzz input read as
# choices, tests/app/edit_sequences.hpp). Usage: scripts/fuzz.sh [SECONDS in all, default 300]
set -eu
cd "$(dirname "$0")/.."
TOTAL=${1:-300}
BUILD=${SPLINELAB_FUZZ_BUILD:-build-fuzz}
TARGETS="document_fuzz roundtrip_fuzz convert_fuzz measure_fuzz edit_fuzz"
COUNT=$(echo $TARGETS | wc -w)
SECONDS_EACH=$((TOTAL / COUNT))
if [ "$SECONDS_EACH" -lt 1 ]; then SECONDS_EACH=1; fi
CC=clang CXX=clang++ cmake -S . -B "$BUILD" -G Ninja -DSPLINELAB_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$BUILD" -j "$(nproc)" --target $TARGETS
for target in $TARGETS; do
  work="$BUILD/corpus-$target"
  rm -rf "$work" && mkdir -p "$work"
  if [ "$target" = edit_fuzz ]; then
    # Bytes read as choices: no document corpus, no JSON dictionary; a few hundred bytes make a long sequence.
    set -- -max_len=1024
  else
    cp tests/fuzz/corpus/* "$work/"
    set -- -max_len=8192 -dict=tests/fuzz/document.dict
  fi
  artifacts="$BUILD/artifacts-$target/" && mkdir -p "$artifacts"
  echo "fuzzing $target for ${SECONDS_EACH}s"
  "$BUILD/tests/fuzz/$target" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 "$@" \
    -print_final_stats=1 -artifact_prefix="$artifacts" "$work" 2>"$BUILD/$target.log" || {
    tail -50 "$BUILD/$target.log"; echo "fuzz: $target found a failure (input saved in $artifacts)"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$BUILD/$target.log" || true
done
echo "fuzz: no failures ($COUNT targets, ${SECONDS_EACH}s each)"
