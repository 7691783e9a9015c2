#!/bin/sh
# End-to-end test of selection in a real window under Xvfb: box-select every point by dragging on empty
# canvas, nudge them all with an arrow key, start a drag and cancel it with Escape, insert a joint by
# double-click, saving with Ctrl+S after each step and checking the saved numbers against the view mapping.
# Usage: selection_e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool python3
e2e_work
DOC="$WORK/selection-doc.json"
# The view [0, 16] x [0, 10] in an 800 x 500 canvas: 50 px per unit, world (x, y) at canvas pixel (50 x, 50 (10 - y)).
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

WID=$(xdotool search --sync --name 'selection-doc.json' | head -1)
sleep 1
pause() { sleep "${1:-0.4}"; }
at() { xdotool mousemove --window "$WID" $(($1 + OX)) $(($2 + OY)); pause 0.25; }  # canvas pixels
save() { xdotool key ctrl+s; pause 0.6; }
check() {
  python3 - "$DOC" "$1" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
h, s = doc["curves"][0]["points"], doc["curves"][1]["points"]
step = sys.argv[2]
d = 1 / 50  # one pixel to the right
def near(a, b, tol=1e-9):
    return all(abs(x - y) <= tol for x, y in zip(a, b))
def bez(P, t):
    P = [list(p) for p in P]
    while len(P) > 1:
        P = [[(1 - t) * a[k] + t * b[k] for k in range(2)] for a, b in zip(P, P[1:])]
    return P[0]
hermite = [[3 + d, 2], [8 + d, 8], [13 + d, 2]]
spline = [[2 + d, 1], [5 + d, 5], [11 + d, 5], [14 + d, 1]]
assert all(near(a, b) for a, b in zip(h, hermite)), ("every hermite knot nudged by 1 px", h)
if step in ("nudge", "escape"):
    assert len(s) == 4 and all(near(a, b) for a, b in zip(s, spline)), ("every spline point nudged by 1 px", s)
elif step == "insert":
    assert len(s) == 7, s
    assert near(s[0], spline[0]) and near(s[6], spline[3]), s
    ts = [i / 20000 for i in range(20001)]
    t = min(ts, key=lambda t: (bez(spline, t)[0] - s[3][0]) ** 2 + (bez(spline, t)[1] - s[3][1]) ** 2)
    assert near(bez(spline, t), s[3], 1e-3), ("joint off the curve", s[3])
    assert abs(t - 0.5) < 0.02, t
    for u in (0.1, 0.3, 0.7, 0.9):
        assert near(bez(s[0:4], u), bez(spline, u * t), 1e-6)
        assert near(bez(s[3:7], u), bez(spline, t + u * (1 - t)), 1e-6)
print("ok:", step)
PY
}

xdotool mousemove --window "$WID" 400 250
xdotool key Tab   # hide the sidebar: the canvas is the window's width
canvas_fit 800 500
pause

# 1. A box from the empty corner (20, 20) to (780, 480) takes all seven points; Right nudges them by 1 px.
at 20 20
xdotool mousedown 1
pause 0.2
at 300 200
at 600 400
at 780 480
pause 0.2
xdotool mouseup 1
pause
xdotool key Right
pause
save
check nudge

# 2. Drag the top Hermite knot (now at pixel (401, 100)) and press Escape before releasing: nothing moves.
at 401 100
xdotool mousedown 1
pause 0.2
at 420 120
at 450 150
pause 0.2
xdotool key Escape
pause 0.2
xdotool mouseup 1
pause
save
check escape

# 3. Double-click on the spline at t = 0.5: B(0.5) = (8 + 1/50, 4) -> pixel (401, 300).
xdotool key Escape   # clear the selection
at 401 300
xdotool click --repeat 2 --delay 90 1
pause 0.6
save
check insert

kill $PID
wait $PID 2>/dev/null || true
trap - EXIT INT TERM
echo "PASS"
