#!/usr/bin/env bash
# Installs what rrl needs from Debian's packages (when missing), then configures and builds it in
# ./build (Release). Used by scripts/reproduce.sh and scripts/test.sh; safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake git libeigen3-dev libceres-dev libnlopt-dev libnlopt-cxx-dev
          libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
          python3-numpy python3-matplotlib python3-scipy python3-jsonschema python3-pytest
          pybind11-dev python3-pybind11 python3-dev libopenmpi-dev openmpi-bin)
source scripts/lib/packages.sh
install_missing rrl "${packages[@]}"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" > build.log 2>&1 || { cat build.log; exit 1; }
# RRL_BUILD_TARGET (e.g. "experiments") builds one target instead of everything.
cmake --build build -j"$(nproc)" ${RRL_BUILD_TARGET:+--target "$RRL_BUILD_TARGET"} >> build.log 2>&1 ||
  { tail -50 build.log; exit 1; }
echo "rrl: built (log in build.log)"
