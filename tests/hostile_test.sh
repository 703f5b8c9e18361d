#!/usr/bin/env bash
# Hostile environments for the five programs: what docs/RELIABILITY.md promises about paths,
# folders, memory, early refusal, silently ignored input, signals and error messages. Every
# thing the programs are pointed at lives in a scratch folder (FIFOs by mkfifo, symlinks by
# ln -s, device nodes by mknod as root); the real /dev is only read (/dev/zero) or written
# (/dev/full), never replaced.
#
#   paths    evaluate --trace and robustness_search --result at a FIFO, a symlink, a device node,
#            a folder, the controller itself (also through a hard link or a symlink): exit 2, one
#            error line, the thing left as it was; a regular --trace file is replaced by the CSV;
#            --out at a regular file or a symlink to one: exit 2; stdout at /dev/full: exit 1
#            with one line naming standard output.
#   folders  a run folder holding an earlier run is refused without --replace (nothing changed)
#            and cleaned of that run's files only with it; .rrl-run.json records the state; a
#            refused run leaves no folder behind; a folder in use by another run is refused; a
#            failed write (ulimit -f) leaves no result files and the state "failed".
#   memory   a run too large for memory is refused up front (exit 2, no folder left); controller
#            input that is a device, a folder or over 256 MiB is refused fast; a FIFO is read.
#   early    output paths that cannot be written (/proc, a read-only folder) and settings the
#            controller loader would reject are refused before the work, within seconds.
#   silent   flags the mode does not use are refused, not ignored; seeds out of range (also
#            S+K-1) are refused, 2^64-1 is kept exactly; a controller file missing a plant
#            parameter or with a duplicate key is refused.
#   signals  SIGINT and SIGTERM during linear_hinf, min-gamma, table1 and evaluate --tests: exit
#            130, "interrupted" on stderr, what finished kept and marked "interrupted": true,
#            every file present complete (linear_hinf stopped before a learner finished keeps
#            nothing and removes the folder it made); a max-param search over a huge range is not
#            an error.
#   errors   error lines stay one line (a newline in a path is escaped), numbers with spaces,
#            underflow and overflow are refused with the right words, range errors are short,
#            no line leaks "std::", "bad_alloc", "json.exception", "CLI::" or "nlohmann".
#
# Checked in every case: the program ends within the time allowed (timeout), writes nothing into
# its working folder, and no line of stderr contains those internal names.
#
# usage: hostile_test.sh BIN_DIR {paths|folders|memory|early|silent|signals|errors|all}
# Runs as root (mknod cases run, read-only-folder cases are skipped) and as a normal user (the
# other way round). Needs /usr/bin/python3 (JSON checks and edits), mkfifo, timeout and
# env --default-signal (coreutils 8.31 or later).
# Environment: HOSTILE_TIMEOUT (s, default 120) bounds every run, HOSTILE_FAST (s, default 5) is
# what "refused up front" may take.
set -uo pipefail

# Further classes live one to a file in tests/hostile/CLASS.sh (sourced below), each defining
# class_CLASS with the helpers of this file.
here=$(cd "$(dirname "$0")" && pwd)
classes_all=(paths folders memory early silent signals errors)
for f in "$here"/hostile/*.sh; do
  [ -e "$f" ] && classes_all+=("$(basename "$f" .sh)")
done
if [ $# -ne 2 ]; then
  echo "usage: $0 BIN_DIR {$(IFS='|'; echo "${classes_all[*]}")|all}" >&2
  exit 64
fi
bin=$(cd "$1" && pwd) || exit 64
classes=()
if [ "$2" = all ]; then
  classes=("${classes_all[@]}")
else
  for c in "${classes_all[@]}"; do [ "$c" = "$2" ] && classes=("$2"); done
fi
if [ ${#classes[@]} -eq 0 ]; then
  echo "$0: unknown class '$2' (${classes_all[*]} or all)" >&2
  exit 64
fi
python=/usr/bin/python3
[ -x "$python" ] || python=$(command -v python3) || {
  echo "$0: python3 is needed" >&2
  exit 64
}

run_timeout=${HOSTILE_TIMEOUT:-120}  # every run is killed after this
fast_limit=${HOSTILE_FAST:-5}        # "up front": the refusal comes within this many seconds
fast_timeout=30                      # runs that must be fast are killed after this
is_root=0
[ "$(id -u)" -eq 0 ] && is_root=1
asan=0
grep -q __asan_init "$bin/cartpole_swingup" 2> /dev/null && asan=1
# A cap on the address space of runs that an old program might let grow without bound
# (reading /dev/zero, 100000 cart-pole controllers): the machine's memory, so that the
# programs' own limit (half of the smallest of memory and the limits) is not changed by it.
# Not under AddressSanitizer, which reserves terabytes of address space.
mem_kb=$(awk '/^MemTotal:/ {print $2}' /proc/meminfo 2> /dev/null)
# evaluate reading its input needs far less: 4 GB is plenty for a reader bounded at 256 MiB.
safety_cap="" read_cap=""
[ "$asan" = 0 ] && [ -n "$mem_kb" ] && safety_cap="ulimit -v $mem_kb"
[ "$asan" = 0 ] && read_cap="ulimit -v 4000000"

scratch=$(mktemp -d "${TMPDIR:-/tmp}/hostile_test.XXXXXX") || exit 1
bg_pids=()
source "$(dirname "${BASH_SOURCE[0]}")/lib/refusal.sh"

cleanup() {
  local p
  for p in "${bg_pids[@]}"; do kill -9 "$p" 2> /dev/null; done
  chmod -R u+rwx "$scratch" 2> /dev/null
  rm -rf "$scratch"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

cases=0 failures=0 skips=0 n=0

# ---------------------------------------------------------------- helpers

now_us() { local t=${EPOCHREALTIME//[.,]/}; echo "${t#0}"; }

# begin DESCRIPTION: starts a case in a fresh folder $c_dir (the programs run in $c_dir/cwd).
begin() {
  n=$((n + 1))
  c_name="$class: $1"
  c_dir=$(printf '%s/%03d' "$scratch" "$n")
  mkdir -p "$c_dir/cwd"
  problems=() c_errline="" c_out=/dev/null c_err=/dev/null c_prog="" rc=""
}
problem() { problems+=("$*"); }

# finish: prints ok/FAIL for the case (with the last run's stderr on failure).
finish() {
  cases=$((cases + 1))
  if [ ${#problems[@]} -eq 0 ]; then
    local shown=${c_errline:0:200}
    echo "ok: $c_name${shown:+ -> $shown}"
  else
    failures=$((failures + 1))
    local p msg=""
    for p in "${problems[@]}"; do msg+="; $p"; done
    echo "FAIL: $c_name: ${msg#; }"
    if [ -s "$c_err" ]; then
      head -n 4 "$c_err" | cut -c1-300 | sed 's/^/    stderr: /'
    fi
    if [ "$c_out" != /dev/null ] && [ -f "$c_out" ] && [ -s "$c_out" ]; then
      head -c 300 "$c_out" | head -n 2 | awk '{print "    stdout: " $0}'
    fi
  fi
}
# skip_case REASON: the case does not apply here.
skip_case() {
  skips=$((skips + 1))
  echo "skip: $c_name ($*)"
}
# abort REASON: a setup step failed; the case fails.
abort() {
  problem "$*"
  finish
}

# after_run: the checks of every run (working folder untouched, no internal names on stderr).
after_run() {
  if [ -n "$(ls -A "$c_dir/cwd" 2> /dev/null)" ]; then
    problem "$c_prog left files in its working folder: $(ls -A "$c_dir/cwd" | head -n 3 | tr '\n' ' ')"
    rm -rf "$c_dir/cwd" && mkdir "$c_dir/cwd"
  fi
  local leak
  leak=$(grep -o -E 'std::|bad_alloc|json\.exception|CLI::|nlohmann' "$c_err" 2> /dev/null | head -n 1)
  [ -z "$leak" ] || problem "stderr leaks an internal name ('$leak')"
}

# run [-t SECONDS] [-o STDOUT] [-p SHELL_CODE] [-n NAME] PROGRAM ARG...
# Runs bin/PROGRAM in $c_dir/cwd with stdin from /dev/null, stdout into $c_dir/NAME.stdout (or
# STDOUT), stderr into $c_dir/NAME.stderr, under timeout SECONDS; SHELL_CODE (ulimit, trap) runs in
# the subshell first. Sets rc, c_out, c_err, c_prog and c_ms (wall time in ms).
run() {
  local t=$run_timeout out="" pre="" name=run
  while [ $# -gt 0 ]; do
    case $1 in
      -t) t=$2 && shift 2 ;;
      -o) out=$2 && shift 2 ;;
      -p) pre=$2 && shift 2 ;;
      -n) name=$2 && shift 2 ;;
      *) break ;;
    esac
  done
  c_prog=$1
  shift
  c_out=${out:-$c_dir/$name.stdout} c_err=$c_dir/$name.stderr
  run_command "$t" "$pre" "$bin/$c_prog" "$@"
}

# run_command SECONDS SHELL_CODE COMMAND ARG...: what `run` does once c_prog, c_out and c_err are
# set: COMMAND in $c_dir/cwd under timeout, SHELL_CODE first; sets rc and c_ms, then the checks
# of every run.
run_command() {
  local t=$1 pre=$2 start
  shift 2
  start=$(now_us)
  # (The outer subshell keeps bash's "Killed" notice, when timeout had to kill, off the output.)
  (
    (
      cd "$c_dir/cwd" || exit 99
      eval "$pre" || exit 98
      exec timeout -k 5 "$t" "$@"
    ) > "$c_out" 2> "$c_err" < /dev/null
    exit $?
  ) 2> /dev/null
  rc=$?
  c_ms=$((($(now_us) - start) / 1000))
  case $rc in
    124 | 137) problem "$c_prog did not end within $t s (killed)" ;;
    98) problem "could not set up the run ($pre)" ;;
  esac
  after_run
}

# start_bg [-n NAME] PROGRAM ARG...: starts bin/PROGRAM in the background (pid in $bg_pid) with
# SIGINT and SIGTERM at their defaults (a background job of a script would ignore SIGINT), not
# under timeout (timeout would pass a signal on twice: to the program and to its group).
start_bg() {
  local name=bg
  if [ "$1" = -n ]; then
    name=$2
    shift 2
  fi
  bg_prog=$1
  shift
  bg_out=$c_dir/$name.stdout bg_err=$c_dir/$name.stderr
  bg_start=$(now_us)
  (cd "$c_dir/cwd" && exec env --default-signal=INT,TERM "$bin/$bg_prog" "$@") \
    > "$bg_out" 2> "$bg_err" < /dev/null &
  bg_pid=$!
  bg_pids+=("$bg_pid")
}
alive() { kill -0 "$bg_pid" 2> /dev/null; }
# wait_until SECONDS COMMAND...: polls (every 0.1 s) until COMMAND succeeds (returns 0), the
# background run ends (1) or SECONDS pass (2).
wait_until() {
  local deadline=$(($(now_us) + $1 * 1000000))
  shift
  while :; do
    "$@" && return 0
    alive || {
      "$@" && return 0
      return 1
    }
    [ "$(now_us)" -ge "$deadline" ] && return 2
    sleep 0.1
  done
}
# wait_bg SECONDS: waits for the background run (killed after SECONDS); sets rc, c_out, c_err,
# c_prog, c_ms like run.
wait_bg() {
  wait_until "$1" false
  if [ $? -eq 2 ]; then
    problem "$bg_prog did not end within $1 s (killed)"
    kill -9 "$bg_pid" 2> /dev/null
  fi
  wait "$bg_pid" 2> /dev/null
  rc=$?
  forget_pid "$bg_pid"
  c_prog=$bg_prog c_out=$bg_out c_err=$bg_err c_ms=$((($(now_us) - bg_start) / 1000))
  after_run
}
forget_pid() {
  local p keep=()
  for p in "${bg_pids[@]}"; do [ "$p" = "$1" ] || keep+=("$p"); done
  bg_pids=("${keep[@]}")
}
stderr_has() { grep -q -E "$1" "$bg_err" 2> /dev/null; }

# ---- checks on the last run

expect_rc() {
  local want
  for want in "$@"; do [ "$rc" = "$want" ] && return 0; done
  problem "exit code $rc, expected ${*// / or }"
  return 1
}
# expect_error PATTERN [ANTI]: stderr is exactly one line "PROGRAM: error: ...", matching the
# extended regex PATTERN and not ANTI (case-insensitive).
expect_error() {
  local error_line=""
  error_line_problems "$c_prog" "$1" "$c_err" "${2:-}"
  c_errline=$error_line
}
expect_no_stdout() {
  [ ! -s "$c_out" ] || problem "wrote to stdout: $(head -c 120 "$c_out" | tr '\n' ' ')"
}
# expect_refusal PATTERN [ANTI]: exit 2, one error line (PATTERN, not ANTI), nothing on stdout.
expect_refusal() {
  expect_rc 2
  expect_error "$@"
  expect_no_stdout
}
# expect_fast: the run took at most $fast_limit seconds.
expect_fast() {
  [ "$c_ms" -le $((fast_limit * 1000)) ] ||
    problem "took $((c_ms / 1000)).$((c_ms % 1000 / 100)) s: a refusal must come before the work (within $fast_limit s)"
}
# files_in DIR: the names in DIR, hidden ones too (in the array $names).
files_in() {
  local f
  names=()
  shopt -s nullglob dotglob
  for f in "$1"/*; do names+=("${f##*/}"); done
  shopt -u nullglob dotglob
}
expect_line_shorter_than() {
  [ -z "$c_errline" ] || [ ${#c_errline} -lt "$1" ] ||
    problem "the error line is ${#c_errline} characters long (must be under $1)"
}
# jcheck FILE EXPR: FILE parses as JSON and the Python expression EXPR (of j) is true.
jcheck() {
  local msg
  msg=$("$python" "$scratch/tool.py" check "$1" "$2" 2>&1) || {
    problem "${msg:-$1: check failed}"
    return 1
  }
}
# complete DIR: every file in DIR is complete, no temporary files (tests/files_complete.py).
complete() {
  local msg
  msg=$("$python" "$here/files_complete.py" "$1" 2>&1) || problem "$msg"
}
# snapshot DIR: a listing of everything in DIR with types, sizes and checksums.
snapshot() {
  (
    cd "$1" || exit 1
    find . -mindepth 1 -printf '%y %P %s %l\n' | LC_ALL=C sort
    find . -type f -print0 | LC_ALL=C sort -z | xargs -0r sha256sum
  )
}
# absent PATH: nothing exists at PATH.
expect_absent() {
  [ ! -e "$1" ] && [ ! -L "$1" ] || problem "${1#"$c_dir"/} was left behind"
}

# Python helpers: JSON checks, complete-file checks, controller edits.
cat > "$scratch/tool.py" << 'PY'
import json, os, sys
def load(path):
    with open(path, "rb") as f:
        return json.loads(f.read().decode("utf-8"))
mode = sys.argv[1]
if mode == "check":  # check FILE EXPR
    path, expr = sys.argv[2], sys.argv[3]
    name = os.path.basename(path)
    try:
        j = load(path)
    except Exception as e:
        print(f"{name}: not JSON ({e})"); sys.exit(1)
    try:
        ok = eval(expr, {"j": j})
    except Exception as e:
        print(f"{name}: {expr}: {type(e).__name__}: {e}"); sys.exit(1)
    if not ok:
        print(f"{name}: not {expr}"); sys.exit(1)
elif mode == "edit":  # edit IN OUT KIND
    src, dst, kind = sys.argv[2:5]
    text = open(src).read()
    j = json.loads(text)
    if kind == "no_m":
        del j["parameters"]["m"]
        text = json.dumps(j)
    elif kind == "dup_seed":
        assert '"seed":' in text
        text = text.replace('"seed":', '"seed": 5, "seed":', 1)
    elif kind == "dup_parameters":
        assert '"parameters":' in text
        text = text.replace('"parameters":', '"parameters": {"m": 1.0}, "parameters":', 1)
    elif kind == "parameters_string":
        j["parameters"] = "heavy"
        text = json.dumps(j)
    else:
        sys.exit(f"unknown edit {kind}")
    open(dst, "w").write(text)
PY

# The real controller, made once when first needed: $CTRL.
CTRL="" ctrl_state=""
make_controller() {
  [ "$ctrl_state" = ok ] && return 0
  [ "$ctrl_state" = failed ] && return 1
  ctrl_state=failed
  local d=$scratch/real
  mkdir -p "$d/cwd"
  if ! (cd "$d/cwd" && timeout -k 5 "$run_timeout" "$bin/pendulum_swingup" --scheme vg-robust \
    --controllers 1 --trials 2 --threads 1 --quiet --out "$d/run") > "$d/log" 2>&1 ||
    [ ! -s "$d/run/controller-0.json" ]; then
    echo "FAIL: setup: pendulum_swingup could not make a controller file to test with:"
    sed 's/^/    /' "$d/log"
    failures=$((failures + 1))
    return 1
  fi
  CTRL=$d/run/controller-0.json
  ctrl_state=ok
}
# controller_copy [EDIT]: a private copy of the controller in the case folder ($C), optionally
# edited (tool.py edit KIND); aborts the case (return 1) if there is none.
controller_copy() {
  make_controller || {
    abort "no controller file to test with"
    return 1
  }
  C=$c_dir/controller.json
  if [ -n "${1:-}" ]; then
    "$python" "$scratch/tool.py" edit "$CTRL" "$C" "$1" || {
      abort "could not edit the controller ($1)"
      return 1
    }
  else
    cp "$CTRL" "$C"
  fi
}
controller_unchanged() {
  cmp -s "$CTRL" "$C" || problem "the controller file was changed"
}

# Patterns: how an error line names a path that is not a regular file, or an input reused as output.
kind_words='regular|symlink|symbolic|link|fifo|pipe|folder|directory|device|special|socket'
same_words='same|controller|input|link|regular'
unknown_flag='not expected|unknown option|extra'  # a parse error: the flag is not implemented

SWING=(--scheme vg-robust --controllers 1 --trials 1 --threads 1 --quiet)
SMALL=(--max-evaluations 2 --global-evaluations 1)
MINGAMMA=(--search min-gamma --scheme vg-robust --controllers 1 --trials 1 --required 1 --threads 1
  --quiet "${SMALL[@]}")
TABLE1=(--search table1 --controllers 1 --trials 1 --threads 1 --quiet "${SMALL[@]}")

# ---------------------------------------------------------------- paths

# make_target KIND PATH: puts at PATH what KIND names (fifo, symlink to a scratch file, device
# node, empty folder, the controller $C itself, a hard link or a symlink to it); status 1 (the
# case skipped) where that cannot be made here.
make_target() {
  case $1 in
    fifo) mkfifo "$2" ;;
    symlink)
      printf 'keep me\n' > "$c_dir/target.txt"
      ln -s "$c_dir/target.txt" "$2"
      ;;
    device)
      if [ $is_root = 0 ]; then
        skip_case "needs root for mknod"
        return 1
      fi
      if ! mknod "$2" c 1 3 2> /dev/null; then
        skip_case "mknod is not permitted here"
        return 1
      fi
      ;;
    folder) mkdir "$2" ;;
    hardlink) ln "$C" "$2" ;;
    symlink_to_controller) ln -s "$C" "$2" ;;
  esac
}
# target_unchanged KIND PATH: what make_target put at PATH is still there, as it was.
target_unchanged() {
  case $1 in
    fifo) [ -p "$2" ] || problem "$2 is no longer a FIFO" ;;
    symlink)
      [ -L "$2" ] || problem "$2 is no longer a symlink"
      [ "$(cat "$c_dir/target.txt")" = "keep me" ] || problem "the symlink's target was changed"
      ;;
    device) [ -c "$2" ] || problem "the device node was replaced" ;;
    folder) [ -d "$2" ] && [ -z "$(ls -A "$2")" ] || problem "the folder was changed" ;;
    hardlink) [ "$2" -ef "$C" ] || problem "$2 is no longer a hard link to the controller" ;;
    symlink_to_controller) [ -L "$2" ] || problem "$2 is no longer a symlink" ;;
  esac
}

# trace_case DESCRIPTION KIND: evaluate --trace T with T made by KIND; refused, T as it was.
trace_case() {
  local kind=$2
  begin "$1"
  controller_copy || return
  local t=$c_dir/T
  if [ "$kind" = self ]; then
    t=$C
  else
    make_target "$kind" "$t" || return
  fi
  run -t $fast_timeout evaluate --controller "$C" --trace "$t"
  expect_refusal "$kind_words|$same_words|--trace"
  controller_unchanged
  target_unchanged "$kind" "$t"
  finish
}

# result_case DESCRIPTION KIND: robustness_search min-gamma --result R, R made by KIND.
result_case() {
  local kind=$2
  begin "$1"
  local r=$c_dir/R
  make_target "$kind" "$r" || return
  run -t $fast_timeout robustness_search "${MINGAMMA[@]}" --result "$r"
  expect_refusal "$kind_words|--result" "$unknown_flag"
  expect_fast
  target_unchanged "$kind" "$r"
  finish
}

# out_file_case DESCRIPTION KIND: pendulum_swingup --out at a regular file or a symlink to one.
out_file_case() {
  begin "$1"
  local d=$c_dir/D
  printf 'keep me\n' > "$c_dir/file.txt"
  if [ "$2" = file ]; then
    d=$c_dir/file.txt
  else
    ln -s "$c_dir/file.txt" "$d"
  fi
  run pendulum_swingup "${SWING[@]}" --out "$d"
  expect_refusal "folder|directory|$kind_words|exists|file"
  [ "$(cat "$c_dir/file.txt")" = "keep me" ] || problem "the file was changed"
  [ "$2" = file ] || [ -L "$d" ] || problem "the symlink was replaced"
  finish
}

# full_case DESCRIPTION PROGRAM ARG...: stdout at /dev/full: exit 1, one line naming stdout.
full_case() {
  begin "$1"
  shift
  if [ ! -c /dev/full ]; then
    skip_case "no /dev/full"
    return
  fi
  controller_copy || return
  local args=() a
  for a in "$@"; do args+=("${a//@C@/$C}"); done
  run -o /dev/full "${args[@]}"
  expect_rc 1
  expect_error "standard output|stdout"
  finish
}

class_paths() {
  trace_case "evaluate --trace at a FIFO: exit 2, no hang, still a FIFO" fifo
  trace_case "evaluate --trace at a symlink: exit 2, symlink and target unchanged" symlink
  trace_case "evaluate --trace at a character device (mknod): exit 2, still a device" device
  trace_case "evaluate --trace at a folder: exit 2, folder unchanged" folder
  trace_case "evaluate --trace at the controller file itself: exit 2, controller unchanged" self
  trace_case "evaluate --trace at a hard link to the controller: exit 2, controller unchanged" hardlink
  trace_case "evaluate --trace at a symlink to the controller: exit 2, controller unchanged" \
    symlink_to_controller

  begin "evaluate --trace at an existing regular file: exit 0, replaced by the CSV"
  if controller_copy; then
    local t=$c_dir/trace.csv
    printf 'old content\n' > "$t"
    run evaluate --controller "$C" --trace "$t"
    expect_rc 0
    [ -f "$t" ] && [ ! -L "$t" ] || problem "the trace is not a regular file"
    [[ "$(head -n 1 "$t")" == t,* ]] || problem "the trace's first line does not start with 't,'"
    jcheck "$c_out" '"t_up" in j'
    finish
  fi

  result_case "robustness_search --result at a FIFO: exit 2 up front, still a FIFO" fifo
  result_case "robustness_search --result at a symlink: exit 2 up front, unchanged" symlink
  result_case "robustness_search --result at a folder: exit 2 up front, unchanged" folder

  out_file_case "pendulum_swingup --out at a regular file: exit 2, file unchanged" file
  out_file_case "pendulum_swingup --out at a symlink to a regular file: exit 2, unchanged" symlink

  full_case "evaluate > /dev/full: exit 1, one line naming standard output" \
    evaluate --controller @C@
  full_case "robustness_search max-param > /dev/full: exit 1, one line naming standard output" \
    robustness_search --search max-param --controller @C@ --param m "${SMALL[@]}"
}

# ---------------------------------------------------------------- folders

# setup_run PROGRAM ARG...: a run the case builds on; false (and the case aborted) if it failed.
setup_run() {
  run -n setup "$@"
  if [ "$rc" != 0 ]; then
    abort "the setup run ($1) failed with exit code $rc: $(head -n 1 "$c_err")"
    return 1
  fi
}

class_folders() {
  local d before after

  begin "a second pendulum_swingup into a folder holding a run: exit 2 naming --replace, nothing changed"
  d=$c_dir/D
  if setup_run pendulum_swingup --scheme vg-robust --controllers 2 --trials 1 --threads 1 --quiet --out "$d"; then
    printf 'my notes\n' > "$d/notes.txt"
    before=$(snapshot "$d")
    run pendulum_swingup "${SWING[@]}" --out "$d"
    expect_refusal "--replace"
    after=$(snapshot "$d")
    [ "$before" = "$after" ] ||
      problem "the folder changed: $(diff <(echo "$before") <(echo "$after") | grep '^[<>]' | head -n 3 | tr '\n' ' ')"
    finish
  fi

  begin "the same second run with --replace: exit 0, only the earlier run's files replaced"
  d=$c_dir/D
  if setup_run pendulum_swingup --scheme vg-robust --controllers 2 --trials 1 --threads 1 --quiet --out "$d"; then
    printf 'my notes\n' > "$d/notes.txt"
    run pendulum_swingup "${SWING[@]}" --out "$d" --replace
    expect_rc 0
    [ -f "$d/controller-0.json" ] || problem "no controller-0.json"
    [ ! -e "$d/controller-1.json" ] || problem "the earlier run's controller-1.json is still there"
    jcheck "$d/summary.json" 'j["controllers"] == 1'
    [ "$(cat "$d/notes.txt" 2> /dev/null)" = "my notes" ] || problem "notes.txt was changed or removed"
    finish
  fi

  begin "a run into a folder holding only a foreign file (notes.txt): exit 0, the file left alone"
  d=$c_dir/D
  mkdir "$d" && printf 'my notes\n' > "$d/notes.txt"
  run pendulum_swingup "${SWING[@]}" --out "$d"
  expect_rc 0
  [ -f "$d/controller-0.json" ] || problem "no controller-0.json"
  [ "$(cat "$d/notes.txt" 2> /dev/null)" = "my notes" ] || problem "notes.txt was changed or removed"
  finish

  begin "a run records itself: D/.rrl-run.json is JSON with \"state\": \"complete\""
  d=$c_dir/D
  run pendulum_swingup "${SWING[@]}" --out "$d"
  expect_rc 0
  if [ -f "$d/.rrl-run.json" ]; then
    jcheck "$d/.rrl-run.json" 'j["state"] == "complete"'
  else
    problem "no .rrl-run.json"
  fi
  finish

  begin "a refused run (--setting bogus=1) into a fresh folder leaves no folder"
  run pendulum_swingup "${SWING[@]}" --setting bogus=1 --out "$c_dir/D"
  expect_refusal "bogus"
  expect_absent "$c_dir/D"
  finish

  begin "a refused run (--trials 0) into a fresh folder leaves no folder"
  run pendulum_swingup --scheme vg-robust --controllers 1 --threads 1 --quiet --trials 0 --out "$c_dir/D"
  expect_refusal "--trials"
  expect_absent "$c_dir/D"
  finish

  begin "a refused run (--trials 0) into an existing empty folder leaves it empty"
  mkdir "$c_dir/D"
  run pendulum_swingup --scheme vg-robust --controllers 1 --threads 1 --quiet --trials 0 --out "$c_dir/D"
  expect_refusal "--trials"
  [ -d "$c_dir/D" ] && [ -z "$(ls -A "$c_dir/D")" ] || problem "the folder is not empty (or gone)"
  finish

  begin "two runs into one folder at once: the second exits 2 (folder in use), the first completes"
  d=$c_dir/D
  start_bg -n first pendulum_swingup --scheme vg-robust --controllers 4 --trials 1000 --threads 1 \
    --quiet --out "$d"
  wait_until "$fast_limit" test -e "$d/.rrl-run.json"
  case $? in
    1) problem "the first run ended before .rrl-run.json appeared" ;;
    2) problem "no .rrl-run.json $fast_limit s into the first run" ;;
  esac
  if alive; then
    run -n second pendulum_swingup "${SWING[@]}" --out "$d"
    alive || problem "the first run ended before the second did: the runs may not have overlapped"
    expect_refusal "in use|another run|locked|lock"
  fi
  wait_bg "$run_timeout"
  expect_rc 0
  local k
  for k in 0 1 2 3; do
    jcheck "$d/controller-$k.json" 'j["seed"] == '$((1 + k))
  done
  jcheck "$d/summary.json" 'j["controllers"] == 4'
  complete "$d"
  finish

  # 3 blocks of 1024 bytes: the record .rrl-run.json (about 1.2 KB with its provenance and
  # settings) fits, the result files do not all fit (summary.json, controller files), and a
  # run whose write fails removes the ones it wrote. D exists before the run, so the run must
  # not remove it and its record must stay, saying "failed" (a folder the run created itself
  # would be removed when it fails before writing any result).
  local xfsz="trap '' XFSZ; ulimit -f 3"
  begin "linear_hinf with writes failing (ulimit -f 3): exit 1, no result files, state \"failed\""
  d=$c_dir/D
  mkdir "$d"
  run -p "$xfsz" linear_hinf --trials 5 --out "$d"
  expect_rc 1
  expect_error "too large|\.csv|\.json|file"
  local f
  for f in adc.csv value_gradient.csv summary.json; do [ ! -e "$d/$f" ] || problem "$f was left"; done
  files_in "$d"
  for f in "${names[@]}"; do
    case $f in adc.csv | value_gradient.csv | summary.json | .rrl-run.json) ;; *) problem "$f was left" ;; esac
  done
  if [ -f "$d/.rrl-run.json" ]; then jcheck "$d/.rrl-run.json" 'j["state"] == "failed"'; else problem "no .rrl-run.json"; fi
  finish

  begin "pendulum_swingup with writes failing (ulimit -f 3): exit 1, no result files, state \"failed\""
  d=$c_dir/D
  mkdir "$d"
  run -p "$xfsz" pendulum_swingup --scheme vg-robust --controllers 2 --trials 2 --threads 1 --quiet --out "$d"
  expect_rc 1
  expect_error "too large|\.csv|\.json|file"
  files_in "$d"
  for f in "${names[@]}"; do [ "$f" = .rrl-run.json ] || problem "$f was left"; done
  if [ -f "$d/.rrl-run.json" ]; then jcheck "$d/.rrl-run.json" 'j["state"] == "failed"'; else problem "no .rrl-run.json"; fi
  finish

  begin "a second linear_hinf into a used folder without --replace: exit 2, nothing changed"
  d=$c_dir/D
  if setup_run linear_hinf --trials 5 --out "$d"; then
    before=$(snapshot "$d")
    run linear_hinf --trials 5 --seed 2 --out "$d"
    expect_refusal "--replace|earlier|holds|already"
    [ "$before" = "$(snapshot "$d")" ] || problem "the folder changed"
    finish
  fi
}

# ---------------------------------------------------------------- memory

class_memory() {
  begin "cartpole_swingup --controllers 100000: exit 2 up front naming the memory, no folder"
  run -t $fast_timeout -p "$safety_cap" cartpole_swingup --scheme vg-robust --controllers 100000 \
    --trials 1 --threads 1 --quiet --out "$c_dir/D"
  expect_refusal "memory|[0-9] *[GMK]i?B"
  expect_fast
  expect_absent "$c_dir/D"
  finish

  # A cart-pole controller takes about 1 MB (measured: 40 controllers, 41 MB resident): 4000 of
  # them are far more than half of a 2 GB address space (200 would fit, about 200 MB).
  begin "cartpole_swingup --controllers 4000 under ulimit -v 2000000: exit 2 up front, no folder"
  if [ $asan = 1 ]; then
    skip_case "AddressSanitizer build: ulimit -v does not apply"
  else
    run -t $fast_timeout -p "ulimit -v 2000000" cartpole_swingup --scheme vg-robust --controllers 4000 \
      --trials 1 --threads 1 --quiet --out "$c_dir/D"
    expect_refusal "memory|[0-9] *[GMK]i?B"
    expect_fast
    expect_absent "$c_dir/D"
    finish
  fi

  begin "evaluate --controller /dev/zero: exit 2 fast, naming a device / not a regular file"
  run -t $fast_timeout -p "$read_cap" evaluate --controller /dev/zero
  expect_refusal "/dev/zero.*(device|regular)|(device|regular).*/dev/zero"
  expect_fast
  finish

  begin "evaluate --controller a sparse 300 MiB file: exit 2 fast, naming the size limit in MiB"
  truncate -s 300M "$c_dir/huge.json"
  run -t $fast_timeout -p "$read_cap" evaluate --controller "$c_dir/huge.json"
  expect_refusal "MiB"
  expect_fast
  finish

  begin "evaluate --controller a folder: exit 2, saying folder or directory (not JSON)"
  mkdir "$c_dir/F"
  run -t $fast_timeout evaluate --controller "$c_dir/F"
  expect_refusal "folder|directory" "json"
  expect_fast
  finish

  begin "evaluate --controller a FIFO fed by cat: exit 0 (pipes are read)"
  if controller_copy; then
    mkfifo "$c_dir/pipe"
    cat "$C" > "$c_dir/pipe" &
    local cat_pid=$!
    bg_pids+=("$cat_pid")
    run -t $fast_timeout evaluate --controller "$c_dir/pipe"
    expect_rc 0
    jcheck "$c_out" '"t_up" in j'
    kill "$cat_pid" 2> /dev/null
    wait "$cat_pid" 2> /dev/null
    forget_pid "$cat_pid"
    finish
  fi
}

# ---------------------------------------------------------------- early

class_early() {
  local p
  for p in "/proc/rrl-test-$$" /proc/self/rrl; do
    begin "pendulum_swingup --out $p: exit 2 up front, nothing on stdout"
    run -t $fast_timeout pendulum_swingup --scheme vg-robust --controllers 1 --trials 5000 --threads 1 \
      --quiet --out "$p"
    expect_refusal "proc|folder|directory|create|writ"
    expect_fast
    finish
  done

  # A folder with mode 500 (root may write into it anyway).
  local ro_cases=(
    "pendulum_swingup --out a read-only folder (mode 500): exit 2 up front"
    "linear_hinf --out a read-only folder (mode 500): exit 2 up front"
    "robustness_search min-gamma --result in a read-only folder (mode 500): exit 2 up front"
    "evaluate --trace in a read-only folder (mode 500): exit 2 up front")
  local i
  for i in 0 1 2 3; do
    begin "${ro_cases[$i]}"
    if [ $is_root = 1 ]; then
      skip_case "root writes into a mode-500 folder"
      continue
    fi
    local d=$c_dir/RO
    mkdir "$d" && chmod 500 "$d"
    case $i in
      0)
        run -t $fast_timeout pendulum_swingup --scheme vg-robust --controllers 1 --trials 5000 \
          --threads 1 --quiet --out "$d"
        ;;
      1) run -t $fast_timeout linear_hinf --trials 100000 --out "$d" ;;
      2)
        run -t $fast_timeout robustness_search --search min-gamma --scheme vg-robust --controllers 1 \
          --trials 2000 --required 1 --threads 1 --quiet "${SMALL[@]}" --result "$d/r.json"
        ;;
      3)
        controller_copy || continue
        run -t $fast_timeout evaluate --controller "$C" --trace "$d/t.csv"
        ;;
    esac
    expect_refusal "/RO([^[:alnum:]]|$)|permission|writ|read-only" "$unknown_flag"
    expect_fast
    [ -z "$(ls -A "$d")" ] || problem "files appeared in the read-only folder"
    chmod 700 "$d"
    finish
  done

  begin "robustness_search table1 --result /proc/x/table1.json: exit 2 up front"
  run -t $fast_timeout robustness_search --search table1 --controllers 1 --trials 2000 --threads 1 \
    --quiet --result /proc/x/table1.json
  expect_refusal "proc|folder|directory|create|writ|--result" "$unknown_flag"
  expect_fast
  finish

  begin "pendulum_swingup --setting kappa=1e300: exit 2 up front (the loader would reject it)"
  run -t $fast_timeout pendulum_swingup "${SWING[@]}" --setting kappa=1e300 --out "$c_dir/D"
  expect_refusal "kappa"
  expect_fast
  expect_absent "$c_dir/D"
  finish

  begin "pendulum_swingup --setting dt=1e-9: exit 2 up front (the loader would reject it)"
  run -t $fast_timeout pendulum_swingup "${SWING[@]}" --setting dt=1e-9 --out "$c_dir/D"
  expect_refusal "(^|[^[:alnum:]_])dt([^[:alnum:]_]|$)"
  expect_fast
  expect_absent "$c_dir/D"
  finish
}

# ---------------------------------------------------------------- silent

# refused DESCRIPTION PATTERN PROGRAM ARG...: exit 2 naming PATTERN; @C@ stands for a controller
# placeholders ARG...: ARG with @C@ a fresh controller copy (controller_copy), @G@ the folder of
# the real controller (a map's group) and @D@ the case's folder $c_dir/D, into the array $args;
# fails when the copy cannot be made.
placeholders() {
  local a group=""
  if [[ "$*" == *@C@* || "$*" == *@G@* ]]; then
    controller_copy || return
    group=$(dirname "$CTRL")
  fi
  args=()
  for a in "$@"; do
    a=${a//@C@/${C:-}}
    a=${a//@G@/$group}
    args+=("${a//@D@/$c_dir/D}")
  done
}

# copy, @D@ for a fresh folder (which must not be left behind).
refused() {
  local pattern=$2
  begin "$1"
  shift 2
  local args
  placeholders "$@" || return
  run -t $fast_timeout "${args[@]}"
  expect_refusal "$pattern"
  expect_absent "$c_dir/D"
  finish
}

class_silent() {
  refused "robustness_search table1 --set mu=0.5: exit 2 (table1 uses no --set)" "--set" \
    robustness_search "${TABLE1[@]}" --set mu=0.5
  refused "robustness_search table1 --set bogus=1: exit 2" "--set|bogus" \
    robustness_search "${TABLE1[@]}" --set bogus=1
  refused "robustness_search min-gamma --grid-step 0.1: exit 2" "--grid-step" \
    robustness_search "${MINGAMMA[@]}" --grid-step 0.1
  refused "robustness_search max-param --scheme adc: exit 2" "--scheme" \
    robustness_search --search max-param --controller @C@ --param m "${SMALL[@]}" --scheme adc
  refused "robustness_search min-gamma --method sweep --xtol 0.1: exit 2" "--xtol" \
    robustness_search "${MINGAMMA[@]}" --method sweep --gamma-lo 0.9 --xtol 0.1
  refused "pendulum_swingup --scheme vg-standard --gamma 0.5: exit 2" "--gamma|gamma" \
    pendulum_swingup --scheme vg-standard --controllers 1 --trials 1 --threads 1 --quiet --gamma 0.5 --out @D@
  refused "pendulum_swingup --scheme adc --input-gain exact: exit 2" "--input-gain|input.gain" \
    pendulum_swingup --scheme adc --controllers 1 --trials 1 --threads 1 --quiet --input-gain exact --out @D@
  refused "pendulum_swingup --seed 2^64: exit 2" "--seed|seed" \
    pendulum_swingup "${SWING[@]}" --seed 18446744073709551616 --out @D@
  refused "pendulum_swingup --seed 2^64-1 --controllers 2: exit 2 (the second seed overflows)" \
    "--seed|seed" pendulum_swingup --scheme vg-robust --controllers 2 --trials 1 --threads 1 \
    --quiet --seed 18446744073709551615 --out @D@

  begin "pendulum_swingup --seed 2^64-1 --controllers 1: exit 0, summary.json keeps the seed exactly"
  run pendulum_swingup "${SWING[@]}" --seed 18446744073709551615 --out "$c_dir/D"
  expect_rc 0
  jcheck "$c_dir/D/summary.json" 'type(j["seed"]) is int and j["seed"] == 18446744073709551615'
  finish

  local word='(^|[^[:alnum:]_])m([^[:alnum:]_]|$)'
  begin "evaluate a controller without the plant parameter m: exit 2 naming m"
  if controller_copy no_m; then
    run -t $fast_timeout evaluate --controller "$C"
    expect_refusal "param.*$word|$word.*param"
    finish
  fi
  begin "evaluate a controller with a duplicate key (\"seed\"): exit 2, 'duplicate'"
  if controller_copy dup_seed; then
    run -t $fast_timeout evaluate --controller "$C"
    expect_refusal "duplicate"
    finish
  fi
  begin "evaluate a controller with a duplicate key (\"parameters\"): exit 2, 'duplicate'"
  if controller_copy dup_parameters; then
    run -t $fast_timeout evaluate --controller "$C"
    expect_refusal "duplicate"
    finish
  fi

  begin "evaluate --set m=1.5: exit 0, \"parameters\".\"m\" is 1.5"
  if controller_copy; then
    run evaluate --controller "$C" --set m=1.5
    expect_rc 0
    jcheck "$c_out" 'j["parameters"]["m"] == 1.5'
    finish
  fi
}

# ---------------------------------------------------------------- signals

# signal_when_running SIGNAL SECONDS COMMAND...: waits until COMMAND succeeds (the run is under
# way) or SECONDS pass, then sends SIGNAL once; false (with a problem) if the run ended first.
signal_when_running() {
  local signal=$1 limit=$2
  shift 2
  wait_until "$limit" "$@"
  if [ $? -eq 1 ]; then
    problem "$bg_prog ended before it could be signalled (make the run longer)"
    return 1
  fi
  sleep 0.3  # the run is under way: let it reach its trials
  kill -s "$signal" "$bg_pid" 2> /dev/null
}
expect_interrupted() {
  expect_rc 130
  grep -q -i "interrupted" "$c_err" || problem "no line on stderr says 'interrupted'"
}

# interrupted_with_json SIGNAL LIMIT COMMAND...: signals the background run once COMMAND holds
# (or after LIMIT s), then expects exit 130, "interrupted" on stderr and one JSON object on stdout
# with "interrupted": true. Fails (status 1) if the run ended before it could be signalled.
interrupted_with_json() {
  local signal=$1 limit=$2
  shift 2
  if ! signal_when_running "$signal" "$limit" "$@"; then
    wait_bg 5
    return 1
  fi
  wait_bg 60
  expect_interrupted
  jcheck "$c_out" 'isinstance(j, dict) and j.get("interrupted") is True'
  return 0
}

class_signals() {
  local signal d
  for signal in INT TERM; do
    begin "linear_hinf --trials 300000, SIG$signal: exit 130; nothing finished: the folder it made is gone"
    d=$c_dir/D
    start_bg linear_hinf --trials 300000 --out "$d"
    if signal_when_running $signal 2 test -e "$d/.rrl-run.json"; then
      wait_bg 60
      expect_interrupted
      # Signalled long before the first learner's 300000 trials end: no learner finished, so
      # nothing is kept, and the folder this run created is removed again.
      grep -q "nothing kept" "$c_err" || problem "stderr does not say nothing was kept"
      [ ! -e "$d" ] || problem "the folder $d is left behind"
    else
      wait_bg 5
    fi
    finish
  done

  for signal in INT TERM; do
    begin "robustness_search min-gamma sweep, SIG$signal: exit 130, JSON \"interrupted\": true"
    local r=$c_dir/min_gamma.json
    start_bg robustness_search --search min-gamma --scheme vg-robust --controllers 2 --required 1 \
      --trials 300 --threads 1 --method sweep --gamma-lo 0.05 --result "$r"
    if interrupted_with_json $signal 3 stderr_has "trials|done"; then
      [ ! -e "$r" ] || jcheck "$r" 'j.get("interrupted") is True'
    fi
    finish
  done

  begin "robustness_search table1, SIGTERM: exit 130, JSON \"interrupted\": true"
  start_bg robustness_search --search table1 --controllers 2 --trials 300 --threads 1 "${SMALL[@]}"
  interrupted_with_json TERM 3 stderr_has "trials|done"
  finish

  begin "evaluate --tests 1000000, SIGINT: exit 130, JSON \"interrupted\": true"
  if controller_copy; then
    start_bg evaluate --controller "$C" --tests 1000000
    interrupted_with_json INT 1 false
    finish
  fi

  # from upright (--theta0 0) the 2-trial controller passes the nominal, so the probes go out
  begin "robustness_search max-param --upper 1e6: exit 0 (diverging probes are results)"
  if controller_copy; then
    run robustness_search --search max-param --controller "$C" --param m --upper 1e6 \
      --theta0 0 --xtol 1e5 --max-evaluations 6 --global-evaluations 3
    expect_rc 0
    jcheck "$c_out" 'isinstance(j, dict) and "found" in j'
    finish
  fi
}

# ---------------------------------------------------------------- errors

class_errors() {
  begin "pendulum_swingup --out with a newline, under a regular file: exit 2, ONE line, \\n escaped"
  printf 'x\n' > "$c_dir/file"
  run -t $fast_timeout pendulum_swingup "${SWING[@]}" --out "$c_dir/file/x"$'\n'"y"
  expect_refusal 'x\\ny'
  finish

  refused "pendulum_swingup --trials ' 5': exit 2" "--trials" \
    pendulum_swingup --scheme vg-robust --controllers 1 --threads 1 --quiet --trials " 5" --out @D@
  refused "pendulum_swingup --trials '5 ': exit 2" "--trials" \
    pendulum_swingup --scheme vg-robust --controllers 1 --threads 1 --quiet --trials "5 " --out @D@
  refused "pendulum_swingup --gamma ' 0.5': exit 2" "--gamma" \
    pendulum_swingup "${SWING[@]}" --gamma " 0.5" --out @D@

  begin "pendulum_swingup --setting eta=1e-400: exit 2, 'too close to 0' (not 'not finite')"
  run -t $fast_timeout pendulum_swingup "${SWING[@]}" --setting eta=1e-400 --out "$c_dir/D"
  expect_refusal "close to 0|too small" "not (a )?finite"
  finish
  begin "pendulum_swingup --gamma 1e999: exit 2, 'too large'"
  run -t $fast_timeout pendulum_swingup "${SWING[@]}" --gamma 1e999 --out "$c_dir/D"
  expect_refusal "too large"
  finish

  local spec
  for spec in "pendulum_swingup --trials -1" "pendulum_swingup --threads -1" \
    "pendulum_swingup --controllers -5" "robustness_search --max-evaluations -1"; do
    local prog=${spec%% *} flag=${spec#* }
    flag=${flag% *}
    begin "$spec: exit 2, an error line under 200 characters"
    if [ "$prog" = robustness_search ]; then
      controller_copy || continue
      run -t $fast_timeout robustness_search --search max-param --controller "$C" --param m \
        --global-evaluations 1 --max-evaluations -1
    else
      local args=(--scheme vg-robust --controllers 1 --trials 1 --threads 1 --quiet --out "$c_dir/D")
      local i
      for i in "${!args[@]}"; do
        [ "${args[$i]}" = "$flag" ] && args[$((i + 1))]=${spec##* }
      done
      run -t $fast_timeout pendulum_swingup "${args[@]}"
    fi
    expect_refusal "$flag"
    expect_line_shorter_than 200
    finish
  done

  begin "evaluate a controller whose \"parameters\" is a string: exit 2, no internal names"
  if controller_copy parameters_string; then
    run -t $fast_timeout evaluate --controller "$C"
    expect_refusal "param"
    finish
  fi

  begin "evaluate --controller a folder: exit 2, saying folder or directory"
  mkdir "$c_dir/F"
  run -t $fast_timeout evaluate --controller "$c_dir/F"
  expect_refusal "folder|directory"
  finish

  begin "evaluate --trace in a missing folder: exit 2"
  if controller_copy; then
    run -t $fast_timeout evaluate --controller "$C" --trace "$c_dir/missing-folder/t.csv"
    expect_refusal "missing-folder|folder|directory|--trace"
    controller_unchanged
    finish
  fi
}

# ---------------------------------------------------------------- classes of tests/hostile/

for f in "$here"/hostile/*.sh; do
  # shellcheck source=/dev/null
  [ -e "$f" ] && . "$f"
done

# ---------------------------------------------------------------- main

start=$SECONDS
for prog in linear_hinf pendulum_swingup cartpole_swingup evaluate robustness_search; do
  [ -x "$bin/$prog" ] || {
    echo "FAIL: no program $bin/$prog"
    failures=$((failures + 1))
  }
done
[ $is_root = 1 ] && echo "(running as root: the read-only-folder cases are skipped)"
[ $is_root = 0 ] && echo "(running as $(id -un): the mknod case is skipped)"
times=""
for class in "${classes[@]}"; do
  echo "== $class"
  class_start=$SECONDS
  "class_$class"
  times+=", $class $((SECONDS - class_start)) s"
done
echo "hostile_test ${2}: $cases cases, $failures failed, $skips skipped ($((SECONDS - start)) s: ${times#, })"
[ "$failures" -eq 0 ]
