#!/usr/bin/env bash
# Proves that a change keeps every learned output identical to an earlier commit: runs one fixed
# list of commands with COMMIT's programs (into OLD/) and with the new programs (into NEW/), then
# compares the two folders with scripts/compare_outputs.py (its top: the comparison rules and the
# one list of what is ignored).
#
#   bash scripts/compare_outputs.sh [--full] [--strict-images] [--keep DIR] COMMIT [NEW_BIN]
#
#   COMMIT           anything git resolves to a commit; built in a temporary git worktree
#                    (cmake Release, the 5 programs only, -j2)
#   NEW_BIN          folder with the new programs; default build/bin of this checkout (built
#                    when a program is missing; an existing build is used as it is)
#   --full           also run the full analysis/reproduce.py (~12 min per side on 2 cores)
#   --strict-images  a PNG that differs fails the comparison (default: only listed)
#   --keep DIR       keep the outputs in DIR/old and DIR/new (each command's stderr and the
#                    build logs in DIR/logs); otherwise all temporary folders are removed
#
# Environment:
#   RRL_COMPARE_OLD_BIN=DIR  use DIR as COMMIT's programs instead of building it
#   RRL_COMPARE_CACHE=DIR    reuse DIR/<full sha>/build/bin when present; a fresh build of
#                            COMMIT is stored there for the next run
#
# analysis/reproduce.py finds its programs in <its checkout>/build/bin, so each side runs its own
# reproduce.py from a checkout whose build/bin are that side's programs: the old side from the
# worktree of COMMIT (build/bin linked to the old programs when they were not built there), the
# new side from the checkout NEW_BIN belongs to when NEW_BIN is <checkout>/build/bin, else from
# a temporary folder linking this checkout's analysis/ and NEW_BIN.
#
# Exit status: 0 all learned outputs identical, 1 a difference or a failed command, 2 bad usage.

set -uo pipefail  # no -e: every command's status is checked and reported

USAGE="usage: bash scripts/compare_outputs.sh [--full] [--strict-images] [--keep DIR] COMMIT [NEW_BIN]"
PROGRAMS=(linear_hinf pendulum_swingup cartpole_swingup evaluate robustness_search)
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export PYTHONDONTWRITEBYTECODE=1  # the plot scripts must not write __pycache__ into checkouts

usage_error() { echo "compare_outputs.sh: error: $* ($USAGE)" >&2; exit 2; }
note() { echo "compare_outputs: $*" >&2; }
fail() { echo "compare_outputs.sh: error: $*" >&2; exit 1; }

# have_programs DIR: all 5 programs are executables in DIR
have_programs() {
  local p
  for p in "${PROGRAMS[@]}"; do [[ -x $1/$p ]] || return 1; done
}

# build_programs SRC LOG: configure SRC/build (Release) and build the 5 programs into
# SRC/build/bin, the output into LOG
build_programs() {
  note "building the programs in $1/build (log: $2)"
  { cmake -S "$1" -B "$1/build" -DCMAKE_BUILD_TYPE=Release -DRRL_BUILD_TESTS=OFF \
      -DRRL_BUILD_BENCHMARKS=OFF &&
    cmake --build "$1/build" -j2 --target "${PROGRAMS[@]}"; } >"$2" 2>&1 ||
    fail "build in $1 failed: $(tail -n 1 "$2")"
}

# --- arguments --------------------------------------------------------------------------------
FULL=0 STRICT_IMAGES=() KEEP="" POSITIONAL=()
while (( $# )); do
  case $1 in
    --full) FULL=1 ;;
    --strict-images) STRICT_IMAGES=(--strict-images) ;;
    --keep) (( $# >= 2 )) || usage_error "--keep needs a folder"; KEEP=$2; shift ;;
    --keep=*) KEEP=${1#--keep=} ;;
    -h|--help) echo "$USAGE"; exit 0 ;;
    --) shift; POSITIONAL+=("$@"); break ;;
    -*) usage_error "unknown option $1" ;;
    *) POSITIONAL+=("$1") ;;
  esac
  shift
done
(( ${#POSITIONAL[@]} >= 1 )) || usage_error "no COMMIT given"
(( ${#POSITIONAL[@]} <= 2 )) || usage_error "too many arguments"
COMMIT=${POSITIONAL[0]}
SHA=$(git -C "$REPO" rev-parse --verify --quiet "$COMMIT^{commit}") ||
  usage_error "git cannot resolve '$COMMIT' to a commit"
NEW_BIN=$(realpath -m "${POSITIONAL[1]:-$REPO/build/bin}")
if [[ -n ${POSITIONAL[1]:-} ]] && ! have_programs "$NEW_BIN"; then
  usage_error "NEW_BIN $NEW_BIN lacks one of ${PROGRAMS[*]}"
fi
if [[ -n ${RRL_COMPARE_OLD_BIN:-} ]] && ! have_programs "$RRL_COMPARE_OLD_BIN"; then
  usage_error "RRL_COMPARE_OLD_BIN=$RRL_COMPARE_OLD_BIN lacks one of ${PROGRAMS[*]}"
fi
if [[ -n $KEEP ]]; then
  KEEP=$(realpath -m "$KEEP")
  for d in "$KEEP/old" "$KEEP/new" "$KEEP/logs"; do
    [[ ! -e $d ]] || usage_error "--keep: $d exists already"
  done
fi

# --- temporary folders, removed on every exit --------------------------------------------------
TMP=$(mktemp -d "${TMPDIR:-/tmp}/rrl-compare.XXXXXX") || fail "cannot create a temporary folder"
WORKTREE="$TMP/old-src"
# shellcheck disable=SC2317  # cleanup is called by the EXIT trap
cleanup() {
  if [[ -d $WORKTREE ]]; then
    git -C "$REPO" worktree remove --force "$WORKTREE" >/dev/null 2>&1 ||
      { rm -rf "$WORKTREE"; git -C "$REPO" worktree prune >/dev/null 2>&1; }
  fi
  rm -rf "$TMP"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
OUT_ROOT=${KEEP:-$TMP}
OLD="$OUT_ROOT/old" NEW="$OUT_ROOT/new" LOGS_ROOT="$OUT_ROOT/logs"
FAILURES="$TMP/failures.txt"
mkdir -p "$OLD" "$NEW" "$LOGS_ROOT/old" "$LOGS_ROOT/new" || fail "cannot create $OUT_ROOT/*"
: >"$FAILURES"

# --- the old side: worktree of COMMIT (its reproduce.py) and its programs --------------------
git -C "$REPO" worktree add --detach "$WORKTREE" "$SHA" >/dev/null 2>&1 ||
  fail "git worktree add of $SHA failed"
if [[ -n ${RRL_COMPARE_OLD_BIN:-} ]]; then
  OLD_BIN=$(realpath "$RRL_COMPARE_OLD_BIN")
elif [[ -n ${RRL_COMPARE_CACHE:-} ]] && have_programs "$RRL_COMPARE_CACHE/$SHA/build/bin"; then
  OLD_BIN=$(realpath "$RRL_COMPARE_CACHE/$SHA/build/bin")
else
  build_programs "$WORKTREE" "$LOGS_ROOT/build-old.log"
  OLD_BIN="$WORKTREE/build/bin"
  if [[ -n ${RRL_COMPARE_CACHE:-} ]]; then  # the programs link the rrl library statically
    # shellcheck disable=SC2015  # either failing only loses the cache entry
    mkdir -p "$RRL_COMPARE_CACHE/$SHA/build/bin" &&
      cp "${PROGRAMS[@]/#/$OLD_BIN/}" "$RRL_COMPARE_CACHE/$SHA/build/bin/" ||
      note "could not store the build in $RRL_COMPARE_CACHE/$SHA (continuing)"
  fi
fi
if [[ $OLD_BIN != "$WORKTREE/build/bin" ]]; then
  mkdir -p "$WORKTREE/build" && ln -s "$OLD_BIN" "$WORKTREE/build/bin"
fi
OLD_SRC=$WORKTREE

# --- the new side: NEW_BIN and the checkout its reproduce.py comes from ----------------------
if [[ -z ${POSITIONAL[1]:-} ]] && ! have_programs "$NEW_BIN"; then
  build_programs "$REPO" "$LOGS_ROOT/build-new.log"
fi
NEW_SRC=$(dirname "$(dirname "$NEW_BIN")")
if [[ $NEW_BIN != */build/bin || ! -f $NEW_SRC/analysis/reproduce.py ]]; then
  NEW_SRC="$TMP/new-src"
  mkdir -p "$NEW_SRC/build" && ln -s "$REPO/analysis" "$NEW_SRC/analysis" &&
    ln -s "$NEW_BIN" "$NEW_SRC/build/bin"
fi

# --- the command list -------------------------------------------------------------------------
# step CWD NAME STDOUT COMMAND...: runs COMMAND in CWD, its stdout into STDOUT (empty: the log
# folder); a non-zero exit status is recorded in FAILURES with stderr's last line.
step() {
  local cwd=$1 name=$2 stdout=${3:-$LOGS/$2.stdout}; shift 3
  ( cd "$cwd" && "$@" ) >"$stdout" 2>"$LOGS/$name.stderr"
  local rc=$?
  if (( rc != 0 )); then
    local last
    last=$(grep -v '^[[:space:]]*$' "$LOGS/$name.stderr" | tail -n 1)
    echo "$SIDE $name (exit $rc): ${last:-no stderr}" >>"$FAILURES"
    note "$SIDE: $name failed (exit $rc)"
  fi
}

# run_side SIDE BIN SRC D: the fixed command list with the programs in BIN, outputs into D.
# Programs run in D with relative paths, so that no output folder path enters their outputs.
run_side() {
  SIDE=$1 LOGS="$LOGS_ROOT/$1"
  local bin=$2 src=$3 d=$4
  local pend="$bin/pendulum_swingup" cart="$bin/cartpole_swingup" eval="$bin/evaluate"
  local search="$bin/robustness_search" common=(--threads 2 --quiet)
  note "$SIDE side: programs $bin, reproduce.py of $src"
  step "$d" pr "" "$pend" --scheme vg-robust --controllers 3 --trials 200 --seed 1 "${common[@]}" --out pr
  step "$d" pa "" "$pend" --scheme adc --controllers 2 --trials 200 --seed 4 "${common[@]}" --out pa
  step "$d" pac "" "$pend" --scheme ac --controllers 2 --trials 150 --seed 2 "${common[@]}" --out pac
  step "$d" ps "" "$pend" --scheme vg-standard --controllers 2 --trials 100 "${common[@]}" \
    --setting eta=20 --out ps
  step "$d" cr "" "$cart" --scheme vg-robust --controllers 2 --trials 40 --seed 3 "${common[@]}" --out cr
  step "$d" cs "" "$cart" --scheme vg-standard --controllers 2 --trials 40 --seed 5 "${common[@]}" \
    --out cs
  step "$d" lin "$d/lin.stdout" "$bin/linear_hinf" --trials 2000 --seed 2 --out lin
  step "$d" eval "$d/eval.json" "$eval" --controller pr/controller-0.json --set m=1.5 \
    --trace trace.csv
  step "$d" eval_tests "$d/eval_tests.json" "$eval" --controller pr/controller-1.json --tests 50 \
    --seed 3
  step "$d" eval_cart "$d/eval_cart.json" "$eval" --controller cr/controller-0.json --tests 10 \
    --seed 1
  step "$d" maxp "$d/maxp.json" "$search" --search max-param --controller pr/controller-0.json \
    --param m --grid-step 0.5
  step "$d" mg "$d/mg.json" "$search" --search min-gamma --scheme vg-robust --controllers 2 \
    --required 1 --trials 100 --method both --gamma-lo 0.8 --max-evaluations 3 \
    --global-evaluations 2 "${common[@]}"
  step "$d" t1 "$d/t1.json" "$search" --search table1 --controllers 2 --trials 100 \
    "${common[@]}" --max-evaluations 4 --global-evaluations 2
  step "$src" repro "" /usr/bin/python3 analysis/reproduce.py --quick --out "$d/repro"
  if (( FULL )); then
    step "$src" repro_full "" /usr/bin/python3 analysis/reproduce.py --out "$d/repro_full"
  fi
}

run_side old "$OLD_BIN" "$OLD_SRC" "$OLD"
run_side new "$NEW_BIN" "$NEW_SRC" "$NEW"

# --- the comparison ----------------------------------------------------------------------------
echo "Outputs of $(git -C "$REPO" rev-parse --short "$SHA") (OLD, programs $OLD_BIN)"
echo "compared with NEW (programs $NEW_BIN, reproduce.py of $NEW_SRC)$( ((FULL)) && echo ", --full")"
echo
/usr/bin/python3 "$REPO/scripts/compare_outputs.py" "$OLD" "$NEW" "${STRICT_IMAGES[@]}" \
  --failures "$FAILURES" --old-path "SRC=$OLD_SRC" --old-path "BIN=$OLD_BIN" \
  --new-path "SRC=$NEW_SRC" --new-path "BIN=$NEW_BIN"
status=$?
[[ -n $KEEP ]] && note "outputs kept in $KEEP/old and $KEEP/new (stderr in $KEEP/logs)"
exit "$status"
