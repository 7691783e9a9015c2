#!/bin/sh
# The installed tree (issue 14): `cmake --install` into a temporary prefix, every file a desktop needs, the
# installed program run from outside the source and build trees (--version, a headless render of a bundled
# lecture document), and the .deb from cpack, extracted with dpkg-deb -x and run from there.
# Usage: install_test.sh BUILD_DIR WORK_DIR VERSION. Exit 77 (skipped) when a required tool is missing.
set -eu
BUILD=$(cd "$1" && pwd)
SOURCE=$(cd "$(dirname "$0")/../.." && pwd)
WORK=$2
VERSION=$3
for tool in desktop-file-validate python3; do
  command -v $tool >/dev/null || { echo "SKIPPED: $tool is missing (run scripts/setup-debian.sh)"; exit 77; }
done
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$WORK"
mkdir -p "$WORK/elsewhere"
WORK=$(cd "$WORK" && pwd)
P="$WORK/prefix"
cmake --install "$BUILD" --prefix "$P" >/dev/null

for f in bin/splinelab share/applications/splinelab.desktop share/mime/packages/splinelab.xml \
         share/icons/hicolor/scalable/apps/splinelab.svg share/man/man1/splinelab.1 \
         share/splinelab/tour.json share/splinelab/lecture/06-bezier.json share/splinelab/examples/curves-3d.json; do
  [ -s "$P/$f" ] || fail "$f is missing or empty"
done
[ -x "$P/bin/splinelab" ] || fail "bin/splinelab is not executable"

# The desktop entry is valid, opens the documents it is given, and names the MIME type the package defines.
report=$(desktop-file-validate "$P/share/applications/splinelab.desktop") || fail "desktop-file-validate: $report"
[ -z "$report" ] || fail "desktop-file-validate has hints: $report"
grep -qx 'Exec=splinelab %f' "$P/share/applications/splinelab.desktop" || fail "Exec does not pass the document (%f)"
grep -q '^MimeType=.*application/x-splinelab+json;' "$P/share/applications/splinelab.desktop" || fail "no MimeType"
grep -qx 'Icon=splinelab' "$P/share/applications/splinelab.desktop" || fail "Icon is not splinelab"

# Every PNG of the icon theme is a PNG as large as its folder says (the IHDR's width and height).
python3 - "$P/share/icons/hicolor" <<'PY' || fail "icon sizes"
import pathlib, struct, sys
root = pathlib.Path(sys.argv[1])
sizes = sorted(int(d.name.split("x")[0]) for d in root.iterdir() if d.name != "scalable")
assert sizes == [16, 22, 24, 32, 48, 64, 128, 256], sizes
for s in sizes:
    data = (root / f"{s}x{s}" / "apps" / "splinelab.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", s
    assert struct.unpack(">II", data[16:24]) == (s, s), (s, struct.unpack(">II", data[16:24]))
PY

# The MIME type: the file parses, and its magic (the "splinelab": key within 256 bytes) matches every
# bundled document, while a JSON file without the key is left to application/json.
python3 - "$P/share/mime/packages/splinelab.xml" "$P/share/splinelab" <<'PY' || fail "MIME type"
import pathlib, sys, xml.etree.ElementTree as ET
ns = {"m": "http://www.freedesktop.org/standards/shared-mime-info"}
t = ET.parse(sys.argv[1]).getroot().find("m:mime-type", ns)
assert t.get("type") == "application/x-splinelab+json"
assert t.find("m:sub-class-of", ns).get("type") == "application/json"
assert t.find("m:glob", ns).get("pattern") == "*.splinelab.json"
match = t.find("m:magic/m:match", ns)
assert match.get("type") == "string" and match.get("offset") == "0:256"
docs = sorted(pathlib.Path(sys.argv[2]).glob("*/*.json"))
assert len(docs) >= 10, docs
for d in docs:
    assert match.get("value").encode() in d.read_bytes()[:256 + len(match.get("value"))], d
PY
if command -v update-mime-database >/dev/null && command -v gio >/dev/null; then
  cp -r "$P/share/mime" "$WORK/mime"
  update-mime-database "$WORK/mime" 2>/dev/null
  cp "$P/share/splinelab/lecture/06-bezier.json" "$WORK/elsewhere/bezier.json"
  type=$(XDG_DATA_DIRS="$WORK:/usr/share" gio info -a standard::content-type "$WORK/elsewhere/bezier.json" | sed -n 's/.*content-type: //p')
  [ "$type" = application/x-splinelab+json ] || fail "a document is taken for $type"
fi

# The man page is the --help text: it names both commands and their options.
for word in export render tolerance theme; do
  grep -q "$word" "$P/share/man/man1/splinelab.1" || fail "the man page does not mention $word"
done

# The installed program, run from a folder outside the source and build trees.
run_installed() {  # ROOT_BIN_DIR SHARE_DIR LABEL
  (cd "$WORK/elsewhere" && "$1/splinelab" --version) >"$WORK/version.txt" || fail "$3: --version"
  [ "$(cat "$WORK/version.txt")" = "splinelab $VERSION" ] || fail "$3: --version says $(cat "$WORK/version.txt")"
  (cd "$WORK/elsewhere" && "$1/splinelab" render "$2/lecture/06-bezier.json" -o "$WORK/$3.png" --size 400x250 \
       --show curve,points,polygon,grid) || fail "$3: render"
  # The same drawing as the build tree's program makes of the same document (same inputs, same bytes).
  cmp -s "$WORK/$3.png" "$WORK/expected.png" || fail "$3: the render differs from the build tree's"
}
# It reads nothing from the source or build tree (shaders and bundled documents are embedded).
if command -v strace >/dev/null; then
  # LeakSanitizer cannot run under ptrace: in a sanitizer build, the traced run checks files, not leaks.
  (cd "$WORK/elsewhere" && ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" \
       strace -f -qq -e trace=open,openat -o "$WORK/files.txt" "$P/bin/splinelab" render \
       "$P/share/splinelab/lecture/06-bezier.json" -o "$WORK/strace.png" --size 64x40) || fail "render under strace"
  # Files opened for reading, that is; WORK itself may lie in the build tree (ctest runs the test there).
  ! grep -E "open(at)?\(.*\"($SOURCE|$BUILD)/" "$WORK/files.txt" | grep -v O_DIRECTORY | grep -v "\"$WORK/" ||
    fail "the installed program opens files of the source or build tree"
fi
"$BUILD/splinelab" render "$P/share/splinelab/lecture/06-bezier.json" -o "$WORK/expected.png" --size 400x250 \
    --show curve,points,polygon,grid
run_installed "$P/bin" "$P/share/splinelab" prefix

# The Debian package: built by cpack, dependencies from dpkg-shlibdeps plus the two dlopen'ed libraries,
# extracted into a temporary root (not installed: the machine stays as it was) and run from there.
if command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null && command -v cpack >/dev/null; then
  (cd "$BUILD" && cpack -G DEB -B "$WORK/deb" >"$WORK/cpack.log" 2>&1) || { cat "$WORK/cpack.log"; fail "cpack -G DEB"; }
  deb=$(ls "$WORK"/deb/splinelab_*.deb)
  depends=$(dpkg-deb -f "$deb" Depends)
  for lib in libosmesa6 libglfw3 fonts-dejavu-core libc6 libstdc++6 libpng16-16; do
    echo "$depends" | grep -q "$lib" || fail "the package does not depend on $lib: $depends"
  done
  [ "$(dpkg-deb -f "$deb" Section)" = graphics ] || fail "Section is not graphics"
  dpkg-deb -x "$deb" "$WORK/root"
  for f in usr/bin/splinelab usr/share/applications/splinelab.desktop usr/share/mime/packages/splinelab.xml \
           usr/share/man/man1/splinelab.1 usr/share/icons/hicolor/48x48/apps/splinelab.png; do
    [ -s "$WORK/root/$f" ] || fail "the package has no $f"
  done
  run_installed "$WORK/root/usr/bin" "$WORK/root/usr/share/splinelab" deb
fi
echo "install test passed"
