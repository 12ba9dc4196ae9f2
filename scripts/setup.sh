#!/usr/bin/env bash
# Installs the build dependencies from Debian 12's packages and builds
# everything into build/ (executables in build/bin/).
#
#   scripts/setup.sh            install (when root and something is missing) and build
#   SS2D_SKIP_INSTALL=1 ...     build only
#   SS2D_BUILD_TYPE=Debug ...   another CMake build type (default RelWithDebInfo)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake pkg-config
          libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
          libeigen3-dev libabsl-dev googletest libgtest-dev libgmock-dev libbenchmark-dev
          python3 docker-compose prometheus)

if [[ "${SS2D_SKIP_INSTALL:-0}" != 1 ]]; then
  missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}"
    SUDO=""
    [[ $(id -u) -ne 0 ]] && SUDO=sudo
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
  fi
fi

JOBS=${SS2D_JOBS:-$(nproc)}
cmake -S . -B build -DCMAKE_BUILD_TYPE="${SS2D_BUILD_TYPE:-RelWithDebInfo}"
cmake --build build -j"$JOBS"
echo "setup: built $(ls build/bin | tr '\n' ' ')"
