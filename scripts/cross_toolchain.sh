#!/usr/bin/env bash
# Shows that a learned controller does not depend on the toolchain: builds the learning programs
# and evaluate a second time with Debian's clang and libc++ in ./build-libcxx (robustness_search,
# the costliest to compile, is left out: its tests are evaluate's greedy trials, and NLopt is the
# same C library in both builds), runs the same commands with them
# and with the gcc + libstdc++ programs of ./build/bin (scripts/test.sh builds those), and
# compares the two output folders with scripts/compare_outputs.py: every controller file,
# summary, CSV and printed result must be identical (the provenance, which names the compiler,
# aside; linear_hinf's analytic H∞ solution within 1e-12, see below). README, "What is
# reproducible", says what this covers.
#
#   bash scripts/cross_toolchain.sh [--keep DIR]     (DIR/gcc, DIR/libcxx and the logs kept)
#
# libc++'s development package cannot be installed beside glog's, which Ceres needs (it pulls
# LLVM's libunwind, which conflicts with libunwind-dev), so its Debian packages are downloaded
# and unpacked into build-libcxx/libcxx/ instead of installed. Exit 0 only if nothing differs.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
keep=""
if [ "${1:-}" = "--keep" ]; then keep=${2:?"--keep needs a folder"}; fi
[ -x build/bin/pendulum_swingup ] || { echo "cross_toolchain: run scripts/test.sh first" >&2; exit 1; }
command -v clang++ > /dev/null || {
  sudo=""; [ "$(id -u)" = 0 ] || sudo="sudo"
  $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq clang
}

# libc++ 14 and its runtime, unpacked from Debian's packages (kept for the next run).
llvm=$repo/build-libcxx/libcxx/usr/lib/llvm-14
if [ ! -f "$llvm/include/c++/v1/vector" ]; then
  mkdir -p build-libcxx/debs
  (cd build-libcxx/debs && apt-get download -qq libc++-14-dev libc++1-14 libc++abi-14-dev \
     libc++abi1-14 libunwind-14 2> ../download.log) ||
    { echo "cross_toolchain: cannot download libc++ 14 (build-libcxx/download.log)" >&2; exit 1; }
  for deb in build-libcxx/debs/*.deb; do dpkg -x "$deb" build-libcxx/libcxx; done
  ln -sf libunwind.so.1 "$llvm/lib/libunwind.so"  # the link name libunwind-14-dev would add
fi
cmake -S . -B build-libcxx/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DRRL_BUILD_TESTS=OFF -DRRL_BUILD_BENCHMARKS=OFF -DRRL_MPI=OFF \
  "-DCMAKE_CXX_FLAGS=-nostdinc++ -isystem $llvm/include/c++/v1" \
  "-DCMAKE_EXE_LINKER_FLAGS=-stdlib=libc++ -L$llvm/lib -Wl,-rpath,$llvm/lib" \
  > build-libcxx/configure.log 2>&1 || { cat build-libcxx/configure.log; exit 1; }
cmake --build build-libcxx/build -j"$(nproc)" --target pendulum_swingup cartpole_swingup linear_hinf \
  evaluate > build-libcxx/build.log 2>&1 ||
  { tail -40 build-libcxx/build.log; exit 1; }
libcxx_bin=$repo/build-libcxx/build/bin
grep -q "libc++" <("$libcxx_bin/evaluate" --version) ||
  { echo "cross_toolchain: the second build does not use libc++" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# run SIDE BIN: the same commands with one side's programs, into $work/SIDE.
run() {
  local side=$1 bin=$2 out=$work/$1
  mkdir -p "$out"
  "$bin/pendulum_swingup" --scheme vg-robust --trials 60 --controllers 2 --seed 5 --out "$out/vg"
  "$bin/pendulum_swingup" --scheme adc --trials 60 --controllers 2 --seed 7 --out "$out/adc"
  "$bin/cartpole_swingup" --scheme vg-robust --trials 10 --controllers 1 --seed 3 --out "$out/cp"
  "$bin/linear_hinf" --trials 100 --seed 2 --out "$out/linear"
  "$bin/evaluate" --controller "$out/vg/controller-0.json" --set m=1.5 --tests 10 --seed 4 \
    > "$out/evaluate.json"
  "$bin/evaluate" --controller "$out/cp/controller-0.json" --set mp=0.2 --linearize \
    > "$out/evaluate_cp.json"
}
for side in gcc libcxx; do
  bin=$repo/build/bin; [ "$side" = libcxx ] && bin=$libcxx_bin
  run "$side" "$bin" > "$work/$side.log" 2>&1 || { tail -20 "$work/$side.log"; exit 1; }
done
# linear_hinf's analytic solution (P, γ*, the gains) goes through Eigen's complex Schur form, in
# std::complex arithmetic, which libstdc++ and libc++ implement differently: measured, P differed
# in one last bit and the residuals at 1e-17 (the learned data and gains were identical).
analytic_tol=1e-12
status=0
/usr/bin/python3 scripts/compare_outputs.py "$work/gcc" "$work/libcxx" \
  --old-path "BIN=$repo/build/bin" --new-path "BIN=$libcxx_bin" --close "analytic=$analytic_tol" ||
  status=$?
if [ -n "$keep" ]; then mkdir -p "$keep" && cp -r "$work"/. "$keep"/; fi
[ "$status" = 0 ] && echo "cross_toolchain: gcc/libstdc++ and clang/libc++ outputs identical"
exit "$status"
