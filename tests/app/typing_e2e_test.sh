#!/bin/sh
# End-to-end test of typing at machine speed (issue 24, items 1 and 3), in a real window under Xvfb with input
# synthesized by xdotool: mixed-case text typed at a few milliseconds a key into the Open dialog's path field (a
# Shift pressed or released in the frame of a letter aborted the editor in Dear ImGui's InputTextEx), then quick
# taps (Ctrl+A, End, BackSpace x4) that each press and release within one frame (they were dropped, and the path
# came out wrong). The test passes when the editor is alive and opened exactly the typed path.
# Usage: typing_e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool python3
e2e_gl_preload "$EXE"
e2e_work
export SPLINELAB_FILE_CHOOSER=builtin
mkdir -p "$WORK/Mixed Case/SubFolder"
cat > "$WORK/first.json" <<'JSON'
{"splinelab": 1, "view": {"min": [0, 0], "max": [16, 10]},
 "curves": [{"name": "knots", "kind": "hermite", "points": [[3, 2], [8, 8], [13, 2]]}]}
JSON
cp "$WORK/first.json" "$WORK/Mixed Case/SubFolder/Second.JSON"

env ${GL_PRELOAD:+"$GL_PRELOAD"} "$EXE" "$WORK/first.json" --window 900x600 >"$WORK/editor.log" 2>&1 &
PID=$!
cleanup() { kill "$PID" 2>/dev/null || true; }
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; echo "--- editor log"; cat "$WORK/editor.log"; exit 1; }
WID=$(xdotool search --sync --name 'first.json' | head -1)
sleep 1
xdotool mousemove --window "$WID" 300 300
wait_for() {  # wait_for DESCRIPTION COMMAND...: up to 60 s (queued input drains a frame or two a key; a sanitizer
  # build under load draws few frames a second)
  _what=$1
  shift
  _n=0
  until "$@" >/dev/null 2>&1; do
    kill -0 "$PID" 2>/dev/null || fail "the editor died ($_what)"
    _n=$((_n + 1))
    [ $_n -lt 600 ] || fail "$_what"
    sleep 0.1
  done
}
dialog_is() {  # the layout report's open dialog: 0 none, 2 Open (EditorDialog)
  python3 -c "import json, sys; sys.exit(0 if json.load(open(sys.argv[1]))['dialog'] == int(sys.argv[2]) else 1)" \
    "$SPLINELAB_TEST_REPORT" "$1"
}

xdotool key ctrl+o
wait_for "Ctrl+O did not open the Open dialog" dialog_is 2
sleep 0.5
# Junk first, then Ctrl+A (a quick tap) so that the real path replaces it.
xdotool type --delay 4 "Some Junk/WITH Capitals"
xdotool key --delay 2 ctrl+a
xdotool type --delay 4 "$WORK/Mixed Case/SubFolder/Second.xyzw"
xdotool key --delay 2 End BackSpace BackSpace BackSpace BackSpace
xdotool type --delay 4 "JSON"
xdotool key Return
wait_for "the typed path was not opened exactly (window: $(xdotool getwindowname "$WID" 2>/dev/null))" \
  sh -c "xdotool getwindowname $WID | grep -q '^Second.JSON'"
kill -0 "$PID" 2>/dev/null || fail "the editor died"
grep -q "internal error" "$WORK/editor.log" && fail "an assertion failed"
echo "ok: mixed-case text and quick taps typed at machine speed opened exactly the typed path"

# A longer burst at 1 ms a key: the editor stays alive (and the queued input drains).
xdotool key ctrl+o
wait_for "Ctrl+O did not open the Open dialog again" dialog_is 2
sleep 0.3
for i in 1 2 3; do xdotool type --delay 1 "AbCdEfGhIjKlMnOpQrStUvWxYz/"; done
xdotool key --delay 1 ctrl+a BackSpace Escape
sleep 0.5
dialog_is 0 || xdotool key Escape  # the first Escape may only end the field's edit
wait_for "Escape did not close the dialog" dialog_is 0
kill -0 "$PID" 2>/dev/null || fail "the editor died typing a burst"
echo "ok: a burst of mixed-case text at 1 ms a key"
