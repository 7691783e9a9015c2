#!/bin/sh
# End-to-end test of the editor in a real window (run by ctest under the Xvfb of scripts/test.sh): open a copy
# of a document, drag a knot, insert and delete a point, undo, save with Ctrl+S after each step, and check
# the saved numbers against the view mapping; then compare the window's canvas in a screenshot with
# `splinelab render` of the saved document at the canvas's size (the same mapping rule).
# The canvas is where splinelab-test's layout report says (e2e_canvas.sh); the window is sized so that it is
# 800 x 500 with the sidebar hidden.
# Usage: e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool import compare convert python3
e2e_work
DOC="$WORK/e2e-doc.json"
# The view [0, 16] x [0, 10] in an 800 x 500 canvas at (OX, OY): 50 px per unit, so world (x, y) is at canvas
# pixel (column, row) = ((x - 0) / 16 * 800, (10 - y) / 10 * 500) = (50 x, 50 (10 - y)), and a drag by
# (dx, dy) pixels moves a point by (dx / 50, -dy / 50).
cat > "$DOC" <<'JSON'
{"splinelab": 1, "view": {"min": [0, 0], "max": [16, 10]},
 "curves": [
  {"name": "knots", "kind": "hermite", "points": [[3, 2], [8, 8], [13, 2]]},
  {"name": "patch", "kind": "bezier-spline", "points": [[2, 1], [5, 5], [11, 5], [14, 1]]}
 ]}
JSON

"$EXE" "$DOC" --window 800x500 >"$WORK/editor.log" 2>&1 &
PID=$!
cleanup() { kill $PID 2>/dev/null || true; }
trap cleanup EXIT INT TERM

WID=$(xdotool search --sync --name 'e2e-doc.json' | head -1)
echo "window $WID"
sleep 1
eval "$(xdotool getwindowgeometry --shell "$WID")"
[ "$WIDTH" = 800 ] && [ "$HEIGHT" = 500 ] || { echo "FAIL: window is ${WIDTH}x${HEIGHT}, expected 800x500"; exit 1; }

pause() { sleep "${1:-0.4}"; }
at() { xdotool mousemove --window "$WID" $(($1 + OX)) $(($2 + OY)); pause 0.25; }  # canvas pixels
save() { xdotool key ctrl+s; pause 0.6; }
check() {  # python3 assertions on the saved document
  python3 - "$DOC" "$1" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
h, s = doc["curves"][0], doc["curves"][1]
def bez(P, t):
    P = [list(p) for p in P]
    while len(P) > 1:
        P = [[(1 - t) * a[k] + t * b[k] for k in range(2)] for a, b in zip(P, P[1:])]
    return P[0]
def near(a, b, tol):
    return all(abs(x - y) <= tol for x, y in zip(a, b))
original = [[2, 1], [5, 5], [11, 5], [14, 1]]
step = sys.argv[2]
assert near(h["points"][1], [8 + 20 / 50, 8 - 10 / 50], 1e-9), ("the dragged knot", h["points"][1])
assert h["points"][0] == [3, 2] and h["points"][2] == [13, 2], h["points"]
if step == "drag":
    assert s["points"] == original, s["points"]
elif step in ("insert", "undo"):
    assert len(s["points"]) == 7, s["points"]
    P = s["points"]
    assert P[0] == [2, 1] and P[6] == [14, 1], P
    # The new joint is on the old curve (the same shape) near where the user double-clicked (t = 0.5):
    ts = [i / 20000 for i in range(20001)]
    t = min(ts, key=lambda t: (bez(original, t)[0] - P[3][0]) ** 2 + (bez(original, t)[1] - P[3][1]) ** 2)
    assert near(bez(original, t), P[3], 1e-3), ("joint off the curve", P[3])
    assert abs(t - 0.5) < 0.02, t
    # Both halves are the exact de Casteljau split at t: each new patch evaluates to the old curve.
    for u in (0.1, 0.3, 0.7, 0.9):
        assert near(bez(P[0:4], u), bez(original, u * t), 1e-6)
        assert near(bez(P[3:7], u), bez(original, t + u * (1 - t)), 1e-6)
elif step == "delete":
    assert len(s["points"]) == 4, s["points"]
print("ok:", step)
PY
}

xdotool mousemove --window "$WID" 400 250
xdotool key Tab   # hide the sidebar: the canvas is the window's width
pause
canvas_fit 800 500
echo "canvas 800x500 at ($OX, $OY) in a ${WIN_W}x${WIN_H} window"

# 1. Drag the hermite knot (8, 8), at pixel (400, 100), by (+20, +10) pixels.
at 400 100
xdotool mousedown 1
pause 0.2
at 405 102
at 412 106
at 420 110
pause 0.2
xdotool mouseup 1
pause
save
check drag

# 2. Double-click on the patch at t = 0.5: B(0.5) = (8, 4) -> pixel (400, 300). The new joint is selected.
at 400 300
xdotool click --repeat 2 --delay 90 1
pause 0.6
save
check insert

# 3. Delete the selected joint: the two patches merge again (4 points).
xdotool key Delete
pause
save
check delete

# 4. Undo the deletion.
xdotool key ctrl+z
pause
save
check undo

# 5. A screenshot without selection or hover, against the headless render of the saved state.
xdotool key Escape
at 790 490
pause 0.8
import -window "$WID" "$WORK/window.png"
convert "$WORK/window.png" -crop "800x500+$OX+$OY" +repage "$WORK/canvas.png"
# The editor's layers: render's default ones and the point labels (on in the editor for a small document).
"$EXE" render "$DOC" -o "$WORK/render.png" --size 800x500 --show curve,points,polygon,tangents,grid,labels
DIFF=$(compare -metric AE -fuzz 12% "$WORK/canvas.png" "$WORK/render.png" "$WORK/diff.png" 2>&1 || true)
echo "pixels differing by more than 12%: $DIFF of 400000 (images in $WORK)"
python3 -c "import sys; d = float(sys.argv[1]); sys.exit(0 if d <= 2000 else 1)" "$DIFF" ||
  { echo "FAIL: the window differs from the headless render (see $WORK/diff.png)"; exit 1; }

# 6. Resizing to 1 x 1 and back must not crash (issue 6: the window).
xdotool windowsize "$WID" 1 1
pause 0.6
xdotool windowsize "$WID" "$WIN_W" "$WIN_H"
pause 0.6
kill -0 $PID || { echo "FAIL: the editor died on a 1 x 1 resize"; cat "$WORK/editor.log"; exit 1; }

kill $PID
wait $PID 2>/dev/null || true
trap - EXIT INT TERM
echo "PASS"
