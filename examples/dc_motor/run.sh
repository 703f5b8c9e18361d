#!/usr/bin/env bash
# Installs the built rrl into a scratch prefix, builds this outside project against it and runs
# it. usage: run.sh BUILD_DIR WORK_DIR [dc_motor arguments...]
# The exit code is dc_motor's (0: it ran; see main.cc for the others).
set -euo pipefail
build=$1 work=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
"$work/build/dc_motor" "$@"
