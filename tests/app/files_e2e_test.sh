#!/bin/sh
# End-to-end test of the file dialogs in a real window (900 x 600): open a document through the built-in browser by
# typing paths (a folder, then a file in it), check that it opened and that the recent files remember it (most
# recent first, the folder with them); then export through the GUI's Export dialog with samples N, and with
# spacing D by arc length, and compare each file byte for byte with what `splinelab export` writes with the same
# options. The built-in browser is forced (SPLINELAB_FILE_CHOOSER=builtin), as in every test.
# Usage: files_e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool python3 cmp
e2e_work
mkdir -p "$WORK/docs/sub"
export SPLINELAB_FILE_CHOOSER=builtin
cat > "$WORK/docs/first.json" <<'JSON'
{"splinelab": 1, "view": {"min": [0, 0], "max": [16, 10]},
 "curves": [{"name": "knots", "kind": "hermite", "points": [[3, 2], [8, 8], [13, 2]]}]}
JSON
cat > "$WORK/docs/sub/second.json" <<'JSON'
{"splinelab": 1, "view": {"min": [0, 0], "max": [16, 10]},
 "curves": [{"name": "arch", "kind": "bezier-spline", "points": [[2, 1], [5, 5], [11, 5], [14, 1]]},
            {"name": "wave", "kind": "catmull-rom", "points": [[1, 8], [4, 9], [8, 7], [12, 9]]}]}
JSON

cd "$WORK/docs"
"$EXE" first.json --window 900x600 >"$WORK/editor.log" 2>&1 &
PID=$!
cleanup() { kill $PID 2>/dev/null || true; }
trap cleanup EXIT INT TERM
WID=$(xdotool search --sync --name 'first.json' | head -1)
sleep 1
xdotool mousemove --window "$WID" 300 300
pause() { sleep "${1:-0.5}"; }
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

dialog_is() {  # the layout report's open dialog: 0 none, 2 Open, 3 Export (EditorDialog)
  python3 -c "import json, sys; sys.exit(0 if json.load(open(sys.argv[1]))['dialog'] == int(sys.argv[2]) else 1)" \
    "$SPLINELAB_TEST_REPORT" "$1"
}

# 1. Open through the browser: Ctrl+O, type a folder (entered), then a file in it.
xdotool key ctrl+o
wait_for "Ctrl+O did not open the Open dialog" dialog_is 2
pause
xdotool type --delay 30 "sub/"
xdotool key Return
pause
xdotool type --delay 30 "second.json"
xdotool key Return
wait_for "the browser did not open sub/second.json (window: $(xdotool getwindowname "$WID"))" \
  sh -c "xdotool getwindowname $WID | grep -q '^second.json'"
echo "ok: opened sub/second.json through the browser"
python3 - "$XDG_STATE_HOME/splinelab/remembered.json" "$WORK/docs" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
docs = sys.argv[2]
assert r["splinelab-remembered"] == 1, r
assert r["recent"] == [docs + "/sub/second.json", docs + "/first.json"], r["recent"]
assert r["folder"] == docs + "/sub", r["folder"]
print("ok: recent files", r["recent"], "folder", r["folder"])
PY

# 2. Export with --samples 37: Ctrl+E, the name field has the focus; Tab Tab reaches N (after T).
wait_for "a dialog stayed open" dialog_is 0
xdotool key ctrl+e
wait_for "Ctrl+E did not open the Export dialog" dialog_is 3
pause
xdotool type --delay 20 "$WORK/gui-samples.csv"
xdotool key Tab; pause 0.3; xdotool key Tab; pause 0.3
xdotool type --delay 30 "37"; pause 0.3
xdotool key Return
wait_for "the GUI did not export gui-samples.csv" test -s "$WORK/gui-samples.csv"
"$EXE" export "$WORK/docs/sub/second.json" --format csv --samples 37 -o "$WORK/cli-samples.csv"
cmp "$WORK/gui-samples.csv" "$WORK/cli-samples.csv" || { echo "FAIL: the GUI's csv differs from the command line's"; exit 1; }
echo "ok: GUI export = splinelab export --format csv --samples 37 ($(wc -l <"$WORK/cli-samples.csv") lines)"

# 3. Export as json (the typed extension picks the format) with --spacing 0.75: Tab x3 reaches D.
wait_for "a dialog stayed open" dialog_is 0
xdotool key ctrl+e
wait_for "Ctrl+E did not open the Export dialog" dialog_is 3
pause
xdotool type --delay 20 "$WORK/gui-spacing.json"
xdotool key Tab; pause 0.3; xdotool key Tab; pause 0.3; xdotool key Tab; pause 0.3
xdotool type --delay 30 "0.75"; pause 0.3
xdotool key Return
wait_for "the GUI did not export gui-spacing.json" test -s "$WORK/gui-spacing.json"
"$EXE" export "$WORK/docs/sub/second.json" --format json --spacing 0.75 -o "$WORK/cli-spacing.json"
cmp "$WORK/gui-spacing.json" "$WORK/cli-spacing.json" || { echo "FAIL: the GUI's json differs from the command line's"; exit 1; }
echo "ok: GUI export = splinelab export --format json --spacing 0.75"

kill $PID
wait $PID 2>/dev/null || true
trap - EXIT INT TERM
echo "PASS"
