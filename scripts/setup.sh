#!/usr/bin/env bash
# Installs every Debian 12 package auvplan needs, then configures and builds it.
# Usage: scripts/setup.sh [--build-dir DIR] [--type Release|Debug|RelWithDebInfo] [--sanitize] [--werror]
# Idempotent: when every package is present it skips apt entirely.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$here/build"
build_type=Release
extra=()

while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --type) build_type="$2"; shift 2 ;;
    --sanitize) extra+=(-DAUVPLAN_SANITIZE=ON); shift ;;
    --werror) extra+=(-DAUVPLAN_WERROR=ON); shift ;;
    --no-build) build_dir=""; shift ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done

# The complete list: build tools (ccache: repeated builds on one machine, CI's included, reuse
# objects), libraries, fonts, the ETOPO5 data set, and the tools tests and lint use (slurm-wlm and
# munge: the single-node cluster of tests/slurm, ctest label slurm; clang-format, clang-tidy:
# scripts/lint.sh).
packages=(
  build-essential cmake ninja-build pkg-config git ca-certificates ccache
  clang libclang-rt-14-dev clang-format clang-tidy
  libeigen3-dev libglm-dev libstb-dev libyaml-cpp-dev nlohmann-json3-dev libfmt-dev libpcg-cpp-dev
  libosmesa6-dev libgl-dev mesa-common-dev
  libgdal-dev gdal-bin libproj-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libompl-dev libpagmo-dev libboost-filesystem-dev libboost-system-dev libboost-serialization-dev
  fonts-dejavu-core
  ferret-datasets
  python3 python3-yaml
  chromium
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} package(s): ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

[ -n "$build_dir" ] || exit 0

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="$build_type" "${launcher[@]}" \
  "${extra[@]}" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
