#!/bin/sh
# Regenerates the golden images (tests/golden/*.png) from tests/render/figures.txt, and copies the tour's figures
# (lecture-*, beyond-*) to docs/figures/. Review the result with `git diff --stat` and an image viewer before committing.
# Usage: scripts/update-goldens.sh [build-folder]   (default: build)
set -eu
cd "$(dirname "$0")/.."
build=${1:-build}
cmake -S . -B "$build" >/dev/null
cmake --build "$build" -j2 --target splinelab render_tests
SPLINELAB_UPDATE_GOLDENS=1 "$build/tests/render/render_tests" --gtest_filter='Figures/Golden.*' --gtest_brief=1
mkdir -p docs/figures
for f in tests/golden/lecture-*.png tests/golden/beyond-*.png; do
  cp "$f" "docs/figures/$(basename "$f" | sed 's/^lecture-//; s/^beyond-//')"
done
echo "goldens in tests/golden/, figures in docs/figures/"
