#!/usr/bin/env bash
# Installs the Debian 12 packages Exosuit Workbench needs to build, test and run.
# Idempotent: when every package is already installed it only checks and returns (< 1 s).
set -euo pipefail
PKGS=(cmake g++ make ninja-build pkg-config
      qt6-base-dev qt6-charts-dev libqt6opengl6-dev qt6-svg-dev libqt6svg6
      libvtk9-dev libassimp-dev libeigen3-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
      xvfb xauth libgl1-mesa-dri poppler-utils ffmpeg dpkg-dev file)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
