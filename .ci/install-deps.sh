#!/usr/bin/env bash
# Installs everything cgrasp needs to build, test and benchmark, from Debian's
# packages only. Idempotent: packages already present are left as they are.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git clang-format
  libeigen3-dev libboost-dev libboost-serialization-dev libboost-filesystem-dev
  libboost-system-dev libompl-dev ompl-demos libfcl-dev libccd-dev liboctomap-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev catch2 libbenchmark-dev
  python3 python3-matplotlib python3-numpy zlib1g-dev libpng-dev
  libmujoco-dev libqhull-dev chromium
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
