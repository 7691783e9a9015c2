#!/bin/sh
# End-to-end test of the recovery copy (issue 6: no lost work), in a real window under Xvfb driven by xdotool:
# drag a knot, wait past the throttle, kill the editor with SIGKILL, start it again, take the copy back (once
# by pressing Enter in the "Recover unsaved changes" dialog, once with --recover), save with Ctrl+S, and check
# that the saved document holds the edits and the recovery copy is gone. HOME and XDG_STATE_HOME point into
# WORK_DIR, so the user's own state is never touched.
# Usage: recovery_e2e_test.sh SPLINELAB_TEST_EXECUTABLE WORK_DIR. Exit 77 (skipped) when there is no display.
set -eu
EXE=$1
WORK=$2
. "$(dirname "$0")/e2e_canvas.sh"
e2e_require xdotool python3 cmp
e2e_gl_preload "$EXE"
e2e_work
mkdir -p "$WORK/home"
export HOME="$WORK/home"
RECOVERY="$WORK/state/splinelab/recovery"
export LOG="$WORK/editor.log" PIDFILE="$WORK/zombie.pid"
DOC="$WORK/recovery-doc.json"
# The view [0, 16] x [0, 10] in an 800 x 500 canvas: world (x, y) is at canvas pixel (50 x, 50 (10 - y)).
cat > "$DOC" <<'JSON'
{"splinelab": 1, "view": {"min": [0, 0], "max": [16, 10]},
 "curves": [{"name": "knots", "kind": "hermite", "points": [[3, 2], [8, 8], [13, 2]]}]}
JSON
cp "$DOC" "$WORK/original.json"

PID=""
cleanup() { if [ -n "$PID" ]; then kill -9 "$PID" 2>/dev/null || true; fi; }
trap cleanup EXIT INT TERM
fail() { echo "FAIL: $*"; echo "--- editor log"; cat "$WORK/editor.log" 2>/dev/null || true; exit 1; }
pause() { sleep "${1:-0.4}"; }
at() { xdotool mousemove --window "$WID" $(($1 + OX)) $(($2 + OY)); pause 0.25; }  # canvas pixels
title() { xdotool getwindowname "$WID"; }

start() {  # start [--recover]: the editor on DOC; sets PID and WID
  rm -f "$SPLINELAB_TEST_REPORT"  # a new window, a new layout
  env ${GL_PRELOAD:+"$GL_PRELOAD"} "$EXE" "$DOC" --window 800x500 "$@" >>"$WORK/editor.log" 2>&1 &
  PID=$!
  WID=$(xdotool search --sync --name 'recovery-doc.json' | head -1)
  pause 1
  OX=0 OY=0
  at 400 250  # the pointer in the window: without a window manager, keys go to the window under it
}
hideSidebar() {  # Tab, and the window sized so that the canvas is 800 x 500 (OX, OY: its corner)
  xdotool key Tab
  pause
  canvas_fit 800 500
}
crash() {  # SIGKILL: no clean-up code runs, exactly like a crash
  kill -9 "$PID"
  wait "$PID" 2>/dev/null || true
  PID=""
  i=0
  while xdotool search --name 'recovery-doc.json' >/dev/null 2>&1; do
    i=$((i + 1)); [ $i -lt 50 ] || fail "the killed editor's window stays"; pause 0.1
  done
}
drag() {  # drag FROM_X FROM_Y TO_X TO_Y in window pixels, in small steps
  at "$1" "$2"
  xdotool mousedown 1
  pause 0.2
  at $(( ($1 * 2 + $3) / 3 )) $(( ($2 * 2 + $4) / 3 ))
  at $(( ($1 + $3 * 2) / 3 )) $(( ($2 + $4 * 2) / 3 ))
  at "$3" "$4"
  pause 0.2
  xdotool mouseup 1
  pause
}
copies() { ls "$RECOVERY" 2>/dev/null | grep -c '\.json$' || true; }  # the copies, not their .lock files
check() {  # check X1 Y1 X2 Y2: the saved knots 1 and 2
  python3 - "$DOC" "$@" <<'PY' || fail "the saved document"
import json, sys
doc = json.load(open(sys.argv[1]))
p = doc["curves"][0]["points"]
want = [[3, 2], [float(sys.argv[2]), float(sys.argv[3])], [float(sys.argv[4]), float(sys.argv[5])]]
assert all(abs(a - b) < 1e-9 for P, Q in zip(p, want) for a, b in zip(P, Q)), (p, want)
print("ok: saved", p)
PY
}

# 1. Edit, wait past the throttle (1 s), crash.
start
hideSidebar  # the canvas is the window's width
drag 400 100 420 110  # knot (8, 8) -> (8.4, 7.8)
case "$(title)" in *'*'*) ;; *) fail "the drag did not make the document dirty: $(title)";; esac
pause 1.6
[ "$(copies)" = 1 ] || fail "expected one recovery copy in $RECOVERY, found $(copies)"
cmp -s "$DOC" "$WORK/original.json" || fail "the document was written before the user saved"
crash
cmp -s "$DOC" "$WORK/original.json" || fail "the crash changed the document"
[ "$(copies)" = 1 ] || fail "the recovery copy did not survive the crash"

# 2. Start again: the dialog asks; Enter recovers. The document is dirty, its file untouched until Ctrl+S.
start
case "$(title)" in *'*'*) fail "recovered before the user answered: $(title)";; esac
xdotool key Return
pause 0.6
case "$(title)" in *'*'*) ;; *) fail "Enter in the recovery dialog did not recover: $(title)";; esac
cmp -s "$DOC" "$WORK/original.json" || fail "recovering wrote the document"
xdotool key ctrl+s
pause 0.8
check 8.4 7.8 13 2
case "$(title)" in *'*'*) fail "still dirty after saving: $(title)";; esac
[ "$(copies)" = 0 ] || fail "the recovery copy stays after saving"

# 3. Again, taking the copy back with --recover.
hideSidebar
drag 650 400 620 380  # knot (13, 2) -> (12.4, 2.4)
pause 1.6
[ "$(copies)" = 1 ] || fail "no recovery copy of the second edit"
crash
start --recover
case "$(title)" in *'*'*) ;; *) fail "--recover did not recover: $(title)";; esac
xdotool key ctrl+s
pause 0.8
check 8.4 7.8 12.4 2.4
[ "$(copies)" = 0 ] || fail "the recovery copy stays after saving"

# 4. A damaged copy is ignored with a message, and the editor starts normally on the file.
kill "$PID"; wait "$PID" 2>/dev/null || true; PID=""
mkdir -p "$RECOVERY"
name=$(python3 - "$DOC" <<'PY'
import os, sys
h = 14695981039346656037
for b in os.path.normpath(os.path.abspath(sys.argv[1])).encode():
    h = ((h ^ b) * 1099511628211) % 2**64
print("%016x.json" % h)
PY
)
printf '{"splinelab-recovery": 1, "docu' > "$RECOVERY/$name"
start
kill -0 "$PID" || fail "the editor died on a damaged recovery copy"
case "$(title)" in *'*'*) fail "a damaged copy was applied: $(title)";; esac
[ -f "$RECOVERY/$name" ] || fail "the damaged copy was deleted (it may be the user's only copy)"
# A clean quit (the window manager's close): status 0, and the damaged copy is still left alone.
python3 "$(dirname "$0")/x11_close_window.py" "$WID" || fail "cannot send the close request"
i=0
while kill -0 "$PID" 2>/dev/null; do i=$((i + 1)); [ $i -lt 100 ] || fail "the editor did not quit on close"; pause 0.1; done
status=0; wait "$PID" || status=$?
PID=""
[ $status = 0 ] || fail "the editor exited with status $status on a clean quit"
[ -f "$RECOVERY/$name" ] || fail "a clean quit deleted the damaged copy"
rm -f "$RECOVERY/$name"

# 5. SIGKILL and a restart at once, while the killed editor is still a zombie (its parent has not reaped it): the
# copy is offered (a pid check took the zombie for a running editor, offered nothing, and the first edit of the
# new editor wrote over the copy for good).
rm -f "$SPLINELAB_TEST_REPORT"
sh -c '"$@" >>"$LOG" 2>&1 & echo $! >"$PIDFILE"; exec sleep 600' sh env ${GL_PRELOAD:+"$GL_PRELOAD"} "$EXE" "$DOC" \
  --window 800x500 &
PARENT=$!
cleanup() { if [ -n "$PID" ]; then kill -9 "$PID" 2>/dev/null || true; fi; kill "$PARENT" 2>/dev/null || true; }
i=0
while [ ! -s "$WORK/zombie.pid" ]; do i=$((i + 1)); [ $i -lt 50 ] || fail "no pid"; pause 0.1; done
ZOMBIE=$(cat "$WORK/zombie.pid")
WID=$(xdotool search --sync --name 'recovery-doc.json' | head -1)
pause 1
OX=0 OY=0
at 400 250
hideSidebar
drag 420 110 400 100  # knot (8.4, 7.8) -> (8, 8)
pause 1.6
[ "$(copies)" = 1 ] || fail "no recovery copy before the kill"
kill -9 "$ZOMBIE"
i=0
until [ "$(sed 's/.*) //' "/proc/$ZOMBIE/stat" 2>/dev/null | cut -c1)" = Z ]; do
  i=$((i + 1)); [ $i -lt 100 ] || fail "the killed editor is not a zombie"; sleep 0.01
done
start
[ "$(sed 's/.*) //' "/proc/$ZOMBIE/stat" 2>/dev/null | cut -c1)" = Z ] || fail "the zombie was reaped: the test proves nothing"
case "$(title)" in *'*'*) fail "recovered before the user answered: $(title)";; esac
xdotool key Return
pause 0.6
case "$(title)" in *'*'*) ;; *) fail "no recovery was offered after a SIGKILL and an immediate restart: $(title)";; esac
xdotool key ctrl+s
pause 0.8
check 8 8 12.4 2.4
echo "ok: the copy of an editor killed a moment ago (still a zombie) is offered and restored"
kill "$PARENT" 2>/dev/null || true
grep -E "AddressSanitizer|runtime error|LeakSanitizer" "$WORK/editor.log" && fail "sanitizer report"

trap - EXIT INT TERM
kill "$PID" 2>/dev/null || true
echo "PASS"
