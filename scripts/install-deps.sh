#!/usr/bin/env bash
# Installs everything pkmfem needs on a fresh Debian 12 machine, as root, with apt-get.
# Idempotent: when every package is already present it only checks, in about a second.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git clang-format python3
  libeigen3-dev
  libsuitesparse-dev libopenblas-dev libopenblas0-pthread
  libgmsh-dev gmsh
  libvtk9-dev
  libcgal-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libopenmpi-dev openmpi-bin
  calculix-ccx
  xvfb
  python3-matplotlib
  chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}) and not root: run as root" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
