# shellcheck shell=bash
# Class "limits" of tests/hostile_test.sh (sourced; uses its helpers): memory limits
# (docs/RELIABILITY.md#memory; issue 31, item 8).
#   - never a signal on allocation failure: under a ladder of address-space limits (ulimit -v 8 MB
#     to 200 MB),
#     evaluate, evaluate --tests, evaluate_grid and max-param end with 0, 1 ("out of memory",
#     one line) or 2 (refused), never SIGABRT (std::bad_alloc escaping, e.g. from a destructor);
#   - every study is checked up front against the same budget as the learning programs (half
#     of the memory it may use): a 100 MB controller file of "0,0,..." (evaluate, evaluate_grid,
#     max-param), evaluate --tests 1000000, evaluate_grid --tests 1000000 over 16 cells, a map of
#     100 x 100 points of 1000000 tests, table1 and min-gamma too large: exit 2 within seconds
#     naming the memory, no folder left.
# Skipped under AddressSanitizer (it reserves terabytes of address space).

# big_controller: $scratch/big.json, the real controller with 100 MB of "0," in its provenance
# (a field the reader ignores): about 17 bytes of parsed JSON per byte.
big_state=""
big_controller() {
  [ "$big_state" = ok ] && return 0
  [ "$big_state" = failed ] && return 1
  big_state=failed
  make_controller || return 1
  "$python" - "$CTRL" "$scratch/big.json" << 'PY' || return 1
import json, sys
j = json.load(open(sys.argv[1]))
j["provenance"] = "@PAD@"
head, tail = json.dumps(j).split('"@PAD@"')
with open(sys.argv[2], "w") as f:
    f.write(head + "[")
    chunk = "0," * 500000
    for _ in range(100):
        f.write(chunk)
    f.write("0]" + tail)
PY
  big_state=ok
}

# limited DESCRIPTION KB PATTERN PROGRAM ARG...: under ulimit -v KB, exit 2 up front naming the
# memory (PATTERN too), no folder @D@ left; @C@ the controller, @B@ the 100 MB one, @G@ the
# real controller's folder.
limited() {
  local kb=$2 pattern=$3
  begin "$1"
  shift 3
  if [ $asan = 1 ]; then
    skip_case "AddressSanitizer build: ulimit -v does not apply"
    return
  fi
  if [[ "$*" == *@B@* ]]; then big_controller || { abort "could not write the 100 MB controller"; return; }; fi
  local args
  placeholders "${@//@B@/$scratch/big.json}" || return
  run -t $fast_timeout -p "ulimit -v $kb" "${args[@]}"
  expect_refusal "(memory|[0-9] *[GMk]B).*($pattern)|($pattern).*(memory|[0-9] *[GMk]B)"
  expect_fast
  expect_absent "$c_dir/D"
  finish
}

# ladder DESCRIPTION PROGRAM ARG...: under ulimit -v of 8 to 200 MB, every run ends with 0, or
# 1 or 2 and one error line; never by a signal. Below about 11 MB the dynamic loader cannot map
# the libraries (exit 127, its own message: not the program's). The limits from 11 to 13 MB are
# where evaluate used to die by SIGABRT (std::bad_alloc thrown by a destructor while another
# unwound). @C@ and @D@ as above (@D@ fresh for each run).
ladder() {
  begin "$1"
  shift
  if [ $asan = 1 ]; then
    skip_case "AddressSanitizer build: ulimit -v does not apply"
    return
  fi
  controller_copy || return
  local kb args a seen=""
  for kb in 8000 11000 11500 12000 12500 13000 14000 16000 20000 25000 30000 40000 50000 70000 \
    100000 200000; do
    rm -rf "$c_dir/D"
    args=()
    for a in "$@"; do
      a=${a//@C@/$C}
      args+=("${a//@D@/$c_dir/D}")
    done
    run -p "ulimit -v $kb" "${args[@]}"
    seen+=" $kb:$rc"
    case $rc in
      0) ;;
      1 | 2)
        local lines
        lines=$(wc -l < "$c_err")
        [ "$lines" = 1 ] || problem "ulimit -v $kb: exit $rc with $lines lines on stderr"
        [ "$rc" = 2 ] || grep -q "out of memory" "$c_err" ||
          problem "ulimit -v $kb: exit 1 without 'out of memory'"
        ;;
      127) grep -q "error while loading shared libraries" "$c_err" ||
        problem "ulimit -v $kb: exit code 127: $(head -n 1 "$c_err" | cut -c1-120)" ;;
      *) problem "ulimit -v $kb: exit code $rc (a signal?): $(head -n 1 "$c_err" | cut -c1-120)" ;;
    esac
  done
  c_errline="exit codes by limit:$seen"
  finish
}

class_limits() {
  local kb=1000000  # ulimit -v 1 GB: the programs may plan for 500 MB

  ladder "evaluate under ulimit -v 8..200 MB: never a signal" evaluate --controller @C@
  ladder "evaluate --tests 200000 under ulimit -v 8..200 MB: never a signal" \
    evaluate --controller @C@ --tests 200000 --duration 0.02
  ladder "evaluate_grid --tests 50000 x 4 cells under ulimit -v 8..200 MB: never a signal" \
    evaluate_grid --controller @C@ --grid m=1:2:4 --tests 50000 --duration 0.02 --threads 2 \
    --quiet --out @D@
  ladder "max-param under ulimit -v 8..200 MB: never a signal" \
    robustness_search max-param --controller @C@ --param m --theta0 0 --max-evaluations 4 \
    --global-evaluations 2 --threads 1

  limited "evaluate --controller a 100 MB file of 0,0,... under ulimit -v 1 GB: exit 2 up front" \
    $kb "big.json" evaluate --controller @B@
  limited "evaluate_grid --controller the 100 MB file: exit 2 up front" $kb "big.json" \
    evaluate_grid --controller @B@ --grid m=1,2 --threads 1 --quiet --out @D@
  limited "max-param --controller the 100 MB file: exit 2 up front" $kb "big.json" \
    robustness_search max-param --controller @B@ --param m
  limited "evaluate --tests 1000000 under ulimit -v 200 MB: exit 2 up front" 200000 "--tests" \
    evaluate --controller @C@ --tests 1000000
  limited "evaluate_grid --tests 1000000 over 16 cells under ulimit -v 1 GB: exit 2 up front" \
    $kb "--tests|cells" evaluate_grid --controller @C@ --grid m=0.5:4:16 --tests 1000000 \
    --threads 1 --quiet --out @D@
  limited "map of 100 x 100 points, --tests 1000000, under ulimit -v 1 GB: exit 2 up front" \
    $kb "--tests|points" robustness_search map --group a=@G@ --x m=1:3:100 --y mu=0:0.1:100 \
    --tests 1000000 --no-boundary --threads 1 --quiet --out @D@
  limited "table1 --controllers 100000 under ulimit -v 1 GB: exit 2 up front" $kb "--controllers" \
    robustness_search table1 --controllers 100000 --trials 1 --threads 1 --quiet
  limited "min-gamma --trials 100000000 under ulimit -v 1 GB: exit 2 up front" $kb "--trials" \
    robustness_search min-gamma --scheme vg-robust --controllers 2 --trials 100000000 --required 1 \
    --threads 1 --quiet
}
