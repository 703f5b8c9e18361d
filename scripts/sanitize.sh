#!/usr/bin/env bash
# The test suite again, built with AddressSanitizer + UndefinedBehaviorSanitizer in ./build-sanitize
# (RelWithDebInfo, so reports carry file:line). Any sanitizer report fails the test it occurs in.
# Run scripts/setup.sh (or scripts/test.sh) first: it installs the Debian packages this needs.
# Every test of the suite runs here, the long learning ones included: on a 2-core machine the
# sanitized build takes about 16 min and the sanitized suite about 4 min (.ci/run runs this).
# Without MPI: OpenMPI's own allocations that live until exit would be leak reports, and the
# Cluster.* cases' learning runs would take ~20x longer; batches in one process (batch_test)
# are sanitized, the MPI transport is tested in the Release suite (scripts/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

start=$(date +%s)
# float-cast-overflow is not part of GCC's -fsanitize=undefined: add it (double -> int casts of
# huge or non-finite values are undefined behaviour, and the NGnet grid code does such casts).
cmake -S . -B build-sanitize -DRRL_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DRRL_BUILD_BENCHMARKS=OFF -DRRL_BUILD_PYTHON=OFF -DRRL_MPI=OFF \
      -DCMAKE_CXX_FLAGS="-fsanitize=float-cast-overflow" > build-sanitize.log 2>&1 || { cat build-sanitize.log; exit 1; }
cmake --build build-sanitize -j"$(nproc)" >> build-sanitize.log 2>&1 || { tail -50 build-sanitize.log; exit 1; }
built=$(date +%s)
echo "rrl: sanitizer build done in $((built - start)) s (log in build-sanitize.log)"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# InstallConsumer.* is excluded: it installs the (sanitized) library and builds a separate cmake
# project against it without the sanitizer flags, which tests packaging, not memory safety, and
# is already run by scripts/test.sh on the normal build. (OwnPlantExample.* and DcMotorExample.*,
# the other installed-package tests, are not even registered when RRL_SANITIZE is on:
# tests/CMakeLists.txt.) The Python
# package is not built here: a sanitized module needs the sanitizer runtime preloaded into python;
# scripts/test.sh runs its pytest suite on the normal build.
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" -E '^InstallConsumer\.'
echo "rrl: sanitizer tests done in $(( $(date +%s) - built )) s"
