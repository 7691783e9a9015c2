#!/bin/sh
# End-to-end test of the window under abuse (issue 6: the window), under Xvfb driven by xdotool: resizing to
# 1 x 1 and back, minimising, unmapping, a very fast drag (thousands of motion events with no pause, far
# outside the window too), very fast hovering, and bad files dropped on the window. After each the editor must
# be alive; at the end it must still work: the dragged knot is where the last motion left it, Ctrl+S saves,
# and closing the window quits with status 0.
# Drops: xdotool cannot drag files, so the editor's test seam SPLINELAB_TEST_DROP=PATH makes SIGUSR1 drop PATH
# through the same callback a window system's drop uses. Only splinelab-test has the seam (cmake/TestSeams.cmake).
# Usage: window_e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool python3 cmp
e2e_gl_preload "$EXE"
e2e_work
export HOME="$WORK"
DOC="$WORK/window-doc.json"
DROP="$WORK/dropped.json"
# The view [0, 16] x [0, 10] in an 800 x 500 canvas at (OX, OY): world (x, y) is at window pixel
# (OX + 50 x, OY + 50 (10 - y)).
cat > "$DOC" <<'JSON'
{"splinelab": 1, "view": {"min": [0, 0], "max": [16, 10]},
 "curves": [{"name": "knots", "kind": "hermite", "points": [[3, 2], [8, 8], [13, 2]]}]}
JSON

env ${GL_PRELOAD:+"$GL_PRELOAD"} SPLINELAB_TEST_DROP="$DROP" "$EXE" "$DOC" --window 800x500 >"$WORK/editor.log" 2>&1 &
PID=$!
cleanup() { kill -9 $PID 2>/dev/null || true; }
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; echo "--- editor log"; cat "$WORK/editor.log"; exit 1; }
pause() { sleep "${1:-0.4}"; }
alive() { kill -0 $PID 2>/dev/null || fail "the editor died: $1"; }
title() { xdotool getwindowname "$WID"; }

WID=$(xdotool search --sync --name 'window-doc.json' | head -1)
pause 1
xdotool mousemove --window "$WID" 400 250
xdotool key Tab  # hide the sidebar: the canvas is the window's width
pause
canvas_fit 800 500

# 1. Files dropped on the window (while the document is clean, so a drop opens at once). First a good one,
#    which shows the drop reaches the open path; then bad ones: each is refused, the open document stays
#    (title unchanged), the editor lives.
cp "$DOC" "$DROP"
kill -USR1 $PID
pause 1.2  # the loop wakes at least every 0.5 s
[ "$(title)" = "dropped.json - splinelab" ] || fail "a good dropped file was not opened: $(title)"
drop() {
  kill -USR1 $PID
  pause 1.2
  alive "dropping $1"
  [ "$(title)" = "dropped.json - splinelab" ] || fail "dropping $1 changed the open document: $(title)"
}
python3 -c "import sys; sys.stdout.write('[' * 100000)" > "$DROP"; drop "100000 nested ["
head -c 65536 /dev/urandom > "$DROP"; drop "binary junk"
printf '{"splinelab": 1, "curves": [' > "$DROP"; drop "a truncated document"
printf '{"splinelab": 1, "curves": [{"kind": "bezier", "points": [[0, 0], [1e999, 1]]}]}' > "$DROP"; drop "an overflowing number"
rm -f "$DROP"; truncate -s 300M "$DROP"; drop "a 300 MiB file"
rm -f "$DROP"; mkdir "$DROP"; drop "a folder"
rmdir "$DROP"; drop "a file that does not exist"
DOC="$DROP"  # the open document's file from here on (Ctrl+S writes it again)

# 2. 1 x 1 and back, twice; minimise (without a window manager Xvfb keeps the window mapped) and unmap.
for i in 1 2; do
  xdotool windowsize "$WID" 1 1; pause 0.5; alive "resized to 1 x 1"
  xdotool windowsize "$WID" "$WIN_W" "$WIN_H"; pause 0.5; alive "resized back"
done
xdotool windowminimize "$WID"; pause 0.5; alive "minimised"
xdotool windowunmap "$WID"; pause 0.5; alive "unmapped"
xdotool windowmap "$WID"; pause 0.8; alive "mapped again"
eval "$(xdotool getwindowgeometry --shell "$WID")"
[ "$WIDTH" = "$WIN_W" ] && [ "$HEIGHT" = "$WIN_H" ] || fail "the window is ${WIDTH}x${HEIGHT} after resizing back"

# 3. Very fast hovering: 3000 motion events across the whole screen (the window and far beyond it) in one
#    xdotool process, no pauses.
eval "$(xdotool getdisplaygeometry --shell)"
python3 - "$WIDTH" "$HEIGHT" > "$WORK/hover.xdo" <<'PY'
import sys
w, h = int(sys.argv[1]), int(sys.argv[2])
print(" ".join("mousemove %d %d" % ((i * 37) % w, (i * 53) % h) for i in range(3000)))
PY
xdotool $(cat "$WORK/hover.xdo"); pause 0.5; alive "a burst of 3000 motion events"

# 4. A very fast drag of knot (8, 8) at canvas pixel (400, 100): 3000 moves with no pause, across the window
#    and the screen beyond it, ending at canvas pixel (430, 150), which is world (8.6, 7).
xdotool mousemove --window "$WID" $((OX + 400)) $((OY + 100)); pause 0.3
xdotool mousedown 1
python3 - "$WID" "$WIDTH" "$HEIGHT" "$OX" "$OY" > "$WORK/drag.xdo" <<'PY'
import sys
wid, w, h, ox, oy = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
out = ["mousemove %d %d" % ((i * 41) % w, (i * 29) % h) for i in range(3000)]
out.append("mousemove --window %s %d %d" % (wid, ox + 430, oy + 150))
print(" ".join(out))
PY
xdotool $(cat "$WORK/drag.xdo")
pause 0.5
xdotool mouseup 1
pause 0.6
alive "a very fast drag"
case "$(title)" in *'*'*) ;; *) fail "the fast drag moved nothing: $(title)";; esac

# 5. Still working: Ctrl+S saves, and the knot is where the drag's last motion left it.
xdotool mousemove --window "$WID" $((OX + 790)) $((OY + 490)); pause 0.3
xdotool key ctrl+s
pause 0.8
python3 - "$DOC" <<'PY' || fail "the saved document"
import json, sys
p = json.load(open(sys.argv[1]))["curves"][0]["points"]
assert p[0] == [3, 2] and p[2] == [13, 2], p
assert abs(p[1][0] - 8.6) < 1e-9 and abs(p[1][1] - 7) < 1e-9, ("the dragged knot", p[1])
print("ok: saved", p)
PY
[ "$(title)" = "dropped.json - splinelab" ] || fail "still dirty after Ctrl+S: $(title)"

# 6. A clean quit (the window manager's close; the document is saved, so no question): exit status 0, and
#    under the sanitizers LeakSanitizer has checked the editor's whole life.
python3 "$(dirname "$0")/x11_close_window.py" "$WID" || fail "cannot send the close request"
i=0
while kill -0 $PID 2>/dev/null; do i=$((i + 1)); [ $i -lt 100 ] || fail "the editor did not quit on close"; pause 0.1; done
status=0; wait $PID || status=$?
[ $status = 0 ] || fail "the editor exited with status $status on a clean quit"
grep -E "AddressSanitizer|runtime error|LeakSanitizer" "$WORK/editor.log" && fail "sanitizer report"
trap - EXIT INT TERM
echo "PASS"
