#!/usr/bin/env bash
# Installs the Debian 12 packages Dental_segmentation needs, only those missing.
# Runs 'apt-get update' only when something is missing; does nothing when all is there.
set -euo pipefail
packages=(cmake g++ make libcgal-dev libeigen3-dev libboost-dev libgtest-dev
          nlohmann-json3-dev libcli11-dev doxygen ccache libsuitesparse-dev libtbb-dev zlib1g-dev
          pybind11-dev python3-dev python3-numpy python3-pytest python3-distributed
          qtbase5-dev libcgal-qt5-dev libqglviewer-dev-qt5 xvfb xauth libgl1-mesa-dri)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_dependencies: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "install_dependencies: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then SUDO=sudo; else
    echo "install_dependencies: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
