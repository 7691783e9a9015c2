#!/bin/sh
# Makes the README's screenshot of the editor: the lecture tour at its de Casteljau stop in a 1400x900 window,
# under a private Xvfb, captured with ImageMagick's import. Usage: scripts/screenshot.sh [build-folder] [out.png]
set -eu
cd "$(dirname "$0")/.."
BUILD=${1:-build}
OUT=${2:-docs/figures/editor.png}
for tool in Xvfb xdotool import; do
  command -v $tool >/dev/null || { echo "screenshot.sh: $tool is missing (run scripts/setup-debian.sh)" >&2; exit 2; }
done
for n in 89 88 87 86 85; do
  if [ ! -e "/tmp/.X11-unix/X$n" ] && [ ! -e "/tmp/.X$n-lock" ]; then break; fi
done
Xvfb ":$n" -screen 0 1400x900x24 -nolisten tcp >/dev/null 2>&1 &
XVFB=$!
STATE=$(mktemp -d)
cleanup() { kill "$EDITOR" 2>/dev/null || true; kill "$XVFB" 2>/dev/null || true; rm -rf "$STATE"; }
EDITOR=""
trap cleanup EXIT INT TERM
export DISPLAY=":$n"
i=0
while [ $i -lt 50 ] && [ ! -e "/tmp/.X11-unix/X$n" ]; do sleep 0.1; i=$((i + 1)); done
# A private state folder: no recent files or recovery copies of the user's leak into the picture.
XDG_STATE_HOME="$STATE" "$BUILD/splinelab" --window 1400x900 >/dev/null 2>&1 &
EDITOR=$!
WID=$(xdotool search --sync --onlyvisible --name 'splinelab' | head -1)
sleep 1.5
# Stop 7 of the tour: de Casteljau's construction.
for _ in 1 2 3 4 5 6; do xdotool key --window "$WID" Next; sleep 0.3; done
xdotool mousemove --window "$WID" 1390 890
sleep 1.5
import -window "$WID" "$OUT"
echo "wrote $OUT"
