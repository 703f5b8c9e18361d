#!/usr/bin/env bash
# Bad input to the experiment programs: every case must exit with code 2, print exactly one line
# "<program>: error: ..." on stderr that names the problem, print nothing on stdout, and leave no
# file behind (neither in a fresh --out folder nor in a fresh working folder). --help exits 0.
#
# usage: cli_errors_test.sh BUILD_DIR BIN_DIR [PROGRAM...]   (default: all six programs)
# Needs python3 (to write the corrupt controller files).
set -uo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 BUILD_DIR BIN_DIR [PROGRAM...]" >&2
  exit 64
fi
build=$(cd "$1" && pwd) || exit 64
bin=$(cd "$2" && pwd) || exit 64
shift 2
programs=("$@")
[ ${#programs[@]} -gt 0 ] || programs=(linear_hinf pendulum_swingup cartpole_swingup evaluate evaluate_grid robustness_search)

work=$(mktemp -d "$build/cli_errors.XXXXXX") || exit 1
trap 'rm -rf "$work"' EXIT
failures=0 cases=0 n=0
# memory_limit_mb, when set, caps what one case may allocate (a corrupt file of a few bytes
# must not make a program allocate gigabytes). Under the sanitizers through ASan's
# max_allocation_size_mb, otherwise through ulimit -v.
memory_limit_mb=""
sanitized=0
grep -q '^RRL_SANITIZE:BOOL=ON' "$build/CMakeCache.txt" 2> /dev/null && sanitized=1

source "$(dirname "${BASH_SOURCE[0]}")/lib/refusal.sh"

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# expect_error PATTERN PROGRAM ARG...
# Runs bin/PROGRAM ARG... in a fresh empty working folder; an argument @OUT@ (or containing it)
# is replaced by a fresh empty folder. PATTERN (extended regex, case-insensitive) must occur in
# the error line: it is how the line names the problem. (Bash builtins only, apart from running
# the program: forks are slow on a loaded CI machine.)
expect_error() {
  local pattern=$1 prog=$2
  shift 2
  n=$((n + 1)) cases=$((cases + 1))
  local dir="$work/case-$n"
  mkdir -p "$dir/cwd" "$dir/out"
  local args=() a shown
  for a in "$@"; do args+=("${a//@OUT@/$dir/out}"); done
  printf -v shown '%q ' "$prog" "$@"
  shown=${shown% }
  (
    cd "$dir/cwd" || exit 99
    if [ -n "$memory_limit_mb" ]; then  # the case must not allocate more than this
      if [ "$sanitized" = 1 ]; then     # ASan reserves terabytes of address space: no ulimit -v
        export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=$memory_limit_mb"
      else
        ulimit -v $((memory_limit_mb * 1024)) || exit 99
      fi
    fi
    exec timeout 60 "$bin/$prog" "${args[@]}"
  ) > "$dir/stdout" 2> "$dir/stderr"
  local rc=$? err="" out=""
  IFS= read -r -d '' err < "$dir/stderr"
  IFS= read -r -d '' -n 200 out < "$dir/stdout"
  local problems=() error_line=""
  [ "$rc" -eq 2 ] || problems+=("exit code $rc, expected 2")
  [ -z "$out" ] || problems+=("wrote to stdout: ${out//$'\n'/ }")
  error_line_problems "$prog" "$pattern" "$dir/stderr"
  local body=$error_line
  shopt -s nullglob dotglob
  local left=("$dir"/cwd/* "$dir"/out/*)
  shopt -u nullglob dotglob
  [ ${#left[@]} -eq 0 ] || problems+=("left files behind: ${left[*]#$dir/}")
  if [ ${#problems[@]} -gt 0 ]; then
    local p msg=""
    for p in "${problems[@]}"; do msg+="; $p"; done
    fail "$shown -> ${msg#; }"
    local line count=0
    while IFS= read -r line && [ $count -lt 6 ]; do
      echo "    stderr: $line"
      count=$((count + 1))
    done < "$dir/stderr"
  else
    echo "ok: $shown -> $body"
  fi
}

# expect_help PROGRAM: --help exits 0 with the usage on stdout and nothing on stderr.
expect_help() {
  local prog=$1
  cases=$((cases + 1))
  local dir="$work/help-$prog"
  mkdir -p "$dir/cwd"
  (cd "$dir/cwd" && exec timeout 60 "$bin/$prog" --help) > "$dir/stdout" 2> "$dir/stderr"
  local rc=$?
  if [ "$rc" -ne 0 ]; then
    fail "$prog --help -> exit code $rc, expected 0"
  elif ! grep -q -- "--" "$dir/stdout"; then
    fail "$prog --help -> no usage on stdout"
  elif [ -s "$dir/stderr" ]; then
    fail "$prog --help -> wrote to stderr: $(head -n 1 "$dir/stderr")"
  elif [ -n "$(ls -A "$dir/cwd")" ]; then
    fail "$prog --help -> left files behind"
  else
    echo "ok: $prog --help -> exit 0"
  fi
  rm -rf "$dir"
}

# Bad values of an option that takes a finite number > 0 (kind "number") or a positive integer
# ("integer"; "integer+" adds the rarer spellings): KIND FLAG PROGRAM PREFIX_ARGS... (the prefix
# must not contain FLAG: CLI11 rejects a repeated option with an error of its own).
bad_numbers() {
  local kind=$1 flag=$2 prog=$3
  shift 3
  local v values=(abc nan inf 0 -1)
  case $kind in
    integer) values+=(1.5) ;;
    integer+) values+=(1.5 "" -inf 1e400 99999999999) ;;
  esac
  for v in "${values[@]}"; do expect_error "$flag" "$prog" "$@" "$flag" "$v"; done
}

# --set checks: MASS LENGTH PROGRAM PREFIX_ARGS... (MASS, LENGTH: the plant's parameter names)
bad_sets() {
  local mass=$1 length=$2 prog=$3
  shift 3
  expect_error "bogus" "$prog" "$@" --set bogus=1
  expect_error "abc" "$prog" "$@" --set $mass=abc
  expect_error "nan" "$prog" "$@" --set $mass=nan
  expect_error "inf" "$prog" "$@" --set $mass=inf
  expect_error "NAME=VALUE" "$prog" "$@" --set $mass
  expect_error "NAME=VALUE" "$prog" "$@" --set =1
  expect_error "--set $mass" "$prog" "$@" --set $mass=
  expect_error "--set $mass=0: .*parameter $mass = 0" "$prog" "$@" --set $mass=0
  expect_error "--set $mass=-1: .*parameter $mass = -1" "$prog" "$@" --set $mass=-1
  expect_error "--set $length=0: .*parameter $length = 0" "$prog" "$@" --set $length=0
  expect_error "--set $mass is given twice" "$prog" "$@" --set $mass=2 --set $mass=3
}

# A real controller file (made once, when first needed) and corrupt versions of it.
files_ready=0
make_controller_files() {
  [ $files_ready = 1 ] && return 0
  files_ready=1
  F="$work/files"
  mkdir -p "$F"
  if ! "$bin/pendulum_swingup" --scheme vg-robust --controllers 1 --trials 2 --threads 1 --quiet \
       --out "$F/real" > "$F/make.log" 2>&1; then
    fail "pendulum_swingup could not make a controller file to test with:"
    sed 's/^/    /' "$F/make.log"
    return 1
  fi
  if ! command -v python3 > /dev/null; then
    fail "python3 is needed to write the corrupt controller files"
    return 1
  fi
  REAL="$F/real/controller-0.json"
  python3 - "$REAL" "$F" <<'EOF' || { fail "could not write the corrupt controller files"; return 1; }
import copy, json, random, sys
real, out = sys.argv[1], sys.argv[2]
text = open(real).read()
j = json.loads(text)
def write(name, data):
    with open(out + "/" + name, "w") as f:
        f.write(data)
def edited(name, change):
    k = copy.deepcopy(j)
    change(k)
    write(name, json.dumps(k))
def set_weight(value):
    return lambda k: k["critic"]["weights"][0].__setitem__(1, value)
write("empty.json", "")
write("truncated.json", text[: len(text) // 2])
rng = random.Random(12345)
with open(out + "/random.bin", "wb") as f:
    f.write(bytes(rng.randrange(256) for _ in range(4096)))
write("object.json", json.dumps({"format": "something-else", "version": 1}))
write("array.json", "[1, 2, 3]\n")
write("number.json", "42\n")
edited("weight_string.json", set_weight("0.5"))
edited("weight_nan_string.json", set_weight("NaN"))
edited("weight_null.json", set_weight(None))
# JSON has no NaN: "NaN" as a bare word is invalid JSON, 1e999 overflows a double.
critic_weights = json.dumps(j["critic"]["weights"])
assert critic_weights in json.dumps(j)
write("weight_nan_literal.json", json.dumps(j).replace(critic_weights, critic_weights.replace("[[", "[[NaN, ", 1), 1))
write("weight_overflow.json", json.dumps(j).replace(critic_weights, critic_weights.replace("[[", "[[1e999, ", 1), 1))
edited("task_cart_pole.json", lambda k: k.__setitem__("task", "cart_pole_swing_up"))
edited("task_linear.json", lambda k: k.__setitem__("task", "linear_balance"))
edited("task_unknown.json", lambda k: k.__setitem__("task", "no_such_task"))
edited("weights_one_short.json", lambda k: k["critic"]["weights"][0].pop())
edited("weight_rows_one_short.json", lambda k: k["model"]["weights"].pop())
edited("no_critic.json", lambda k: k.pop("critic"))
edited("bad_version.json", lambda k: k.__setitem__("version", 99))
edited("bad_mass.json", lambda k: k["parameters"].__setitem__("m", -1.0))
edited("window_radius_huge.json", lambda k: k["critic"].__setitem__("window_radius", 2**30))
edited("seed_negative.json", lambda k: k.__setitem__("seed", -1))
edited("seed_fraction.json", lambda k: k.__setitem__("seed", 1.5))
edited("seed_too_large.json", lambda k: k.__setitem__("seed", 2**64))
def grid(counts, rows):
    def change(k):
        for a, c in zip(k["critic"]["axes"], counts):
            a["count"] = c
        k["critic"]["weights"] = [[0.5] for _ in range(rows)]
    return change
# 49 million bases (under the limit) with 16 one-number rows: 6.3 GB of weights if the network
# were built before the rows are checked.
edited("grid_huge.json", grid([7000, 7000], 16))
edited("grid_over_limit.json", grid([100000, 100000], 1))
edited("grid_overflow.json", grid([2**31 - 1, 2**31 - 1], 1))
def setting(name, value):
    return lambda k: k["settings"].__setitem__(name, value)
edited("dt_tiny.json", setting("dt", 1e-300))
edited("dt_fine.json", setting("dt", 1e-9))
edited("kappa_huge.json", setting("kappa", 1e300))
EOF
}

# Every unreadable or corrupt controller file: PROGRAM ARGS... where @FILE@ stands for the file.
bad_controller_files() {
  local prog=$1
  shift
  make_controller_files || return 0
  local name pattern
  while read -r name pattern; do
    local args=() a
    for a in "$@"; do args+=("${a//@FILE@/$F/$name}"); done
    expect_error "$pattern" "$prog" "${args[@]}"
  done <<EOF
missing.json missing\.json
empty.json empty\.json
truncated.json truncated\.json
random.bin random\.bin
object.json object\.json
array.json array\.json
number.json number\.json
real/summary.json summary\.json
weight_string.json weight_string\.json.*weight
weight_nan_string.json weight_nan_string\.json.*weight
weight_null.json weight_null\.json.*weight
weight_nan_literal.json weight_nan_literal\.json
weight_overflow.json weight_overflow\.json
task_cart_pole.json task_cart_pole\.json.*cart_pole
task_linear.json task_linear\.json: unknown task 'linear_balance' \(known: pendulum_swing_up, cart_pole_swing_up\)
task_unknown.json task_unknown\.json: unknown task 'no_such_task' \(known: pendulum_swing_up, cart_pole_swing_up\)
weights_one_short.json weights_one_short\.json.*weight
weight_rows_one_short.json weight_rows_one_short\.json
no_critic.json no_critic\.json.*critic
bad_version.json bad_version\.json.*version
bad_mass.json bad_mass\.json.*(parameter m|m = -1)
window_radius_huge.json window_radius_huge\.json
seed_negative.json seed_negative\.json.*seed
seed_fraction.json seed_fraction\.json.*seed
seed_too_large.json seed_too_large\.json.*seed
grid_over_limit.json grid_over_limit\.json.*grid too large
grid_overflow.json grid_overflow\.json.*grid too large
dt_tiny.json dt_tiny\.json.*dt.*steps
dt_fine.json dt_fine\.json.*dt.*steps
kappa_huge.json kappa_huge\.json.*kappa
EOF
  # Not even briefly: at most 1 GB for a file of a few kB.
  memory_limit_mb=1024
  local args=() a
  for a in "$@"; do args+=("${a//@FILE@/$F/grid_huge.json}"); done
  expect_error "grid_huge\.json.*weight row 0 must hold 49000000" "$prog" "${args[@]}"
  memory_limit_mb=""
}

# ---- the programs ----

test_linear_hinf() {
  local p=linear_hinf
  expect_help $p
  expect_error "--bogus" $p --out @OUT@ --trials 1 --bogus
  expect_error "--bogus|bogus" $p --out @OUT@ --trials 1 bogus
  expect_error "--out" $p --trials 1
  expect_error "--out" $p --trials 1 --out
  expect_error "--out|folder" $p --trials 1 --out ""
  bad_numbers integer+ --trials $p --out @OUT@
  bad_numbers number --tau-n $p --out @OUT@ --trials 1
  expect_error "--seed" $p --out @OUT@ --trials 1 --seed abc
  expect_error "--seed" $p --out @OUT@ --trials 1 --seed -1
  expect_error "--seed" $p --out @OUT@ --trials 1 --seed 1.5
  expect_error "--trials" $p --out @OUT@ --trials 1 --trials 2
}

swing_up_common() {
  local p=$1 mass=$2
  local base=(--out @OUT@ --controllers 1 --trials 1 --threads 1 --quiet)
  expect_help $p
  expect_error "--bogus" $p "${base[@]}" --bogus
  expect_error "--out" $p --controllers 1 --trials 1 --quiet
  expect_error "--out|folder" $p --controllers 1 --trials 1 --quiet --out ""
  bad_numbers integer+ --trials $p --out @OUT@ --controllers 1 --threads 1 --quiet
  bad_numbers integer --controllers $p --out @OUT@ --trials 1 --threads 1 --quiet
  expect_error "--controllers" $p --out @OUT@ --trials 1 --threads 1 --quiet --controllers 99999999
  expect_error "--threads" $p --out @OUT@ --controllers 1 --trials 1 --quiet --threads -1
  expect_error "--threads" $p --out @OUT@ --controllers 1 --trials 1 --quiet --threads abc
  expect_error "--seed" $p "${base[@]}" --seed abc
  expect_error "--seed" $p "${base[@]}" --seed -1
  expect_error "--scheme" $p "${base[@]}" --scheme bogus
  expect_error "--scheme" $p "${base[@]}" --scheme ""
  expect_error "--input-gain" $p "${base[@]}" --input-gain bogus
  expect_error "--angle-grid" $p "${base[@]}" --angle-grid bogus
  bad_sets "$mass" l $p "${base[@]}"
  expect_error "--setting.*unknown.*bogus" $p "${base[@]}" --setting bogus=1
  expect_error "--setting.*unknown.*scheme" $p "${base[@]}" --setting scheme=1
  expect_error "--setting.*NAME=VALUE" $p "${base[@]}" --setting eta
  expect_error "--setting eta.*not a number" $p "${base[@]}" --setting eta=abc
  expect_error "--setting eta.*not a number" $p "${base[@]}" --setting eta=inf
  expect_error "kappa" $p "${base[@]}" --setting kappa=0
  expect_error "eta" $p "${base[@]}" --setting eta=-1
  expect_error "--setting charge_noise.*true or false" $p "${base[@]}" --setting charge_noise=1
  expect_error "--setting modulate_noise.*true or false" $p "${base[@]}" --setting modulate_noise=yes
  expect_error "--setting.*noise.*on_action.*inside_output" $p "${base[@]}" --setting noise=sideways
  expect_error "--setting.*input_gain.*exact.*model" $p "${base[@]}" --setting input_gain=
  expect_error "--setting eta is given twice" $p "${base[@]}" --setting eta=1 --setting eta=2
  expect_error "--shard expects K/N" $p "${base[@]}" --shard 2/2
  expect_error "--shard expects K/N" $p "${base[@]}" --shard 1
  expect_error "--shard expects K/N" $p "${base[@]}" --shard a/b
  expect_error "--resume.*--replace|--replace.*--resume|excludes" $p "${base[@]}" --resume --replace
  if [ "$p" = cartpole_swingup ]; then
    expect_error "--w-max.*2 values" $p "${base[@]}" --w-max 1
    expect_error "--w-max.*2 values" $p "${base[@]}" --w-max 1,2,3
    expect_error "--w-max" $p "${base[@]}" --w-max 1,0
    expect_error "--w-max" $p "${base[@]}" --w-max 1,-2
    expect_error "--w-max" $p "${base[@]}" --w-max 1,nan
    expect_error "--w-max" $p "${base[@]}" --w-max 1,1e9
    expect_error "--w-max" $p "${base[@]}" --w-max 1,abc
    expect_error "--w-max: '1,,10' has an empty value" $p "${base[@]}" --w-max 1,,10
    expect_error "--w-max: '1,10,' has an empty value" $p "${base[@]}" --w-max 1,10,
  else  # no bounded disturbance: no such flag (cli/swing_up_options.h, kHasDisturbanceBounds)
    expect_error "not expected.*--w-max" $p "${base[@]}" --w-max 1
  fi
}

test_pendulum_swingup() {
  local p=pendulum_swingup
  swing_up_common $p m
  bad_numbers number --gamma $p --out @OUT@ --controllers 1 --trials 1 --threads 1 --quiet
  expect_error "--gamma .* is too small" $p --out @OUT@ --controllers 1 --trials 1 --threads 1 --quiet --gamma 1e-320
}

test_cartpole_swingup() {
  local p=cartpole_swingup
  local base=(--out @OUT@ --controllers 1 --trials 1 --threads 1 --quiet)
  swing_up_common $p mp
  bad_numbers number --gamma $p "${base[@]}"
  expect_error "unknown parameter .m." $p "${base[@]}" --set m=0
  expect_error "gamma" $p "${base[@]}" --gamma 0.5
  expect_error "--scheme|vg-robust" $p "${base[@]}" --scheme adc
  expect_error "--scheme|vg-robust" $p "${base[@]}" --scheme ac
}

test_evaluate() {
  local p=evaluate
  expect_help $p
  make_controller_files || return 0
  local base=(--controller "$REAL" --trace @OUT@/trace.csv)
  expect_error "--bogus" $p "${base[@]}" --bogus
  expect_error "--controller" $p --trace @OUT@/trace.csv
  expect_error "--controller" $p --controller
  expect_error "--controller|''|file|read" $p --controller "" --trace @OUT@/trace.csv
  bad_numbers number --duration $p "${base[@]}"
  expect_error "--duration" $p "${base[@]}" --duration ""
  expect_error "--duration.*steps" $p "${base[@]}" --duration 1e300
  expect_error "--duration.*steps" $p "${base[@]}" --duration 1e9
  expect_error "--theta0" $p "${base[@]}" --theta0 abc
  expect_error "--theta0" $p "${base[@]}" --theta0 nan
  expect_error "--theta0" $p "${base[@]}" --theta0 inf
  expect_error "--theta0" $p "${base[@]}" --theta0 1e9
  bad_sets m l $p "${base[@]}"
  expect_error "--set m is given twice" $p "${base[@]}" --set m=2 --set m=3
  bad_controller_files $p --controller @FILE@ --trace @OUT@/trace.csv
  # --tests: success rate over random starts
  bad_numbers integer+ --tests $p --controller "$REAL"
  expect_error "--tests" $p --controller "$REAL" --tests 10000000
  expect_error "--seed.*--tests|--tests" $p --controller "$REAL" --seed 3
  expect_error "--seed" $p --controller "$REAL" --tests 2 --seed -1
  expect_error "--seed" $p --controller "$REAL" --tests 2 --seed abc
  expect_error "--tests.*--theta0|--theta0.*--tests|excludes" $p --controller "$REAL" --tests 2 --theta0 1
  expect_error "--tests.*--trace|--trace.*--tests|excludes" $p --controller "$REAL" --tests 2 --trace @OUT@/t.csv
  # removed (learn/success.h: a trial stopped at success would miss a later failure): unknown
  expect_error "--stop-at-success" $p --controller "$REAL" --tests 2 --stop-at-success
  expect_error "--tests.*--linearize|--linearize.*--tests|excludes" $p --controller "$REAL" --tests 2 --linearize
}

test_evaluate_grid() {
  local p=evaluate_grid
  expect_help $p
  make_controller_files || return 0
  local base=(--controller "$REAL" --out @OUT@ --quiet)
  expect_error "--bogus" $p "${base[@]}" --bogus
  expect_error "--controller is required" $p --out @OUT@ --grid m=1,2
  expect_error "--out is required" $p --controller "$REAL" --grid m=1,2
  expect_error "--grid bogus=1: .*unknown parameter 'bogus'" $p "${base[@]}" --grid bogus=1,2
  expect_error "--grid m: no values" $p "${base[@]}" --grid m=
  expect_error "--grid.*NAME=VALUE" $p "${base[@]}" --grid m
  expect_error "--grid m: the range is reversed" $p "${base[@]}" --grid m=3:1:5
  expect_error "--grid m: N must be >= 1" $p "${base[@]}" --grid m=1:2:0
  expect_error "--grid m N: .*not a whole number" $p "${base[@]}" --grid m=1:2:abc
  expect_error "--grid m: one value needs LO = HI" $p "${base[@]}" --grid m=1:2:1
  expect_error "--grid m: a range is LO:HI:N" $p "${base[@]}" --grid m=1:2
  expect_error "--grid m: .*not a number" $p "${base[@]}" --grid m=1,abc
  expect_error "--grid m.*nan|--grid m: .*not a number" $p "${base[@]}" --grid m=nan
  expect_error "--grid m=-1: .*parameter m = -1" $p "${base[@]}" --grid m=1,-1
  expect_error "--grid m: '1,,2' has an empty value" $p "${base[@]}" --grid m=1,,2
  expect_error "--grid m: '1,2,' has an empty value" $p "${base[@]}" --grid m=1,2,
  expect_error "--set m=3 conflicts with --grid m" $p "${base[@]}" --grid m=1,2 --set m=3
  expect_error "--set mu is given twice" $p "${base[@]}" --grid m=1 --set mu=0.1 --set mu=0.2
  expect_error "--grid m is given twice" $p "${base[@]}" --grid m=1 --grid m=2
  expect_error "--grid: more than 1000000 conditions" $p "${base[@]}" --grid m=1:2:1000 --grid l=1:2:1001
  expect_error "--tests" $p "${base[@]}" --grid m=1 --tests 0
  expect_error "--theta0.*--tests|--tests.*--theta0|excludes" $p "${base[@]}" --grid m=1 --tests 2 --theta0 1
  expect_error "--stop-at-success" $p "${base[@]}" --grid m=1 --tests 2 --stop-at-success  # removed
  expect_error "--shard expects K/N" $p "${base[@]}" --grid m=1 --shard 0/0
  expect_error "--resume.*--replace|--replace.*--resume|excludes" $p "${base[@]}" --grid m=1 --resume --replace
  bad_sets m l $p "${base[@]}" --grid mu=0,0.1
  bad_controller_files $p --controller @FILE@ --out @OUT@ --grid m=1
  # Controllers of two plants: a pendulum's and a cart-pole's.
  if "$bin/cartpole_swingup" --scheme vg-standard --controllers 1 --trials 1 --threads 1 --quiet \
       --out "$F/cart" > /dev/null 2>&1; then
    expect_error "a controller of task cart_pole_swing_up, not pendulum_swing_up" $p \
      --controller "$REAL" "$F/cart/controller-0.json" --grid m=1 --out @OUT@
  else
    fail "cartpole_swingup could not make a controller file to test with"
  fi
}

test_robustness_search() {
  local p=robustness_search
  expect_help $p
  make_controller_files || return 0
  local small=(--max-evaluations 2 --global-evaluations 1)
  local mp=(max-param --controller "$REAL" --param m "${small[@]}")
  local np=(min-param --controller "$REAL" --param m "${small[@]}")
  local mg=(min-gamma --controllers 1 --trials 1 --required 1 --threads 1 --quiet --result @OUT@/mg.json)
  local t1=(table1 --controllers 1 --trials 1 --threads 1 --quiet --result @OUT@/t1.json "${small[@]}")
  expect_error "--bogus" $p "${mp[@]}" --bogus
  expect_error "subcommand is required: max-param, min-param, min-gamma, table1 or map" $p --controller "$REAL" --param m
  expect_error "unknown subcommand 'bogus': expected max-param" $p bogus --controller "$REAL" --param m
  expect_error "--search: bogus not in .max-param,min-param,min-gamma,table1" $p --search bogus --controller "$REAL" --param m
  expect_error "--search" $p --search
  # max-param
  expect_error "max-param: --param is required" $p max-param --controller "$REAL" "${small[@]}"
  expect_error "max-param: --controller is required" $p max-param --param m "${small[@]}"
  expect_error "bogus" $p max-param --controller "$REAL" --param bogus "${small[@]}"
  expect_error "--param|''|parameter" $p max-param --controller "$REAL" --param "" "${small[@]}"
  bad_numbers number --xtol $p "${mp[@]}"
  bad_numbers number --grid-step $p "${mp[@]}"
  expect_error "--grid-step.*points" $p "${mp[@]}" --grid-step 1e-300
  expect_error "--grid-step.*points" $p "${mp[@]}" --grid-step 1e-9
  bad_numbers integer --max-evaluations $p max-param --controller "$REAL" --param m --global-evaluations 1
  bad_numbers integer --global-evaluations $p max-param --controller "$REAL" --param m --max-evaluations 2
  expect_error "--upper" $p "${mp[@]}" --upper abc
  expect_error "--upper" $p "${mp[@]}" --upper nan
  expect_error "--upper|inf" $p "${mp[@]}" --upper inf
  expect_error "--upper must be > the nominal m = 1" $p "${mp[@]}" --upper 1
  expect_error "--upper must be > the nominal m = 2" $p "${mp[@]}" --upper 1.5 --set m=2
  expect_error "--xtol 0.01 is too fine .*--upper 1e\\+308" $p max-param --controller "$REAL" --param m --upper 1e308
  expect_error "--xtol .* is too fine" $p "${mp[@]}" --xtol 1e-320
  expect_error "the default --upper .*--set m=1e\\+308" $p "${mp[@]}" --set m=1e308
  expect_error "--global-evaluations 100 is more than --max-evaluations 60 \\(the default\\)" $p max-param --controller "$REAL" --param m --global-evaluations 100
  expect_error "max-param: .*not expected: 0.5 --lower" $p "${mp[@]}" --lower 0.5
  # min-param: the same flags with --lower instead of --upper
  expect_error "min-param: --param is required" $p min-param --controller "$REAL" "${small[@]}"
  expect_error "bogus" $p min-param --controller "$REAL" --param bogus "${small[@]}"
  bad_numbers number --xtol $p "${np[@]}"
  bad_numbers number --grid-step $p "${np[@]}"
  expect_error "--grid-step.*points" $p "${np[@]}" --grid-step 1e-9
  expect_error "--lower" $p "${np[@]}" --lower abc
  expect_error "--lower" $p "${np[@]}" --lower nan
  expect_error "--lower must be < the nominal m = 1" $p "${np[@]}" --lower 2
  expect_error "--lower 0: .*parameter m = 0" $p "${np[@]}" --lower 0
  expect_error "--lower -1: .*parameter m = -1" $p "${np[@]}" --lower -1
  expect_error "min-param: .*not expected: 5 --upper" $p "${np[@]}" --upper 5
  bad_sets m l $p "${np[@]}"
  bad_controller_files $p min-param --controller @FILE@ --param m "${small[@]}"
  expect_error "--theta0" $p "${mp[@]}" --theta0 abc
  expect_error "--theta0" $p "${mp[@]}" --theta0 nan
  expect_error "--theta0" $p "${mp[@]}" --theta0 inf
  bad_sets m l $p "${mp[@]}"
  bad_controller_files $p max-param --controller @FILE@ --param m "${small[@]}"
  # min-gamma (--out given: nothing may be written for bad input)
  expect_error "--scheme" $p "${mg[@]}" --scheme bogus
  expect_error "--scheme|adc|vg-robust" $p "${mg[@]}" --scheme vg-standard
  expect_error "--method" $p "${mg[@]}" --method bogus
  bad_numbers integer --controllers $p min-gamma --trials 1 --required 1 --threads 1 --quiet --result @OUT@/mg.json
  bad_numbers integer --trials $p min-gamma --controllers 1 --required 1 --threads 1 --quiet --result @OUT@/mg.json
  bad_numbers integer --required $p min-gamma --controllers 1 --trials 1 --threads 1 --quiet --result @OUT@/mg.json
  expect_error "--required" $p min-gamma --controllers 1 --trials 1 --threads 1 --quiet --result @OUT@/mg.json --required 2
  expect_error "--controllers" $p min-gamma --trials 1 --required 1 --threads 1 --quiet --result @OUT@/mg.json --controllers 99999999
  bad_numbers number --gamma-lo $p "${mg[@]}"
  bad_numbers number --gamma-hi $p "${mg[@]}"
  expect_error "--gamma-lo 2 must be < --gamma-hi 1" $p "${mg[@]}" --gamma-lo 2 --gamma-hi 1
  expect_error "--gamma-lo 1e-320|--gamma-lo 9.99989e-321" $p "${mg[@]}" --gamma-lo 1e-320
  expect_error "--global-evaluations 5 is more than --max-evaluations 3" $p "${mg[@]}" --max-evaluations 3 --global-evaluations 5
  expect_error "--setting eta is given twice" $p "${mg[@]}" --setting eta=1 --setting eta=2
  bad_sets m l $p "${mg[@]}"
  expect_error "--setting.*unknown.*bogus" $p "${mg[@]}" --setting bogus=1
  expect_error "--setting sigma_w.*not a number" $p "${mg[@]}" --setting sigma_w=abc
  expect_error "--setting charge_noise.*true or false" $p "${mg[@]}" --setting charge_noise=1
  # each search refuses the flags it does not read: CLI11's error, naming the subcommand
  expect_error "max-param: .*not expected: eta=1 --setting" $p "${mp[@]}" --setting eta=1
  expect_error "table1: .*not expected: mu=0.5 --set" $p "${t1[@]}" --set mu=0.5
  expect_error "min-gamma: .*not expected: 0.1 --grid-step" $p "${mg[@]}" --grid-step 0.1
  expect_error "table1: .*not expected: max-param" $p "${t1[@]}" max-param
  expect_error "--xtol is not used by --method sweep" $p "${mg[@]}" --method sweep --xtol 0.1
  expect_error "--out" $p "${mg[@]}" --out @OUT@
  # the old form --search NAME (anywhere, or --search=NAME): the same search, the same rules
  expect_error "max-param: .*not expected: eta=1 --setting" $p --controller "$REAL" --search max-param --param m "${small[@]}" --setting eta=1
  expect_error "table1: .*not expected: mu=0.5 --set" $p --search=table1 "${t1[@]:1}" --set mu=0.5
  expect_error "--xtol is not used by --method sweep" $p --search min-gamma "${mg[@]:1}" --method sweep --xtol 0.1
  expect_error "max-param: --param is required" $p --search max-param --controller "$REAL" "${small[@]}"
  # table1
  expect_error "--setting.*unknown.*bogus" $p "${t1[@]}" --setting bogus=1
  expect_error "kappa" $p "${t1[@]}" --setting kappa=0
  bad_numbers integer --controllers $p table1 --trials 1 --threads 1 --quiet --result @OUT@/t1.json "${small[@]}"
  bad_numbers integer --trials $p table1 --controllers 1 --threads 1 --quiet --result @OUT@/t1.json "${small[@]}"
  expect_error "--xtol" $p "${t1[@]}" --xtol 0
  # units: --resume and --shard keep them beside --result
  expect_error "--resume requires --result|--result" $p table1 --controllers 1 --trials 1 --quiet --resume
  expect_error "--shard requires --result|--result" $p table1 --controllers 1 --trials 1 --quiet --shard 0/2
  expect_error "--shard expects K/N" $p "${t1[@]}" --shard 5/2
  expect_error "min-gamma: .*--shard" $p "${mg[@]}" --shard 0/2
  expect_error "--resume requires --result|--result" $p "${mp[@]}" --resume
  # map: groups of controllers over two parameters
  local g1="$F/real" map=(map --out @OUT@ --quiet)
  expect_error "map: --group is required" $p "${map[@]}" --x m=1:2:3 --y mu=0:1:2
  expect_error "map: --x is required" $p "${map[@]}" --group a="$g1" --y mu=0:1:2
  expect_error "--x bogus=1: .*unknown parameter 'bogus'" $p "${map[@]}" --group a="$g1" --x bogus=1:2:3 --y mu=0:1:2
  expect_error "--x m: the range is reversed" $p "${map[@]}" --group a="$g1" --x m=3:1:3 --y mu=0:1:2
  expect_error "--y mu: no values" $p "${map[@]}" --group a="$g1" --x m=1:2:3 --y mu=
  expect_error "--x m: N must be >= 1" $p "${map[@]}" --group a="$g1" --x m=1:2:0 --y mu=0:1:2
  expect_error "--y m: --x varies m too" $p "${map[@]}" --group a="$g1" --x m=1:2:3 --y m=0:1:2
  expect_error "--set m=2 conflicts with --x m" $p "${map[@]}" --group a="$g1" --x m=1:2:3 --y mu=0:1:2 --set m=2
  expect_error "--xtol is not used with --no-boundary" $p "${map[@]}" --group a="$g1" --x m=1:2:3 --y mu=0:1:2 --no-boundary --xtol 0.1
  expect_error "--theta0 is not used with --no-boundary and --tests" $p "${map[@]}" --group a="$g1" --x m=1:2:3 --y mu=0:1:2 --no-boundary --tests 2 --theta0 1
  expect_error "--global-evaluations 9 is more than --max-evaluations 3" $p "${map[@]}" --group a="$g1" --x m=1:2:3 --y mu=0:1:2 --max-evaluations 3 --global-evaluations 9
  expect_error "--x: its largest value.* must be > the nominal m = 1" $p "${map[@]}" --group a="$g1" --x m=0.2:0.8:3 --y mu=0:1:2
  expect_error "--group a is given twice" $p "${map[@]}" --group a="$g1" --group a="$g1" --x m=1:2:3 --y mu=0:1:2
  expect_error "--group a: no controller-<k>.json" $p "${map[@]}" --group a=@OUT@ --x m=1:2:3 --y mu=0:1:2
  expect_error "--group.*NAME=VALUE" $p "${map[@]}" --group "$g1" --x m=1:2:3 --y mu=0:1:2
  if [ -f "$F/cart/controller-0.json" ] ||
     "$bin/cartpole_swingup" --scheme vg-standard --controllers 1 --trials 1 --threads 1 --quiet \
       --out "$F/cart" > /dev/null 2>&1; then
    expect_error "a controller of task cart_pole_swing_up, not pendulum_swing_up" $p "${map[@]}" \
      --group a="$g1" --group b="$F/cart" --x m=1:2:3 --y mu=0:1:2
  else
    fail "cartpole_swingup could not make a controller file to test with"
  fi
}

start=$SECONDS
for prog in "${programs[@]}"; do
  if [ ! -x "$bin/$prog" ]; then
    fail "no program $bin/$prog"
    continue
  fi
  case $prog in
    linear_hinf) test_linear_hinf ;;
    pendulum_swingup) test_pendulum_swingup ;;
    cartpole_swingup) test_cartpole_swingup ;;
    evaluate) test_evaluate ;;
    robustness_search) test_robustness_search ;;
    evaluate_grid) test_evaluate_grid ;;
    *) fail "unknown program $prog" ;;
  esac
done
echo "${programs[*]}: $cases cases, $failures failed ($((SECONDS - start)) s)"
[ "$failures" -eq 0 ]
