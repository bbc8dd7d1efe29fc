#!/usr/bin/env bash
# Installs the Debian packages adlayer needs (only the missing ones) and
# configures + builds the project in Release. Usage: scripts/setup.sh [build-dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
packages=(cmake g++ make pkg-config libimgui-dev libosmesa6-dev libstb-dev libeigen3-dev
          libhdf5-dev liblua5.4-dev libreadline-dev libgtest-dev libbenchmark-dev libcli11-dev
          ffmpeg fonts-dejavu-core clang libclang-rt-14-dev
          libsdl2-dev xvfb xdotool xauth hdf5-tools tmux libfftw3-dev
          python3-numpy python3-h5py python3-matplotlib splash libxml2-utils)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "adlayer setup: installing missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
