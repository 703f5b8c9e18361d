#!/usr/bin/env bash
# A bounded libFuzzer run of the controller-file reader (fuzz/controller_reader_fuzz.cc).
# Builds it with clang in ./build-fuzz (ASan + UBSan, RelWithDebInfo), seeds a corpus in a temp
# folder with real controller files made by build/bin/pendulum_swingup (run scripts/test.sh
# first) and a few tiny hand-written ones, and fuzzes for FUZZ_SECONDS (default 60) seconds.
# Fails on any finding; the input that triggers it is kept in build-fuzz/findings/.
#   reproduce: build-fuzz/bin/controller_reader_fuzz build-fuzz/findings/<file>
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-60}

# clang with libFuzzer's runtime, from Debian's packages when missing (as scripts/setup.sh does).
source scripts/lib/packages.sh
install_missing "rrl: fuzz" clang libclang-rt-dev
clangxx=$(command -v clang++) || { echo "rrl: fuzz: no clang++" >&2; exit 1; }
if [ ! -x build/bin/pendulum_swingup ]; then
  echo "rrl: fuzz: build/bin/pendulum_swingup is missing: run scripts/test.sh first" >&2
  exit 1
fi

start=$(date +%s)
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER="$clangxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DRRL_SANITIZE=ON -DRRL_BUILD_FUZZ=ON -DRRL_BUILD_TESTS=OFF -DRRL_BUILD_EXPERIMENTS=OFF \
      -DRRL_BUILD_BENCHMARKS=OFF -DRRL_MPI=OFF > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz -j"$(nproc)" --target controller_reader_fuzz >> build-fuzz.log 2>&1 ||
  { tail -50 build-fuzz.log; exit 1; }
echo "rrl: fuzz: built in $(( $(date +%s) - start )) s (log in build-fuzz.log)"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
corpus=$work/corpus
rm -rf build-fuzz/findings
mkdir -p "$corpus" "$work/artifacts" build-fuzz/findings
# Real controllers of both shapes: vg-robust (critic + model), adc (critic + actor + disturber).
for scheme in vg-robust adc; do
  build/bin/pendulum_swingup --scheme "$scheme" --controllers 1 --trials 3 --threads 1 --quiet \
    --out "$work/seed-$scheme" > /dev/null
  cp "$work/seed-$scheme/controller-0.json" "$corpus/$scheme.json"
done
# Tiny hand-written seeds: the header alone, and a small complete file (one basis per axis).
printf '{"format":"rrl-controller","version":1,"task":"pendulum_swing_up"}' > "$corpus/header.json"
python3 - "$corpus/vg-robust.json" "$corpus/small.json" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
for key in ("critic", "model"):
    net = j[key]
    for a in net["axes"]:
        a["count"] = 2
    rows = len(net["weights"])
    net["weights"] = [[0.5] * (2 ** len(net["axes"])) for _ in range(rows)]
json.dump(j, open(sys.argv[2], "w"))
EOF
# A dictionary of the format's words helps the mutator build valid files.
dict=$work/controller.dict
{
  for w in format rrl-controller version task pendulum_swing_up plant pendulum parameters m l g mu \
           control_cost disturbance_cost type quadratic saturating weight scale maximum settings \
           scheme vg-robust vg-standard adc ac input_gain model exact actor_output identity \
           greedy_inverse noise on_action inside_output dt tau kappa eta eta_u eta_w eta_model \
           tau_n sigma_u sigma_w modulate_noise v0 v1 seed critic actor disturber axes lo hi \
           count periodic window_radius weights inf; do
    printf '"\\"%s\\""\n' "$w"
  done
  for t in '{' '}' '[' ']' ':' ',' 'null' 'true' 'false' '-' '1e308' '2147483647' '0.0'; do
    printf '"%s"\n' "$t"
  done
} > "$dict"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
build-fuzz/bin/controller_reader_fuzz -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=20 \
  -dict="$dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 "$corpus" \
  > "$work/fuzz.log" 2>&1 || status=$?
if [ $status -ne 0 ]; then
  cp "$work"/artifacts/* build-fuzz/findings/ 2>/dev/null || true
  grep -v '^#[0-9]' "$work/fuzz.log" | tail -60
  echo "rrl: fuzz: FINDING (exit $status); inputs kept in build-fuzz/findings/:" >&2
  ls -1 build-fuzz/findings/ >&2
  exit 1
fi
grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb)|^#[0-9]+ +DONE' "$work/fuzz.log" || true
echo "rrl: fuzz: no findings in $seconds s"
