#!/usr/bin/env bash
# Installs the Debian 12 packages poplar needs (skipping those already installed), then configures and builds
# poplar in build/ (Release). Idempotent. Usage: scripts/setup.sh [extra cmake arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config
          libeigen3-dev libbox2d-dev libopencv-dev libcli11-dev catch2 libyaml-cpp-dev nlohmann-json3-dev
          libtbb-dev libopenmpi-dev openmpi-bin libglpk-dev libbenchmark-dev
          clang libclang-rt-14-dev)  # clang and its libFuzzer runtime: the fuzz stage of scripts/test.sh
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing ${missing[*]}"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build -j"$(nproc)"
