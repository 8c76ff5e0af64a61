#!/usr/bin/env bash
# Debian/Ubuntu packages the tests need beyond pip: EGL and Mesa for headless
# rendering (videos and stills), Xvfb and xdotool for the interactive
# viewer's test (a virtual screen and key events). Installs them with
# apt-get when missing (as root, or through sudo); does nothing when they
# are there.
set -euo pipefail
pkgs="libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 libglx-mesa0 xvfb xdotool"
if dpkg -s $pkgs >/dev/null 2>&1; then
  exit 0
fi
sudo=""
if [ "$(id -u)" != 0 ]; then
  sudo="sudo"
fi
$sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $pkgs
