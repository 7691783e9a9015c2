#!/bin/sh
# End-to-end test of issue 24, item 6 in a real window (900 x 600): a double-click on the kind panel's "Keep the
# shape" converts once. After the first click the panel offers the new kind's counterpart (a bezier-spline's is
# hermite), and the second click used to convert the curve back. The hermite of three knots becomes the exact
# bezier-spline of 7 points, and stays one; Ctrl+S shows it.
# Usage: kind_double_click_e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool python3
e2e_work
e2e_gl_preload "$EXE"
DOC="$WORK/kinds.json"
cat > "$DOC" <<'JSON'
{"splinelab": 1, "view": {"min": [0, 0], "max": [16, 10]},
 "curves": [{"name": "knots", "kind": "hermite", "points": [[3, 2], [8, 8], [13, 2]]}]}
JSON
env ${GL_PRELOAD:+"$GL_PRELOAD"} "$EXE" "$DOC" --window 900x600 >"$WORK/editor.log" 2>&1 &
PID=$!
cleanup() { kill $PID 2>/dev/null || true; }
trap cleanup EXIT INT TERM
WID=$(xdotool search --sync --name 'kinds.json' | head -1)
wait_for() {  # wait_for DESCRIPTION COMMAND...: up to 10 s
  _what=$1
  shift
  _n=0
  until "$@" >/dev/null 2>&1; do
    _n=$((_n + 1))
    [ $_n -lt 100 ] || { echo "FAIL: $_what"; cat "$WORK/editor.log"; exit 1; }
    sleep 0.1
  done
}
wait_for "no layout report" test -s "$SPLINELAB_TEST_REPORT"
# Select the curve by its middle knot (its marker's place in the report), then double-click Keep the shape: at
# this size and the default font, 82 px right of the sidebar's left edge and 283 px below its top.
set -- $(python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
m = [m for m in r['markers'] if m[1] == 'point' and m[2] == 1][0]
print(int(round(m[3])), int(round(m[4])), int(r['sidebar'][0]) + 82, int(r['sidebar'][1]) + 283)" "$SPLINELAB_TEST_REPORT")
xdotool mousemove --window "$WID" "$1" "$2" click 1
sleep 0.8
xdotool mousemove --window "$WID" "$3" "$4"
sleep 0.5
xdotool click --repeat 2 --delay 90 1
sleep 0.8
xdotool mousemove --window "$WID" 300 560
sleep 0.3
xdotool key ctrl+s
wait_for "Ctrl+S did not save" sh -c "xdotool getwindowname $WID | grep -q '^kinds.json - splinelab'"
python3 - "$DOC" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))["curves"][0]
assert c["kind"] == "bezier-spline", ("converted twice (or not at all): the curve is a " + c["kind"], c)
assert len(c["points"]) == 7, c["points"]
for got, want in zip(c["points"][::3], [[3, 2], [8, 8], [13, 2]]):
    assert all(abs(a - b) <= 1e-12 for a, b in zip(got, want)), (got, want)
print("ok: a double-click on Keep the shape converted the hermite once, to a bezier-spline of 7 points")
PY
