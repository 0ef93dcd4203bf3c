#!/bin/sh
# System libraries FoldNet needs beyond pip: headless OpenGL for the renderer (EGL + Mesa's llvmpipe, which the
# NVIDIA driver replaces when present) and libusb, without which `import open3d` fails (the mesh checks).
# --test adds what only the tests need: Debian's chromium and chromium-driver, for the browser test of the UI.
# Called by the README's setup commands; safe to run again.
set -e
PACKAGES="libegl1 libgl1-mesa-dri libusb-1.0-0"
for arg in "$@"; do
    case "$arg" in
        --test) PACKAGES="$PACKAGES chromium chromium-driver" ;;
        *) echo "usage: $0 [--test]" >&2; exit 2 ;;
    esac
done
missing=""
for p in $PACKAGES; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if ! command -v apt-get >/dev/null 2>&1; then
    echo "install-system-packages: no apt-get here; install these yourself (Debian names):$missing" >&2
    exit 0
fi
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "installing system packages:$missing"
$SUDO apt-get update -q >/dev/null
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q $missing >/dev/null
