#!/usr/bin/env bash
# Installs the Debian packages pericontact needs to build and test. Safe to run again: packages
# already present are skipped, and apt is only asked when something is missing.
set -euo pipefail

packages=(
  build-essential cmake
  libeigen3-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  libfftw3-dev
  python3-numpy python3-vtk9
  python3-dev pybind11-dev python3-matplotlib python3-pytest
  clang-14 libclang-rt-14-dev libomp-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "dependencies: all present"
  exit 0
fi

echo "dependencies: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
