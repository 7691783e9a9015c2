#!/bin/sh
# Installs every Debian 12 package splinelab needs to build, run, test and benchmark. Safe to run twice.
set -eu
PACKAGES="build-essential cmake ninja-build pkg-config git
  libglfw3-dev libglm-dev libimgui-dev libosmesa6-dev python3-glad
  nlohmann-json3-dev libpng-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcairo2-dev libagg-dev librsvg2-bin hyperfine
  clang libclang-rt-14-dev clang-format valgrind
  fonts-dejavu-core
  xvfb xdotool x11-apps x11-xserver-utils imagemagick
  desktop-file-utils shared-mime-info libglib2.0-bin"
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  # shellcheck disable=SC2086
  $SUDO apt-get install -y -qq $missing
fi
# Debian's libimgui-dev ships the OpenGL3 backend's source under /usr/share/doc, which minimal images drop.
if [ ! -f /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp ]; then
  tmp=$(mktemp -d)
  (cd "$tmp" && apt-get download libimgui-dev >/dev/null && dpkg-deb -x libimgui-dev_*.deb root)
  $SUDO mkdir -p /usr/share/doc/libimgui-dev/examples/backends
  $SUDO cp "$tmp"/root/usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp \
    /usr/share/doc/libimgui-dev/examples/backends/
  rm -rf "$tmp"
fi
