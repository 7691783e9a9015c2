#!/bin/sh
# End-to-end test of the tour's recovery copies (issue 11: "each stop has its own recovery copy"), in a real
# window under Xvfb driven by xdotool: open the bundled tour, drag a point on stops 1, 2 and 3 (PageDown between
# them), wait past the throttle, kill the editor with SIGKILL, and check that three separate copies are left,
# one per stop, each holding that stop's edit. Start the tour again, press Enter in the "Recover unsaved
# changes" dialog, and check from the layout report that each stop shows its own moved point again.
# HOME and XDG_STATE_HOME point into WORK_DIR, so the user's own state is never touched.
# Usage: tour_recovery_e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool python3
e2e_gl_preload "$EXE"
e2e_work
mkdir -p "$WORK/home"
export HOME="$WORK/home"
RECOVERY="$WORK/state/splinelab/recovery"

PID=""
cleanup() { if [ -n "$PID" ]; then kill -9 "$PID" 2>/dev/null || true; fi; }
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; echo "--- editor log"; cat "$WORK/editor.log" 2>/dev/null || true; exit 1; }
pause() { sleep "${1:-0.4}"; }
at() { xdotool mousemove --window "$WID" "$1" "$2"; pause 0.25; }  # window pixels

# report KEY...: waits until the layout report is steady (unchanged for 0.5 s) and shows tour stop STOP (and
# dialog DIALOG when given), then prints what is asked: "marker" prints point 0's window pixel and world
# coordinates, "world" its world coordinates only.
report() {
  python3 - "$SPLINELAB_TEST_REPORT" "$@" <<'PY' || fail "the layout report: $*"
import json, sys, time
path, stop, what = sys.argv[1], int(sys.argv[2]), sys.argv[3]
dialog = int(sys.argv[4]) if len(sys.argv) > 4 else None
last, since, deadline = None, time.time(), time.time() + 15
while True:
    try:
        text = open(path).read()
    except OSError:
        text = None
    if text != last:
        last, since = text, time.time()
    elif text and time.time() - since > 0.5:
        r = json.loads(text)
        if r["tourStop"] == stop and (dialog is None or r["dialog"] == dialog):
            break
    if time.time() > deadline:
        sys.exit("no steady report of stop %d (dialog %s); last: %s" % (stop, dialog, (last or "")[:300]))
    time.sleep(0.1)
m = next(m for m in r["markers"] if m[1] == "point" and m[2] == 0)
print("%d %d %.17g %.17g" % (round(m[3]), round(m[4]), m[5], m[6]) if what == "marker" else "%.17g %.17g" % (m[5], m[6]))
PY
}

start() {  # the editor on the bundled tour; sets PID and WID
  rm -f "$SPLINELAB_TEST_REPORT"
  env ${GL_PRELOAD:+"$GL_PRELOAD"} "$EXE" --window 900x600 >>"$WORK/editor.log" 2>&1 &
  PID=$!
  WID=$(xdotool search --sync --name ' - splinelab$' | head -1)
  pause 1
  at 300 300  # the pointer in the window: without a window manager, keys go to the window under it
}
crash() {
  kill -9 "$PID"
  wait "$PID" 2>/dev/null || true
  PID=""
  i=0
  while xdotool search --name ' - splinelab$' >/dev/null 2>&1; do
    i=$((i + 1)); [ $i -lt 50 ] || fail "the killed editor's window stays"; pause 0.1
  done
}
drag() {  # drag X Y DY: press on (X, Y), move up by DY window pixels in steps, release
  at "$1" "$2"
  xdotool mousedown 1
  pause 0.2
  at "$1" $(($2 - $3 / 3))
  at "$1" $(($2 - $3 * 2 / 3))
  at "$1" $(($2 - $3))
  pause 0.2
  xdotool mouseup 1
  pause
}

# 1. Edit stops 1, 2 and 3; each waits past the throttle (1 s).
start
: > "$WORK/moved"
for stop in 0 1 2; do
  [ "$stop" = 0 ] || { xdotool key Next; pause; }
  set -- $(report "$stop" marker)
  before="$3 $4"
  drag "$1" "$2" 30
  after=$(report "$stop" world)
  [ "$after" != "$before" ] || fail "the drag on stop $((stop + 1)) did not move point 0 ($before)"
  echo "$stop $after" >> "$WORK/moved"
  pause 1.6
done
crash

# Three copies, one per stop, each with its stop's moved point.
python3 - "$RECOVERY" "$WORK/moved" <<'PY' || fail "the recovery copies"
import json, os, sys
folder, moved = sys.argv[1], [l.split() for l in open(sys.argv[2])]
copies = {}
for name in os.listdir(folder):
    if not name.endswith(".json"):
        continue  # a killed editor's .lock files stay (empty; the kernel released their locks)
    header, doc = open(os.path.join(folder, name)).read().split("\n", 1)
    key = json.loads(header)["document"]
    assert key.startswith("tour:"), key
    copies[key] = json.loads(doc)
assert len(copies) == 3, sorted(copies)
for stop, x, y in moved:
    hit = [k for k, d in copies.items() for c in d["curves"][:1] if abs(c["points"][0][0] - float(x)) < 1e-9 and abs(c["points"][0][1] - float(y)) < 1e-9]
    assert len(hit) == 1, ("stop", stop, "moved to", x, y, "found in", hit)
print("ok: three copies", sorted(copies))
PY

# 2. Start again: one question for the three stops; Enter recovers each into its own stop.
start
report 0 world 5 >/dev/null  # the Recover dialog (EditorDialog::Recover) is up
xdotool key Return
pause 0.6
for stop in 0 1 2; do
  [ "$stop" = 0 ] || { xdotool key Next; pause; }
  got=$(report "$stop" world)
  want=$(awk -v s="$stop" '$1 == s {print $2, $3}' "$WORK/moved")
  [ "$got" = "$want" ] || fail "stop $((stop + 1)) shows point 0 at $got after recovering, not $want"
done
case "$(xdotool getwindowname "$WID")" in *'*'*) ;; *) fail "the recovered stop is not marked unsaved";; esac
pause 1.6
[ "$(ls "$RECOVERY" | grep -c '\.json$')" = 3 ] || fail "the recovered stops should keep their copies until saved: $(ls "$RECOVERY")"
crash
echo "ok: tour recovery"
