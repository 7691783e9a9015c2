#!/bin/sh
# Fails, naming each file, when a C++ source in src/, tests/ or bench/ differs from what clang-format (Debian 12's
# clang-format 14, with the repository's .clang-format) makes of it. Changes nothing. With --fix, formats them.
set -eu
cd "$(dirname "$0")/.."
FORMAT=${CLANG_FORMAT:-clang-format}
if ! command -v "$FORMAT" >/dev/null 2>&1; then
  echo "check-format: $FORMAT not found (Debian 12: apt-get install clang-format)" >&2
  exit 2
fi

# The tracked sources (a tree without git: every source under the three folders).
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  files=$(git ls-files 'src/*.cpp' 'src/*.hpp' 'src/*.h' 'src/*.c' 'tests/*.cpp' 'tests/*.hpp' 'tests/*.h' \
    'bench/*.cpp' 'bench/*.hpp' 'bench/*.h' 'bench/*.c')
else
  files=$(find src tests bench -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.c' \) | sort)
fi

if [ "${1:-}" = --fix ]; then
  echo "$files" | xargs "$FORMAT" -i --style=file
  exit 0
fi

tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT INT TERM
drifted=0
lines=0
for f in $files; do
  "$FORMAT" --style=file "$f" >"$tmp"
  if ! cmp -s "$tmp" "$f"; then
    n=$(diff "$f" "$tmp" | grep -c '^[<>]' || true)
    echo "$f: $n line(s) of diff from .clang-format"
    drifted=$((drifted + 1))
    lines=$((lines + n))
  fi
done
if [ "$drifted" -gt 0 ]; then
  echo "check-format: $drifted file(s), $lines line(s) of diff from .clang-format; sh scripts/check-format.sh --fix formats them" >&2
  exit 1
fi
echo "check-format: every source follows .clang-format"
