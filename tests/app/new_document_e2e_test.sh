#!/bin/sh
# End-to-end test of issue 24, item 4 in a real window (900 x 600): `splinelab fresh.json` where fresh.json does not
# exist opens the editor on a new, empty document of that name (not "cannot open: no such file"); a curve added
# with the sidebar's Add curve and Ctrl+S create the file, and it loads (`splinelab measure`) with the points the
# editor drew (the layout report's markers).
# Usage: new_document_e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool python3
e2e_work
e2e_gl_preload "$EXE"
mkdir -p "$WORK/docs"
cd "$WORK/docs"
[ ! -e fresh.json ] || { echo "FAIL: fresh.json exists before the test"; exit 1; }
env ${GL_PRELOAD:+"$GL_PRELOAD"} "$EXE" fresh.json --window 900x600 >"$WORK/editor.log" 2>&1 &
PID=$!
cleanup() { kill $PID 2>/dev/null || true; }
trap cleanup EXIT INT TERM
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
report_has() {  # report_has PYTHON-EXPRESSION (on r, the layout report)
  python3 -c "import json, sys; r = json.load(open(sys.argv[1])); sys.exit(0 if ($1) else 1)" "$SPLINELAB_TEST_REPORT"
}
# The window, while the editor lives (before the fix it exited at once: "cannot open: no such file").
WID=""
_n=0
while [ -z "$WID" ]; do
  kill -0 $PID 2>/dev/null || { echo "FAIL: the editor exited on the missing fresh.json:"; cat "$WORK/editor.log"; exit 1; }
  WID=$(xdotool search --name 'fresh.json' 2>/dev/null | head -1) || true
  _n=$((_n + 1))
  [ $_n -lt 100 ] || { echo "FAIL: no window fresh.json"; cat "$WORK/editor.log"; exit 1; }
  [ -n "$WID" ] || sleep 0.1
done
wait_for "no layout report" test -s "$SPLINELAB_TEST_REPORT"
report_has 'r["markers"] == [] and r["window"] == [900, 600]' || { echo "FAIL: not an empty document"; cat "$SPLINELAB_TEST_REPORT"; exit 1; }
[ ! -e fresh.json ] || { echo "FAIL: opening wrote fresh.json"; exit 1; }
echo "ok: the editor opened on the missing fresh.json, an empty document"

# Add curve: the button at the right end of the sidebar's "New curve" row (177 px below the sidebar's top at this
# size and the default font).
SX=$(python3 -c "import json, sys; r = json.load(open(sys.argv[1])); print(int(r['sidebar'][2]) - 48)" "$SPLINELAB_TEST_REPORT")
SY=$(python3 -c "import json, sys; r = json.load(open(sys.argv[1])); print(int(r['sidebar'][1]) + 159)" "$SPLINELAB_TEST_REPORT")
xdotool mousemove --window "$WID" "$SX" "$SY" click 1
wait_for "Add curve made no curve" report_has 'len([m for m in r["markers"] if m[1] == "point"]) >= 2'
xdotool mousemove --window "$WID" 300 300
sleep 0.3
xdotool key ctrl+s
wait_for "Ctrl+S did not create fresh.json" test -s fresh.json
wait_for "the title still says unsaved" sh -c "xdotool getwindowname $WID | grep -q '^fresh.json - splinelab'"
"$EXE" measure fresh.json >"$WORK/measure.txt" || { echo "FAIL: the saved fresh.json does not load"; cat fresh.json; exit 1; }
python3 - fresh.json "$SPLINELAB_TEST_REPORT" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
report = json.load(open(sys.argv[2]))
drawn = [m[5:7] for m in report["markers"] if m[0] == 0 and m[1] == "point"]
assert len(doc["curves"]) == 1, doc
saved = doc["curves"][0]["points"]
assert len(saved) == len(drawn) and all(abs(a - b) <= 1e-9 * max(1, abs(b)) for p, q in zip(saved, drawn) for a, b in zip(p, q)), (saved, drawn)
print("ok: Ctrl+S created fresh.json with the added", doc["curves"][0]["kind"], "and its", len(saved), "points")
PY
