# shellcheck shell=bash
# Class "mpi" of tests/hostile_test.sh (sourced; uses its helpers): every program under
# `mpirun -np 2` either runs correctly or refuses with its own one-line message, printed once
# (by rank 0), first on stderr, before OpenMPI's notes (docs/RELIABILITY.md#mpi; issue 31,
# item 11):
#   - linear_hinf and evaluate cannot use ranks: exit 2, "PROGRAM: error: ..." once, naming
#     mpirun / the processes, no folder or file left (linear_hinf used to run twice on one
#     folder and leave it complete or absent at random);
#   - a parse error and a bad value are printed once, not once per rank;
#   - the programs that cut their work into units run (exit 0) and write their outputs.
# Needs mpirun and an rrl built with MPI; skipped otherwise. Runs as root with OpenMPI's
# OMPI_ALLOW_RUN_AS_ROOT(_CONFIRM) set, as the Cluster tests do.

mpi_ok=""
# mpi_available: mpirun is there and the programs were built with MPI (they link libmpi).
mpi_available() {
  if [ -z "$mpi_ok" ]; then
    mpi_ok=no
    if command -v mpirun > /dev/null 2>&1 &&
      { ldd "$bin/evaluate_grid" 2> /dev/null | grep -q libmpi; }; then
      mpi_ok=yes
    fi
  fi
  [ "$mpi_ok" = yes ]
}

# run_ranks N PROGRAM ARG...: `mpirun --oversubscribe -np N bin/PROGRAM ARG...` as run does it
# (in $c_dir/cwd, under timeout; rc, c_out, c_err, c_prog, c_ms).
run_ranks() {
  local ranks=$1
  c_prog=$2
  shift 2
  c_out=$c_dir/run.stdout c_err=$c_dir/run.stderr
  local start
  start=$(now_us)
  (
    (
      cd "$c_dir/cwd" || exit 99
      export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
      export OMPI_MCA_btl_vader_single_copy_mechanism=none
      exec timeout -k 5 "$run_timeout" mpirun --oversubscribe -np "$ranks" "$bin/$c_prog" "$@"
    ) > "$c_out" 2> "$c_err" < /dev/null
    exit $?
  ) 2> /dev/null
  rc=$?
  c_ms=$((($(now_us) - start) / 1000))
  case $rc in 124 | 137) problem "mpirun $c_prog did not end within $run_timeout s (killed)" ;; esac
  after_run
}

# expect_rank0_error PATTERN: the first line of stderr is "PROGRAM: error: ..." matching
# PATTERN, and it is the only line of the program's (OpenMPI's notes may follow it).
expect_rank0_error() {
  local first count
  first=$(head -n 1 "$c_err")
  count=$(grep -c "^$c_prog: " "$c_err")
  c_errline=$first
  [[ "$first" == "$c_prog: error: "* ]] ||
    problem "the first line of stderr is not '$c_prog: error: ...' (it is '${first:0:120}')"
  [ "$count" = 1 ] || problem "$count lines of $c_prog on stderr (one per rank?), expected 1"
  shopt -s nocasematch
  [[ "$first" =~ $1 ]] || problem "the error line does not match /$1/"
  shopt -u nocasematch
}

# mpi_refused DESCRIPTION PATTERN PROGRAM ARG...: under 2 ranks, exit 2, one error line from
# rank 0 (PATTERN), nothing on stdout, @D@ (a fresh folder) not left behind, @C@ a controller.
mpi_refused() {
  local pattern=$2
  begin "$1"
  shift 2
  if ! mpi_available; then
    skip_case "no mpirun, or rrl built without MPI"
    return
  fi
  local args
  placeholders "$@" || return
  run_ranks 2 "${args[@]}"
  expect_rc 2
  expect_rank0_error "$pattern"
  expect_no_stdout
  expect_absent "$c_dir/D"
  finish
}

# mpi_runs DESCRIPTION OUTPUT PROGRAM ARG...: under 2 ranks, exit 0 and OUTPUT (a path under
# @D@) written; nothing of an error on stderr.
mpi_runs() {
  local output=$2
  begin "$1"
  shift 2
  if ! mpi_available; then
    skip_case "no mpirun, or rrl built without MPI"
    return
  fi
  local args
  placeholders "$@" || return
  mkdir -p "$c_dir/D"
  run_ranks 2 "${args[@]}"
  expect_rc 0
  [ -s "${output//@D@/$c_dir/D}" ] || problem "no ${output//@D@/D}"
  ! grep -q "error" "$c_err" || problem "an error on stderr: $(head -n 1 "$c_err" | cut -c1-200)"
  finish
}

class_mpi() {
  local ranks_words='mpirun|MPI|processes|ranks'
  local swing=(--scheme vg-robust --controllers 2 --trials 2 --threads 1 --quiet)
  local budget=(--max-evaluations 2 --global-evaluations 1)

  mpi_refused "linear_hinf under mpirun -np 2: exit 2, one line from rank 0, no folder" \
    "$ranks_words" linear_hinf --trials 200 --out @D@
  mpi_refused "evaluate under mpirun -np 2: exit 2, one line from rank 0" "$ranks_words" \
    evaluate --controller @C@
  mpi_refused "evaluate --tests under mpirun -np 2: exit 2, one line from rank 0" "$ranks_words" \
    evaluate --controller @C@ --tests 20
  mpi_refused "pendulum_swingup --scheme bogus under mpirun -np 2: the parse error once" \
    "--scheme" pendulum_swingup --scheme bogus --out @D@
  mpi_refused "pendulum_swingup --set m=0 under mpirun -np 2: the bad value once" "--set m" \
    pendulum_swingup "${swing[@]}" --set m=0 --out @D@
  mpi_refused "robustness_search max-param --upper 1e308 under mpirun -np 2: once, up front" \
    "--upper" robustness_search max-param --controller @C@ --param m --upper 1e308 "${budget[@]}"

  mpi_runs "pendulum_swingup under mpirun -np 2: exit 0, both controllers" @D@/L/controller-1.json \
    pendulum_swingup "${swing[@]}" --out @D@/L
  mpi_runs "evaluate_grid under mpirun -np 2: exit 0, grid.json" @D@/G/grid.json \
    evaluate_grid --controller @C@ --grid m=1,2 --threads 1 --quiet --out @D@/G
  mpi_runs "robustness_search max-param under mpirun -np 2: exit 0, the result" @D@/r.json \
    robustness_search max-param --controller @C@ @C@ --param m --theta0 0 "${budget[@]}" \
    --threads 1 --result @D@/r.json
  mpi_runs "robustness_search map under mpirun -np 2: exit 0, map.json" @D@/M/map.json \
    robustness_search map --group a=@G@ --x m=1:2:2 --y mu=0:0.1:2 "${budget[@]}" --threads 1 \
    --quiet --out @D@/M
  mpi_runs "robustness_search min-gamma under mpirun -np 2: exit 0, the result" @D@/g.json \
    robustness_search min-gamma --scheme vg-robust --controllers 2 --trials 2 --required 1 \
    --method sweep --gamma-lo 0.9 --threads 1 --quiet --result @D@/g.json
  mpi_runs "robustness_search table1 under mpirun -np 2: exit 0, the result" @D@/t.json \
    robustness_search table1 --controllers 1 --trials 2 --threads 1 --quiet "${budget[@]}" \
    --result @D@/t.json
}
