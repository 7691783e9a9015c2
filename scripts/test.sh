#!/bin/sh
# Installs what is needed, builds splinelab, and runs the whole test suite (GUI tests under a private Xvfb).
set -eu
cd "$(dirname "$0")/.."
sh scripts/setup-debian.sh
BUILD=${SPLINELAB_BUILD:-build}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build "$BUILD" -j "$(nproc)"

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

ctest --test-dir "$BUILD" --output-on-failure -j 2 --timeout 600
