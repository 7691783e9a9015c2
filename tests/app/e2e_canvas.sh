# Sourced by the window tests (*e2e_test.sh), first thing: what they share before the editor starts, and where its
# canvas is.
# e2e_require TOOL...: exits 77 (skipped) when there is no display or a TOOL is missing.
# e2e_work: WORK (the test's folder) made anew, with the editor's state folder WORK/state (XDG_STATE_HOME, so the
#   recovery copies and the recent files are never the user's) and its layout report (SPLINELAB_TEST_REPORT).
# e2e_gl_preload EXE: sets GL_PRELOAD for `env ${GL_PRELOAD:+"$GL_PRELOAD"} EXE ...` (see below; empty for a
#   normal build).
# splinelab-test writes its layout and its markers' places to $SPLINELAB_TEST_REPORT (editor_window.cpp's test seam);
# these read it. Needs WID (the window).
# canvas_rect: prints "X0 Y0 X1 Y1 WINDOW_W WINDOW_H", the canvas's corners and the window's size (window
#   coordinates, rounded), or nothing while there is no report.
# canvas_fit W H: resizes the window until its canvas is W x H; sets OX OY (the canvas's top-left corner in the
#   window) and WIN_W WIN_H (the window's size then). Fails the test after 10 s.
e2e_require() {
  if [ -z "${DISPLAY:-}" ]; then
    echo "SKIPPED: DISPLAY is not set; scripts/test.sh runs the tests under Xvfb (or run ctest under xvfb-run)"
    exit 77
  fi
  for _tool in "$@"; do
    command -v "$_tool" >/dev/null || { echo "SKIPPED: $_tool is missing (run scripts/setup-debian.sh)"; exit 77; }
  done
}
e2e_work() {
  rm -rf "$WORK"
  mkdir -p "$WORK/state"
  export XDG_STATE_HOME="$WORK/state" SPLINELAB_TEST_REPORT="$WORK/layout-report.json"
}
# Under AddressSanitizer: Mesa's swrast_dri.so is unloaded when GLFW terminates, and memory its globals held then
# looks leaked, in frames that can no longer be named (so tests/sanitizer/lsan.supp cannot match them). Keeping the
# driver loaded in the editor's process lets LeakSanitizer judge the editor's own memory at a clean quit.
e2e_gl_preload() {
  GL_PRELOAD=""
  _asan_runtime=$(ldd "$1" 2>/dev/null | awk '/libasan/ {print $3}')
  _gl_driver=$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -1)
  if [ -n "$_asan_runtime" ] && [ -n "$_gl_driver" ]; then GL_PRELOAD="LD_PRELOAD=$_asan_runtime $_gl_driver"; fi
}
canvas_rect() {
  python3 - "$SPLINELAB_TEST_REPORT" <<'PY' 2>/dev/null || true
import json, sys
r = json.load(open(sys.argv[1]))
c, w = r["canvas"], r["window"]
print(" ".join(str(int(round(v))) for v in c + w))
PY
}
canvas_fit() {
  _want_w=$1
  _want_h=$2
  _n=0
  while :; do
    _r=$(canvas_rect)
    if [ -n "$_r" ]; then
      # shellcheck disable=SC2086
      set -- $_r
      OX=$1 OY=$2 WIN_W=$5 WIN_H=$6
      _cw=$(($3 - $1))
      _ch=$(($4 - $2))
      [ "$_cw" = "$_want_w" ] && [ "$_ch" = "$_want_h" ] && return 0
      if [ $((_n % 5)) = 0 ]; then
        xdotool windowsize "$WID" $((WIN_W + _want_w - _cw)) $((WIN_H + _want_h - _ch))
      fi
    fi
    _n=$((_n + 1))
    [ $_n -lt 100 ] || { echo "FAIL: the canvas did not become ${_want_w}x${_want_h} (report: $_r)"; exit 1; }
    sleep 0.1
  done
}
