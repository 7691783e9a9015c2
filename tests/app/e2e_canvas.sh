# Sourced by the window tests: where the editor's canvas is. splinelab-test writes its layout and its markers'
# places to $SPLINELAB_TEST_REPORT (editor_window.cpp's test seam); these read it. Needs WID (the window).
# canvas_rect: prints "X0 Y0 X1 Y1 WINDOW_W WINDOW_H", the canvas's corners and the window's size (window
#   coordinates, rounded), or nothing while there is no report.
# canvas_fit W H: resizes the window until its canvas is W x H; sets OX OY (the canvas's top-left corner in the
#   window) and WIN_W WIN_H (the window's size then). Fails the test after 10 s.
# canvas_wait: waits until the report changes (after an event the editor has drawn a frame).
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
