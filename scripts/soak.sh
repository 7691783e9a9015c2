#!/bin/sh
# The soak (issue 24): the editor under Xvfb on documents of every kind and on the tour, fed random input with
# xdotool for MINUTES (default 10), with a SIGKILL and a restart every few minutes whose recovery copy must be
# offered and restored exactly (tests/app/soak.py drives it). Passes when the editor never dies, the sanitizers
# report nothing, every saved document loads, and each recovered document is its last recovery write.
# Usage: scripts/soak.sh [MINUTES]
#   SPLINELAB_SOAK_EXE  the editor to run (default: splinelab-test of build-asan, the sanitizer build, if it is
#                       built, else of build)
#   SPLINELAB_EXE       the splinelab that checks saved documents (default: beside it)
#   SPLINELAB_SOAK_SEED the random input's seed (default: from the clock; printed)
#   SPLINELAB_SOAK_WORK the work folder (default: a new one under /tmp)
# Without DISPLAY it runs itself under xvfb-run.
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
MINUTES=${1:-10}
if [ -z "${DISPLAY:-}" ]; then
  command -v xvfb-run >/dev/null || { echo "SKIPPED: no DISPLAY and no xvfb-run"; exit 77; }
  exec xvfb-run -a -s "-screen 0 1600x1000x24 -nolisten tcp" sh "$0" "$@"
fi
if [ -z "${SPLINELAB_SOAK_EXE:-}" ]; then
  for b in build-asan build; do
    if [ -x "$ROOT/$b/src/app/splinelab-test" ]; then SPLINELAB_SOAK_EXE=$ROOT/$b/src/app/splinelab-test; break; fi
  done
fi
[ -n "${SPLINELAB_SOAK_EXE:-}" ] && [ -x "$SPLINELAB_SOAK_EXE" ] || { echo "FAIL: no splinelab-test built (set SPLINELAB_SOAK_EXE)"; exit 1; }
EXE=$SPLINELAB_SOAK_EXE
CHECKER=${SPLINELAB_EXE:-$(dirname "$(dirname "$(dirname "$EXE")")")/splinelab}
[ -x "$CHECKER" ] || { echo "FAIL: no splinelab at $CHECKER (set SPLINELAB_EXE)"; exit 1; }
WORK=${SPLINELAB_SOAK_WORK:-$(mktemp -d /tmp/splinelab-soak.XXXXXX)}
SEED=${SPLINELAB_SOAK_SEED:-$(date +%s)}
. "$ROOT/tests/app/e2e_canvas.sh"
e2e_require xdotool python3
e2e_gl_preload "$EXE"
e2e_work
mkdir -p "$WORK/home"
export HOME="$WORK/home" GL_PRELOAD SPLINELAB_FILE_CHOOSER=builtin
# The sanitizers stop the editor at their first report (so the soak sees it die) and leave it in the log.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$ROOT/tests/sanitizer/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
echo "soak: $EXE for $MINUTES minutes, seed $SEED (again: SPLINELAB_SOAK_SEED=$SEED), work $WORK"
python3 "$ROOT/tests/app/soak.py" "$EXE" "$CHECKER" "$WORK" "$(python3 -c "print(float($MINUTES) * 60)")" "$SEED"
