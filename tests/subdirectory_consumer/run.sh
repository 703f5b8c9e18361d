#!/usr/bin/env bash
# Builds tests/subdirectory_consumer (rrl by add_subdirectory) in WORK_DIR and runs its program.
# usage: run.sh RRL_SOURCE_DIR WORK_DIR
set -euo pipefail
source_dir=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake -S "$here" -B "$work/build" -DRRL_SOURCE_DIR="$source_dir" \
      -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON \
      -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON > "$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j2 > "$work/build.log" 2>&1 || { tail -30 "$work/build.log"; exit 1; }
"$work/build/consumer"
