#!/usr/bin/env bash
# Installs shipman's build dependencies (Debian 12 packages), configures and builds.
# Usage: ./setup.sh            (Release build in build/)
#        BUILD_DIR=dir ./setup.sh
set -euo pipefail
cd "$(dirname "$0")"
BUILD_DIR=${BUILD_DIR:-build}
packages=(g++ ccache cmake ninja-build pkg-config libtomlplusplus-dev libcli11-dev libfmt-dev
          nlohmann-json3-dev nettle-dev libeigen3-dev libboost-dev libgtest-dev libbenchmark-dev python3
          pybind11-dev python3-dev python3-numpy python3-scipy python3-pandas python3-matplotlib python3-pytest
          python3-setuptools python3-wheel python3-pip python3-venv python3-distributed
          python3-nbclient python3-nbformat python3-ipykernel
          libplplot-dev plplot-driver-cairo chromium fonts-dejavu-core poppler-utils)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup.sh: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" --parallel
