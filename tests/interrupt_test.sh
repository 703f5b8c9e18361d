#!/usr/bin/env bash
# Interrupting a learning run (issue 8, item 3), on pendulum_swingup as a user runs it:
#   sigint, sigterm  The signal arrives once at least one controller has finished. The program
#                    must stop with exit code 130, say on stderr that it was interrupted and how
#                    many controllers it kept, print nothing on stdout, and leave exactly the kept
#                    controllers, their unit files (the journal --resume goes on from),
#                    learning_curves.csv, summary.json ("interrupted": true) and the
#                    run's record .rrl-run.json (state "interrupted", naming those files), all
#                    complete, nothing else (no temporary files). The kept controllers reload with
#                    evaluate and are byte-identical to the same controllers learned without
#                    interruption (each depends on its seed only).
#   sigkill          kill -9 mid-run, and then again and again while the files are being written:
#                    every file present, whatever its name, is complete.
#
# usage: interrupt_test.sh BIN_DIR {sigint|sigterm|sigkill}
# No timing assumptions: the script waits (polling, up to $wait_limit s) for progress lines that
# prove a controller finished, and the runs are long enough to be interrupted on a loaded machine.
set -uo pipefail

if [ $# -ne 2 ]; then
  echo "usage: $0 BIN_DIR {sigint|sigterm|sigkill}" >&2
  exit 64
fi
bin=$(cd "$1" && pwd) || exit 64
here=$(cd "$(dirname "$0")" && pwd)
case=$2
prog=pendulum_swingup
work=$(mktemp -d) || exit 1
pid=""
cleanup() {
  [ -n "$pid" ] && kill -9 "$pid" 2> /dev/null
  rm -rf "$work"
}
trap cleanup EXIT
wait_limit=600  # seconds to wait for the first controller (sanitizer builds are ~20x slower)

failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# The run: C controllers of T trials with seeds S, S+1, ...; one controller takes ~1 s in a
# Release build, so the whole run takes ~C s, long after the first controller finished.
controllers=12 trials=500 seed=7

# start_run OUT THREADS: starts the run in the background (pid in $pid).
start_run() {
  "$bin/$prog" --scheme vg-robust --controllers $controllers --trials $trials --seed $seed \
    --threads "$2" --out "$1" > "$work/stdout" 2> "$work/stderr" &
  pid=$!
}

# wait_for_finished_controller THREADS: waits until the progress lines prove that a controller
# finished. With J threads at most J controllers are in progress, each with fewer than T trials
# done, so J·T trials done in all mean at least one has finished.
wait_for_finished_controller() {
  local need=$(($1 * trials)) line done_trials
  local start=$SECONDS
  while kill -0 "$pid" 2> /dev/null; do
    line=$(grep -E "^$prog vg-robust: [0-9]+/[0-9]+ trials" "$work/stderr" | tail -n 1)
    if [[ "$line" =~ :\ ([0-9]+)/ ]]; then
      done_trials=${BASH_REMATCH[1]}
      [ "$done_trials" -ge "$need" ] && return 0
    fi
    if [ $((SECONDS - start)) -gt $wait_limit ]; then
      fail "no controller finished within $wait_limit s"
      return 1
    fi
    sleep 0.2
  done
  fail "$prog ended before it could be interrupted (make the run longer):"
  sed 's/^/    /' "$work/stderr"
  return 1
}

# check_files_complete OUT: every file in OUT (hidden ones included) is complete
# (tests/files_complete.py; a complete temporary left by SIGKILL counts).
check_files_complete() {
  /usr/bin/python3 "$here/files_complete.py" "$1" --temporaries-allowed
}

# The interrupted run of SIGNAL with THREADS threads.
interrupt_case() {
  local signal=$1 threads=$2 out="$work/out"
  start_run "$out" "$threads"
  wait_for_finished_controller "$threads" || return
  kill -s "$signal" "$pid"
  wait "$pid"
  local rc=$?
  pid=""
  [ "$rc" -eq 130 ] || fail "SIG$signal: exit code $rc, expected 130"
  [ -s "$work/stdout" ] && fail "SIG$signal: wrote to stdout: $(head -c 200 "$work/stdout")"
  local message kept
  message=$(grep -E "^$prog: interrupted: kept the [0-9]+ of $controllers controllers that finished, in $out\$" "$work/stderr")
  if [[ "$message" =~ kept\ the\ ([0-9]+)\ of ]]; then
    kept=${BASH_REMATCH[1]}
    echo "ok: SIG$signal -> exit $rc; $message"
  else
    fail "SIG$signal: no line 'interrupted: kept the N of $controllers controllers ...' on stderr:"
    sed 's/^/    /' "$work/stderr"
    return
  fi
  [ "$kept" -ge 1 ] && [ "$kept" -lt "$controllers" ] ||
    fail "SIG$signal: kept $kept controllers, expected 1 to $((controllers - 1))"
  check_files_complete "$out" || fail "SIG$signal: incomplete files"
  # Exactly the kept controllers, the curves and the summary, which lists those controllers.
  local indices
  indices=$(/usr/bin/python3 - "$out" "$kept" "$controllers" "$trials" "$seed" <<'PY'
import json, os, sys
out, kept, count, trials, seed = sys.argv[1], *map(int, sys.argv[2:])
s = json.load(open(os.path.join(out, "summary.json")))
idx = [c["index"] for c in s["per_controller"]]
problems = []
if s.get("interrupted") is not True:
    problems.append('summary.json lacks "interrupted": true')
if s["controllers"] != count or s["trials"] != trials:
    problems.append("summary.json has the wrong run size")
if len(idx) != kept or len(set(idx)) != kept:
    problems.append(f"summary.json lists controllers {idx}, the message said {kept}")
for c in s["per_controller"]:
    if len(c["t_up"]) != trials or c["seed"] != seed + c["index"]:
        problems.append(f"controller {c['index']}: {len(c['t_up'])} trials, seed {c['seed']}")
expected = {"summary.json", "learning_curves.csv"} | {f"controller-{k}.json" for k in idx}
expected |= {f"unit-seed-{seed + k}.json" for k in idx}  # the journal (docs/CLUSTER.md#resume)
record = json.load(open(os.path.join(out, ".rrl-run.json")))
if record.get("state") != "interrupted" or set(record.get("files", [])) != expected:
    problems.append(f".rrl-run.json says {record.get('state')} with files {record.get('files')}")
expected.add(".rrl-run.json")
present = set(os.listdir(out))
if present != expected:
    problems.append(f"files {sorted(present)}, expected {sorted(expected)}")
header = open(os.path.join(out, "learning_curves.csv")).readline().strip()
if header != "trial," + ",".join(f"c{k}" for k in idx) + ",mean":
    problems.append(f"learning_curves.csv header {header}")
lines = open(os.path.join(out, "learning_curves.csv")).read().splitlines()
if len(lines) != trials + 1:
    problems.append(f"learning_curves.csv has {len(lines) - 1} trials, expected {trials}")
for k in idx:
    c = json.load(open(os.path.join(out, f"controller-{k}.json")))
    if c.get("format") != "rrl-controller" or c.get("seed") != seed + k:
        problems.append(f"controller-{k}.json is not controller {k}")
if problems:
    print("; ".join(problems), file=sys.stderr)
    sys.exit(1)
print(" ".join(map(str, idx)))
PY
) || { fail "SIG$signal: the kept results are not what the message says"; return; }
  # The kept controllers reload, and are the ones an uninterrupted run learns.
  local k
  for k in $indices; do
    if ! "$bin/evaluate" --controller "$out/controller-$k.json" > "$work/eval.json" 2> "$work/eval.err" ||
       ! /usr/bin/python3 -c 'import json,sys; assert "t_up" in json.load(open(sys.argv[1]))' "$work/eval.json"; then
      fail "SIG$signal: evaluate cannot run the kept controller-$k.json: $(head -n 1 "$work/eval.err")"
    fi
  done
  for k in $indices; do
    rm -rf "$work/ref"
    if ! "$bin/$prog" --scheme vg-robust --controllers 1 --trials $trials --seed $((seed + k)) \
         --threads 1 --quiet --out "$work/ref" > /dev/null 2> "$work/ref.err"; then
      fail "the reference run of controller $k failed: $(head -n 1 "$work/ref.err")"
    elif ! /usr/bin/python3 "$here/same_outputs.py" "$work/ref/controller-0.json" \
         "$out/controller-$k.json" > /dev/null; then  # the same but for the provenance
      fail "SIG$signal: controller-$k.json differs from the same controller learned without interruption"
    fi
  done
  [ $failures -eq 0 ] && echo "ok: SIG$signal kept controllers $indices: complete, reloadable, identical to an uninterrupted run's"
}

kill_case() {
  # 1. Mid-learning: nothing is written before the work is done, so nothing may be left that is
  #    not complete.
  local out="$work/out"
  start_run "$out" 2
  wait_for_finished_controller 2 || return
  kill -9 "$pid"
  wait "$pid" 2> /dev/null
  pid=""
  if check_files_complete "$out"; then
    echo "ok: SIGKILL mid-learning left $(ls -A "$out" | wc -l) files, all complete"
  else
    fail "SIGKILL mid-learning left incomplete files"
  fi
  # 2. While the results are being written: short runs killed as soon as their first file
  #    appears, and at increasing delays after that. Whatever is present must be complete.
  local i delay hit=0 present before=$failures
  for i in $(seq 0 11); do
    out="$work/kill-$i"
    mkdir -p "$out"
    "$bin/$prog" --scheme vg-robust --controllers 12 --trials 3 --seed $seed --threads 1 --quiet \
      --out "$out" > /dev/null 2>&1 &
    pid=$!
    delay=$(printf '0.%03d' $((i * 4)))
    # the first result file (not the run's record .rrl-run.json, written before the learning)
    shopt -s nullglob
    present=("$out"/*)
    while [ ${#present[@]} -eq 0 ] && kill -0 "$pid" 2> /dev/null; do present=("$out"/*); done
    shopt -u nullglob
    [ "$i" -gt 0 ] && sleep "$delay"
    kill -9 "$pid" 2> /dev/null
    wait "$pid" 2> /dev/null
    pid=""
    check_files_complete "$out" || fail "SIGKILL $delay s after the first file left incomplete files"
    [ -e "$out/summary.json" ] || hit=$((hit + 1))
  done
  [ $failures -eq "$before" ] &&
    echo "ok: 12 runs killed while writing their results ($hit of them before the last file): every file present is complete"
}

case $case in
  sigint) interrupt_case INT 1 ;;
  sigterm) interrupt_case TERM 2 ;;
  sigkill) kill_case ;;
  *)
    echo "unknown case $case" >&2
    exit 64
    ;;
esac
[ $failures -eq 0 ]
