#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds with (see docs/design.md, "Dependencies").
# Idempotent: apt is only touched when a package is missing, so a second run costs nothing.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libeigen3-dev libbullet-dev libhdf5-dev catch2 libtomlplusplus-dev libcli11-dev
  python3-matplotlib python3-h5py python3-numpy
  python3-dev python3-pybind11 python3-pytest
  libopenmpi-dev openmpi-bin
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
