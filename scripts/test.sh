#!/bin/sh
# Installs what is needed, builds splinelab, and runs the whole test suite: the tests of the Release build (GUI ones
# under a private Xvfb when there is no display), the curve core's tests under valgrind memcheck, the same tests
# built with AddressSanitizer + UndefinedBehaviorSanitizer, and the document fuzzers for a bounded time. Every build
# fails on any compiler warning. SPLINELAB_QUICK=1 runs the first part only.
set -eu
cd "$(dirname "$0")/.."
sh scripts/setup-debian.sh
BUILD=${SPLINELAB_BUILD:-build}
JOBS=$(nproc)

XVFB_PID=""
cleanup() { if [ -n "$XVFB_PID" ]; then kill "$XVFB_PID" 2>/dev/null || true; fi; }
trap cleanup EXIT INT TERM
if [ -z "${DISPLAY:-}" ]; then
  # A display number nobody uses, so parallel runs and a developer's own X server are left alone.
  for n in 99 98 97 96 95 94 93 92 91 90; do
    if [ ! -e "/tmp/.X11-unix/X$n" ] && [ ! -e "/tmp/.X$n-lock" ]; then
      Xvfb ":$n" -screen 0 1600x1000x24 -nolisten tcp >/dev/null 2>&1 &
      XVFB_PID=$!
      export DISPLAY=":$n"
      break
    fi
  done
  i=0
  while [ $i -lt 50 ] && [ ! -e "/tmp/.X11-unix/X${DISPLAY#:}" ]; do sleep 0.1; i=$((i + 1)); done
fi

# The tests run on the Release build (-O3), not on the README's RelWithDebInfo (-O2 -g) that developers build: GCC 12
# warns at -O3 where it is silent at -O2 (-Wrestrict, -Wmaybe-uninitialized), and a third full build beside it and
# the sanitizer build would cost CI about ten minutes. Its own folder, so that a developer's build stays as made.
REL="$BUILD-release"
echo "== build and test ($REL: Release, -O3)"
cmake -S . -B "$REL" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPLINELAB_WERROR=ON
cmake --build "$REL" -j "$JOBS"
ctest --test-dir "$REL" --output-on-failure -j 2 --timeout 600

if [ "${SPLINELAB_QUICK:-0}" = 1 ]; then exit 0; fi

echo "== valgrind memcheck of the curve core (a read of memory never written, which ASan does not see, once made"
echo "   its vertices depend on the caller's stack)"
# (All but the degree-60 robustness cases, which take minutes under valgrind; about a minute in all.)
valgrind --error-exitcode=9 --quiet "$REL/tests/curves/curves_tests" --gtest_filter='-Robustness.*'

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and test ($BUILD-asan)"
cmake -S . -B "$BUILD-asan" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSPLINELAB_SANITIZE=ON -DSPLINELAB_BENCH=OFF -DSPLINELAB_WERROR=ON
cmake --build "$BUILD-asan" -j "$JOBS"
# intercept_tls_get_addr=0: the sanitizer runtime of GCC 12 (Debian 12) takes a dynamic TLS block (Mesa's, loaded
# with dlopen) whose start happens to lie 16 bytes into a page for a pre-2.25 glibc header and reads a bogus range
# from it, and LeakSanitizer's tracer then dies on exit (SIGSEGV, "Tracer caught signal 11"), whatever the program
# did: it struck `render` of one lecture figure, every time, on an unchanged code path. Fixed upstream in GCC 14.
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:intercept_tls_get_addr=0" \
LSAN_OPTIONS="suppressions=$(pwd)/tests/sanitizer/lsan.supp:print_suppressions=0" \
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  ctest --test-dir "$BUILD-asan" --output-on-failure -j 2 --timeout 900

echo "== fuzzing the document loader"
sh scripts/fuzz.sh "${SPLINELAB_FUZZ_SECONDS:-60}"
