# shellcheck shell=bash
# Class "units" of tests/hostile_test.sh (sourced; uses its helpers): where a study's results
# are kept and taken back (docs/RELIABILITY.md#units, issue 31).
#   - a unit is a claim verified before adoption: --resume refuses, by name and changing nothing,
#     a unit of a study with fewer trials, other settings, a forged t_up or seed, a truncated,
#     empty, folder-shaped, misnamed or cart-pole unit; so does merge_units.py;
#   - nothing is deleted before everything is checked: --replace refuses (changing nothing) to
#     remove the inputs of map and evaluate_grid, a record claiming "*" or a folder; a run that
#     fails puts the earlier run back;
#   - never block, never die by a signal: a FIFO as the record or a unit is refused at once
#     (programs and merge_units.py); a write past ulimit -f is exit 1 with the run cleaned;
#   - a refused merge changes nothing; a finished run is not merged into; a file as the
#     destination is one line, exit 2.

# unit_tool.py: forges unit files as an adversary would (a new checksum over edited content).
units_tool() {
  cat > "$scratch/unit_tool.py" << 'PY'
import hashlib, json, sys
path, kind = sys.argv[1], sys.argv[2]
data = open(path, "rb").read()
at = data.rfind(b',"checksum":"')
unit = json.loads(data)
r = unit["result"]
if kind == "t_up":
    r["t_up"][0] = float(sys.argv[3])
elif kind == "seed":  # the result claims another seed; its name and identity stay
    r["seed"] = int(sys.argv[3].split("-")[1])
elif kind == "flip":  # content changed, checksum left as it was
    sys.stdout.buffer.write(data.replace(b'"complete":true', b'"complete":false', 1))
    sys.exit(0)
body = ('{"format":"rrl-unit","version":2,"unit":%s,"study":"%s","result":%s' %
        (json.dumps(unit["unit"]), unit["study"],
         json.dumps(r, separators=(",", ":"), sort_keys=True))).encode()
sys.stdout.buffer.write(body + b',"checksum":"' + hashlib.sha256(body).hexdigest().encode() + b'"}\n')
PY
}

# unchanged DIR BEFORE: the snapshot of DIR equals BEFORE.
unchanged() {
  local after
  after=$(snapshot "$1")
  [ "$2" = "$after" ] ||
    problem "the folder changed: $(diff <(echo "$2") <(echo "$after") | grep '^[<>]' | head -n 3 | tr '\n' ' ')"
}

# run_merge ARG...: scripts/merge_units.py as a program of the run helper.
run_merge() {
  mkdir -p "$scratch/scripts"
  printf '#!/bin/sh\nexec "%s" "%s" "$@"\n' "$python" "${MERGE_UNITS:-$here/../scripts/merge_units.py}" \
    > "$scratch/scripts/merge_units.py"
  chmod +x "$scratch/scripts/merge_units.py"
  local saved=$bin
  bin=$scratch/scripts
  run -t $fast_timeout merge_units.py "$@"
  bin=$saved
}

UNIT_RUN=(--scheme vg-robust --controllers 4 --threads 2 --quiet)

# resume_refused DESCRIPTION PATTERN: --resume of the 20-trial study in $d is refused by name
# (PATTERN), fast, changing nothing.
resume_refused() {
  local before
  before=$(snapshot "$d")
  run -t $fast_timeout pendulum_swingup "${UNIT_RUN[@]}" --trials 20 --resume --out "$d"
  expect_refusal "$1"
  expect_fast
  unchanged "$d" "$before"
  finish
}

class_units() {
  local d e g before base
  units_tool
  # One 20-trial study and its neighbours, learned once; each case works on a copy.
  begin "setup: studies of 20 and 10 trials, eta 20, and a cart-pole unit"
  base=$c_dir/base
  setup_run pendulum_swingup "${UNIT_RUN[@]}" --trials 20 --out "$base/r20" || return
  setup_run pendulum_swingup "${UNIT_RUN[@]}" --trials 10 --out "$base/r10" || return
  setup_run pendulum_swingup "${UNIT_RUN[@]}" --trials 20 --setting eta=20 --out "$base/eta20" || return
  setup_run cartpole_swingup --scheme vg-robust --controllers 1 --trials 1 --quiet --out "$base/cp" || return
  finish

  begin "--resume with a unit of a 10-trial study in a 20-trial one: refused by name, nothing changed"
  d=$c_dir/r && cp -a "$base/r20" "$d" && cp "$base/r10/unit-seed-2.json" "$d/"
  resume_refused "unit-seed-2.json.*another study"

  begin "--resume with a unit learned with eta 20 in an eta 10 study: refused, nothing changed"
  d=$c_dir/r && cp -a "$base/r20" "$d" && cp "$base/eta20/unit-seed-3.json" "$d/"
  resume_refused "unit-seed-3.json.*another study"

  local t
  for t in -5 1e9; do
    begin "--resume with a forged unit (t_up $t, checksum made anew): refused naming t_up"
    d=$c_dir/r && cp -a "$base/r20" "$d"
    "$python" "$scratch/unit_tool.py" "$base/r20/unit-seed-2.json" t_up "$t" > "$d/unit-seed-2.json"
    resume_refused "unit-seed-2.json.*t_up"
  done

  begin "--resume with unit-seed-2.json holding seed 7 (checksum made anew): refused naming the seed"
  d=$c_dir/r && cp -a "$base/r20" "$d"
  "$python" "$scratch/unit_tool.py" "$base/r20/unit-seed-2.json" seed seed-7 > "$d/unit-seed-2.json"
  resume_refused "unit-seed-2.json.*seed 7"

  begin "--resume with unit-seed-7.json copied to unit-seed-2.json: refused, nothing changed"
  d=$c_dir/r && cp -a "$base/r20" "$d" && cp "$base/r20/unit-seed-4.json" "$d/unit-seed-2.json"
  resume_refused "unit-seed-2.json.*unit seed-2"

  begin "--resume with a unit changed after it was written: refused naming the checksum"
  d=$c_dir/r && cp -a "$base/r20" "$d"
  "$python" "$scratch/unit_tool.py" "$base/r20/unit-seed-2.json" flip > "$d/unit-seed-2.json"
  resume_refused "unit-seed-2.json.*checksum"

  local kind
  for kind in truncated empty folder misnamed cartpole; do
    begin "--resume with a $kind unit: exit 2 naming it, the controllers, summary and curves kept"
    d=$c_dir/r && cp -a "$base/r20" "$d"
    case $kind in
      truncated) head -c 300 "$base/r20/unit-seed-2.json" > "$d/unit-seed-2.json" ;;
      empty) : > "$d/unit-seed-2.json" ;;
      folder) rm "$d/unit-seed-2.json" && mkdir "$d/unit-seed-2.json" ;;
      misnamed) cp "$base/r20/unit-seed-2.json" "$d/unit-seed-9.json" ;;
      cartpole) cp "$base/cp/unit-seed-1.json" "$d/unit-seed-1.json" ;;
    esac
    resume_refused "unit-seed-[129].json"
  done

  begin "an interrupted run resumed with a truncated unit: its kept controllers stay"
  d=$c_dir/r && cp -a "$base/r20" "$d"
  rm "$d/unit-seed-3.json" "$d/unit-seed-4.json" "$d/controller-2.json" "$d/controller-3.json"
  "$python" - "$d/.rrl-run.json" << 'PY'
import json, sys
p = sys.argv[1]; j = json.load(open(p))
j["state"] = "interrupted"
j["files"] = [f for f in j["files"] if f not in ("unit-seed-3.json", "unit-seed-4.json", "controller-2.json", "controller-3.json")]
j["units"] = [u for u in j["units"] if u in j["files"]]
open(p, "w").write(json.dumps(j, indent=1) + "\n")
PY
  head -c 100 "$base/r20/unit-seed-3.json" > "$d/unit-seed-3.json"
  resume_refused "unit-seed-3.json"

  begin "map --group robust=g --replace --out g: refused (its inputs), nothing changed"
  g=$c_dir/g && cp -a "$base/r20" "$g"
  before=$(snapshot "$g")
  run -t $fast_timeout robustness_search map --group robust="$g" --x m=1:2:2 --y mu=0:0.01:2 \
    --tests 1 --no-boundary --replace --out "$g" --quiet
  expect_refusal "input"
  unchanged "$g" "$before"
  finish

  begin "evaluate_grid --controller e/controller-0.json --replace --out e: refused, nothing changed"
  e=$c_dir/e && cp -a "$base/r20" "$e"
  before=$(snapshot "$e")
  run -t $fast_timeout evaluate_grid --controller "$e/controller-0.json" --grid m=1,2 --theta0 3.14 \
    --replace --out "$e" --quiet
  expect_refusal "input"
  unchanged "$e" "$before"
  finish

  begin "--replace with a record claiming \"outputs\": [\"*\"] and a folder inside: refused first"
  d=$c_dir/r && cp -a "$base/r20" "$d" && mkdir "$d/plots" && printf 'mine\n' > "$d/notes.txt"
  "$python" - "$d/.rrl-run.json" << 'PY'
import json, sys
p = sys.argv[1]; j = json.load(open(p)); j["outputs"] = ["*"]
open(p, "w").write(json.dumps(j) + "\n")
PY
  before=$(snapshot "$d")
  run -t $fast_timeout pendulum_swingup "${UNIT_RUN[@]}" --trials 20 --replace --out "$d"
  expect_refusal "rrl-run.json.*outputs"
  unchanged "$d" "$before"
  finish

  begin "a FIFO as .rrl-run.json: refused at once (no wait for a writer), nothing changed"
  d=$c_dir/r && mkdir "$d" && mkfifo "$d/.rrl-run.json"
  run -t $fast_timeout pendulum_swingup "${UNIT_RUN[@]}" --trials 2 --replace --out "$d"
  expect_refusal "FIFO"
  expect_fast
  [ -p "$d/.rrl-run.json" ] || problem "the FIFO was replaced"
  finish

  begin "a FIFO as a unit file with --resume: refused at once naming it, nothing changed"
  d=$c_dir/r && cp -a "$base/r20" "$d" && rm "$d/unit-seed-2.json" && mkfifo "$d/unit-seed-2.json"
  resume_refused "unit-seed-2.json.*FIFO"

  begin "merge_units.py with a FIFO as a unit file: refused at once, nothing written"
  d=$c_dir/r && cp -a "$base/r20" "$d" && rm "$d/unit-seed-2.json" && mkfifo "$d/unit-seed-2.json"
  run_merge "$c_dir/m" "$d"
  expect_refusal "unit-seed-2.json.*FIFO"
  expect_fast
  expect_absent "$c_dir/m"
  finish

  begin "a learning run past ulimit -f 16 (SIGXFSZ not trapped): exit 1, no results, state failed"
  d=$c_dir/r && mkdir "$d"
  run -p "ulimit -f 16" pendulum_swingup "${UNIT_RUN[@]}" --trials 2 --out "$d"
  expect_rc 1
  expect_error "cannot write|File too large"
  files_in "$d"
  local leftover
  leftover=$(printf '%s\n' "${names[@]}" | grep -E '^(controller-|summary|learning_curves|surface)' | head -n 3 | tr '\n' ' ')
  [ -z "$leftover" ] || problem "result files left: $leftover"
  [ ! -e "$d/.rrl-run.json" ] || jcheck "$d/.rrl-run.json" 'j["state"] == "failed"'
  finish

  begin "a --replace run that fails (ulimit -f 16): the earlier run is put back as it was"
  d=$c_dir/r && cp -a "$base/r10" "$d"
  before=$(snapshot "$d")
  run -p "ulimit -f 16" pendulum_swingup "${UNIT_RUN[@]}" --trials 20 --replace --out "$d"
  expect_rc 1
  unchanged "$d" "$before"
  finish

  begin "merge_units.py refused (a shard of another study): the destination not made"
  run_merge "$c_dir/m" "$base/r20" "$base/eta20"
  expect_refusal "another program or study"
  expect_absent "$c_dir/m"
  finish

  begin "merge_units.py with a source holding a unit of another study: refused, nothing written"
  d=$c_dir/r && cp -a "$base/r20" "$d" && cp "$base/eta20/unit-seed-2.json" "$d/"
  mkdir "$c_dir/m"
  run_merge "$c_dir/m" "$base/r20" "$d"
  expect_refusal "unit-seed-2.json.*another study"
  files_in "$c_dir/m"
  [ ${#names[@]} -eq 0 ] || problem "the destination holds ${names[*]}"
  finish

  begin "merge_units.py into a finished run: refused, the run left complete"
  d=$c_dir/r && cp -a "$base/r20" "$d"
  before=$(snapshot "$d")
  run_merge "$d" "$base/r20"
  expect_refusal "finished"
  unchanged "$d" "$before"
  finish

  begin "merge_units.py with a file as the destination: exit 2, one line, the file kept"
  printf 'x\n' > "$c_dir/file"
  run_merge "$c_dir/file" "$base/r20"
  expect_refusal "not a folder" "Errno"
  [ "$(cat "$c_dir/file")" = x ] || problem "the file changed"
  finish
}
