#!/bin/sh
# Commands that do not draw load no GL library (issue 14): `--version`, `--help` and `export` load neither
# OSMesa (nor LLVM behind it), nor libGL, nor GLFW and libX11; `render` does load OSMesa, which shows that
# the check sees a library loaded with dlopen. Read from the dynamic loader's own log (LD_DEBUG=libs).
# Usage: startup_libraries_test.sh SPLINELAB_EXECUTABLE WORK_DIR
set -eu
EXE=$1
WORK=$2
rm -rf "$WORK"
mkdir -p "$WORK"
printf '{"splinelab": 1, "curves": [{"kind": "hermite", "points": [[0, 0], [100, 50]]}]}\n' >"$WORK/two-points.json"
GL_LIBRARIES='lib(OSMesa|LLVM|GL|GLX|EGL|glfw|X11|xcb)[.-]'

loaded() {  # the libraries the loader opened for one run of the command line "$@"
  LD_DEBUG=libs LD_DEBUG_OUTPUT="$WORK/ld" "$@" >/dev/null 2>&1 || true
  sed -n 's/.*calling init: //p' "$WORK"/ld.* | sort -u
  rm -f "$WORK"/ld.*
}

status=0
for args in "--version" "--help" "export $WORK/two-points.json" "export $WORK/two-points.json --format svg"; do
  # shellcheck disable=SC2086
  libs=$(loaded "$EXE" $args | grep -E "$GL_LIBRARIES" || true)
  if [ -n "$libs" ]; then
    echo "FAIL: splinelab $args loads $(echo "$libs" | tr '\n' ' ')"
    status=1
  fi
done
loaded "$EXE" render "$WORK/two-points.json" -o "$WORK/two-points.png" --size 64x40 | grep -q 'libOSMesa\.so' ||
  { echo "FAIL: render does not load libOSMesa (or LD_DEBUG does not show dlopen'ed libraries)"; status=1; }
exit $status
