#!/bin/sh
# End-to-end test of the editor's layout (issue 11: nothing covers the canvas), under Xvfb: every stop of the
# lecture tour and every document in assets/examples, in a 900x600 and a 1600x1000 window. For each, from
# splinelab-test's layout report (SPLINELAB_TEST_REPORT, e2e_canvas.sh): the menu bar, sidebar, status bar and
# canvas tile the window; every point marker (knots, control points, gradient handles) lies inside the canvas,
# so under no panel; and where the document has a view, each marker is where render's rule puts it in the
# canvas (the view box fitted with its aspect kept, centred), computed here from the document itself. A
# screenshot of each window is kept in WORK_DIR to look at. Then the same at content scale 2 (Xft.dpi 192, set
# with xrdb): the window, the bars and the sidebar twice their scale-1 sizes.
# Usage: layout_e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
HERE=$(cd "$(dirname "$0")" && pwd)
ASSETS="$HERE/../../assets"
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool import python3
e2e_work
export HOME="$WORK"
PID=""
KEEPER=""
cleanup() {
  if [ -n "$PID" ]; then kill "$PID" 2>/dev/null || true; fi
  if [ -n "$KEEPER" ]; then xrdb -remove 2>/dev/null || true; kill "$KEEPER" 2>/dev/null || true; fi
}
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; exit 1; }

# check NAME DOC [STOP]: waits for a report of tour stop STOP (or of any state) that stays the same for 0.5 s,
# then checks it against DOC.
check() {
  python3 - "$SPLINELAB_TEST_REPORT" "$2" "${3:--2}" "$1" <<'PY' || fail "$1"
import json, sys, time
report_path, doc_path, stop, name = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
last, since, deadline = None, time.time(), time.time() + 15
while True:
    try:
        text = open(report_path).read()
        r = json.loads(text)
    except (OSError, ValueError):
        text, r = None, None
    if text != last:
        last, since = text, time.time()
    elif r is not None and (stop == -2 or r["tourStop"] == stop) and time.time() - since > 0.5:
        break
    if time.time() > deadline:
        sys.exit("no settled report of %s (last: %s)" % (name, last))
    time.sleep(0.1)
W, H = r["window"]
cx0, cy0, cx1, cy1 = r["canvas"]
menu, side, status = r["menu"], r["sidebar"], r["status"]
# The layout tiles the window: the menu bar on top, the status bar at the bottom, the sidebar at the right.
assert menu == [0, 0, W, cy0], ("menu bar", menu, r["canvas"])
assert status == [0, cy1, W, H], ("status bar", status)
assert side == [cx1, cy0, W, cy1], ("sidebar", side)
assert cx0 == 0 and cx1 - cx0 >= 0.5 * W and cy1 - cy0 >= 0.8 * H, ("the canvas is most of the window", r["canvas"])
markers = r["markers"]
assert markers, "no markers reported"
radius = 4  # a marker's centre this far inside the canvas: the whole disc or square shows
bad = [m for m in markers if not (cx0 + radius <= m[3] <= cx1 - radius and cy0 + radius <= m[4] <= cy1 - radius)]
assert not bad, ("markers off the canvas", bad, r["canvas"])
doc = json.load(open(doc_path))
for curve, what, i, px, py, wx, wy in markers:  # the points are the document's
    if what == "point":
        assert [wx, wy] == doc["curves"][curve]["points"][i][:2], ("a point that is not the document's", curve, i)
fx0, fy0, fx1, fy1 = r["fit"]
if "view" in doc:
    # The box fitted is the document's view, as render fits it, unless a marker lies outside that view: then it
    # is grown to hold every marker.
    (x0, y0), (x1, y1) = doc["view"]["min"], doc["view"]["max"]
    inside = lambda x, y, a0, b0, a1, b1: a0 <= x <= a1 and b0 <= y <= b1
    if all(inside(m[5], m[6], x0, y0, x1, y1) for m in markers):
        assert [fx0, fy0, fx1, fy1] == [x0, y0, x1, y1], ("not the document's view", r["fit"], doc["view"])
    else:
        assert fx0 <= x0 and fy0 <= y0 and fx1 >= x1 and fy1 >= y1, ("the fitted box loses part of the view", r["fit"])
        assert all(inside(m[5], m[6], fx0, fy0, fx1, fy1) for m in markers), ("the fitted box misses a marker", r["fit"])
        print("  (the view grown to %s for markers outside %s)" % (r["fit"], doc["view"]))
# render's rule in the canvas, computed here: the box fitted with its aspect kept, centred.
cw, ch = cx1 - cx0, cy1 - cy0
s = min(cw / (fx1 - fx0), ch / (fy1 - fy0))
mx, my = (fx0 + fx1) / 2, (fy0 + fy1) / 2
for curve, what, i, px, py, wx, wy in markers:
    ex, ey = cx0 + cw / 2 + (wx - mx) * s, cy0 + ch / 2 - (wy - my) * s
    assert abs(ex - px) < 1e-6 and abs(ey - py) < 1e-6, ("marker not where render's rule puts it", curve, what, i, (px, py), (ex, ey))
print("ok: %s: %d markers inside the canvas %s of a %gx%g window" % (name, len(markers), r["canvas"], W, H))
PY
}

start() {  # start WxH [DOC]
  rm -f "$SPLINELAB_TEST_REPORT"
  size=$1
  shift
  "$EXE" "$@" --window "$size" >>"$WORK/editor.log" 2>&1 &
  PID=$!
  WID=$(xdotool search --sync --onlyvisible --name 'splinelab' | head -1)
  sleep 0.5
  xdotool mousemove --window "$WID" 5 5  # over the menu bar: no hover on the canvas; keys go to the window
}
stop() { kill "$PID"; wait "$PID" 2>/dev/null || true; PID=""; }

for size in 900x600 1600x1000; do
  # The tour: each stop in turn (PageDown).
  start "$size"
  n=$(python3 -c "import json, sys; print(len(json.load(open(sys.argv[1]))['stops']))" "$ASSETS/tour.json")
  i=0
  while [ $i -lt "$n" ]; do
    doc=$(python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['stops'][int(sys.argv[2])]['document'])" "$ASSETS/tour.json" $i)
    check "$size tour stop $((i + 1)) ($doc)" "$ASSETS/$doc" $i
    import -window "$WID" "$WORK/$size-stop-$((i + 1)).png"
    xdotool key Next
    i=$((i + 1))
  done
  stop
  for doc in "$ASSETS"/examples/*.json; do
    start "$size" "$doc"
    check "$size $(basename "$doc")" "$doc"
    import -window "$WID" "$WORK/$size-$(basename "$doc" .json).png"
    stop
  done
done
# A HiDPI monitor on X11: Xft.dpi 192 makes GLFW's content scale 2. GLFW then opens the window twice the size
# asked for (GLFW_SCALE_TO_MONITOR), in screen coordinates that are still pixels, and the UI is twice scale 1's:
# the menu and status bars (the font and Dear ImGui's padding) and the sidebar (2 x 340, which a 1560 px window
# has room for: 1560 - 0.55 x 1560 = 702).
if command -v xrdb >/dev/null; then
  doc="$ASSETS/examples/every-kind-2d.json"
  start 780x480 "$doc"
  check "780x480 at scale 1" "$doc"
  cp "$SPLINELAB_TEST_REPORT" "$WORK/scale-1.json"
  stop
  xdotool sleep 600 &  # a client that stays connected: Xvfb forgets the resources when its last client leaves
  KEEPER=$!
  sleep 0.3
  echo "Xft.dpi: 192" | xrdb -nocpp -merge
  start 780x480 "$doc"
  check "780x480 at scale 2" "$doc"
  import -window "$WID" "$WORK/scale-2.png"
  stop
  xrdb -remove
  kill "$KEEPER"
  KEEPER=""
  python3 - "$WORK/scale-1.json" "$SPLINELAB_TEST_REPORT" <<'PY' || fail "the UI at content scale 2"
import json, sys
one, two = (json.load(open(p)) for p in sys.argv[1:3])
height = lambda r, k: r[k][3] - r[k][1]
width = lambda r, k: r[k][2] - r[k][0]
assert one["uiScale"] == 1 and two["uiScale"] == 2, ("the UI's scale", one["uiScale"], two["uiScale"])
assert one["window"] == [780, 480] and two["window"] == [1560, 960], ("the window", one["window"], two["window"])
assert two["scale"] == [1, 1], ("X11: one framebuffer pixel per screen coordinate", two["scale"])
assert width(one, "sidebar") == 340 and width(two, "sidebar") == 680, ("the sidebar", one["sidebar"], two["sidebar"])
for bar in ("menu", "status"):
    assert height(two, bar) == 2 * height(one, bar), (bar, one[bar], two[bar])
print("ok: at content scale 2 the window is %s, the sidebar %g wide, the menu bar %g high (scale 1: %s, %g, %g)"
      % (two["window"], width(two, "sidebar"), height(two, "menu"), one["window"], width(one, "sidebar"), height(one, "menu")))
PY
else
  echo "  (no xrdb: the content-scale-2 check is skipped; Debian: x11-xserver-utils)"
fi
trap - EXIT INT TERM
echo "PASS"
