# shellcheck shell=bash
# Class "python" of tests/hostile_test.sh (sourced; uses its helpers): the Python package as safe
# as the programs (docs/PYTHON.md#safety; issue 31, items 1, 8 and 12), with the adversary's own
# commands:
#   - two threads calling learn() on one learner: one learns, the other is refused with a
#     RuntimeError naming the learner and the call; never a crash (it was SIGSEGV);
#   - load_controller of a 100 MB controller file under ulimit -v 1000000: a ValueError naming
#     the memory, up front; never std::terminate (it was SIGABRT);
#   - evaluate_tests(10**9), min_gamma(threads=1025), max_param(max_evaluations=10**6 + 1): the
#     programs' limits, as a ValueError with the programs' message, at once;
#   - learn(10**8) under ulimit -v 1000000: refused up front naming the memory;
#   - evaluate_tests(10**6) and SIGINT: KeyboardInterrupt within seconds.
# The package is the build's (BIN_DIR/../python); skipped when it was not built, and under
# AddressSanitizer.

py_path=$(cd "$bin/.." && pwd)/python

# run_py [-t SECONDS] [-p SHELL_CODE] CODE: runs `python3 -c CODE` with the build's package, as
# `run` runs a program (rc, c_out, c_err, c_prog "python3", c_ms; the checks of every run).
run_py() {
  local t=$run_timeout pre=""
  while [ $# -gt 0 ]; do
    case $1 in
      -t) t=$2 && shift 2 ;;
      -p) pre=$2 && shift 2 ;;
      *) break ;;
    esac
  done
  c_prog=python3 c_out=$c_dir/run.stdout c_err=$c_dir/run.stderr
  run_command "$t" "$pre" env "PYTHONPATH=$py_path" "$python" -c "$1"
  case $rc in
    134) problem "aborted (SIGABRT): $(head -c 120 "$c_err" | tr '\n' ' ')" ;;
    139) problem "crashed (SIGSEGV)" ;;
  esac
}

# expect_stdout PATTERN: stdout matches the extended regex PATTERN.
expect_stdout() {
  grep -q -E "$1" "$c_out" 2> /dev/null || problem "stdout does not match /$1/: $(head -c 200 "$c_out" | tr '\n' ' ')"
}

py_has_module() {
  if [ ! -d "$py_path/rrl" ]; then
    skip_case "the Python package was not built ($py_path/rrl)"
    return 1
  fi
  if [ $asan = 1 ]; then  # its runtime would have to be loaded before python3's
    skip_case "AddressSanitizer build: the module does not load into $python"
    return 1
  fi
}

class_python() {
  # A refusal prints "ValueError <message>"; anything else escapes as a traceback.
  local refused='import sys, rrl
def refused(call):
    try:
        call()
    except ValueError as e:
        print("ValueError", e)
    else:
        print("accepted")'

  begin "two threads learn(300) on one learner (the issue's command, 3 times): no crash, one refused"
  if py_has_module; then
    local i
    for i in 1 2 3; do
      run_py -t 60 "import rrl,threading;l=rrl.PendulumLearner('vg-robust',seed=1);t=[threading.Thread(target=l.learn,args=(300,)) for _ in range(2)];[x.start() for x in t];[x.join() for x in t]"
      expect_rc 0 || break
      grep -q "RuntimeError: PendulumLearner.learn: refused: learn() is running" "$c_err" ||
        problem "run $i: no refusal of the second learn(): $(tail -n 1 "$c_err")"
    done
    finish
  fi

  begin "load_controller of a 100 MB controller under ulimit -v 1000000: ValueError up front, no abort"
  if py_has_module; then
    if make_controller; then
      # The real controller with 100 MB of "0," in its provenance (a field the reader ignores).
      "$python" - "$CTRL" "$c_dir/big.json" << 'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["provenance"] = "@PAD@"
head, tail = json.dumps(j).split('"@PAD@"')
with open(sys.argv[2], "w") as f:
    f.write(head + "[" + "0," * 50_000_000 + "0]" + tail)
PY
      run_py -t $fast_timeout -p "ulimit -v 1000000" "$refused
refused(lambda: rrl.load_controller('$c_dir/big.json'))"
      expect_rc 0
      expect_stdout "^ValueError .*would need about .*this run may use"
      expect_fast
      rm -f "$c_dir/big.json"
    else
      problem "no controller file to test with"
    fi
    finish
  fi

  local -a limits=(
    "evaluate_tests(10**9)|l.evaluate_tests(10**9)|^ValueError tests: '1000000000' is out of range: must be 1 to 1000000$"
    "min_gamma(threads=1025)|rrl.min_gamma(threads=1025)|^ValueError threads: '1025' is out of range: must be 0 to 1024$"
    "max_param(max_evaluations=10**6 + 1)|rrl.max_param(l, 'm', max_evaluations=10**6 + 1)|^ValueError max_evaluations: '1000001' is out of range: must be 1 to 1000000$"
    "evaluate_tests(1, seed=-1)|l.evaluate_tests(1, seed=-1)|^ValueError seed: '-1' is not a whole number >= 0$"
  )
  local entry what call pattern
  for entry in "${limits[@]}"; do
    IFS='|' read -r what call pattern <<< "$entry"
    begin "$what: the programs' limit, ValueError at once"
    if py_has_module; then
      run_py -t $fast_timeout "$refused
l = rrl.PendulumLearner(seed=1)
refused(lambda: $call)"
      expect_rc 0
      expect_stdout "$pattern"
      expect_fast
      finish
    fi
  done

  begin "learn(10**8) under ulimit -v 1000000: refused up front naming the memory"
  if py_has_module; then
    run_py -t $fast_timeout -p "ulimit -v 1000000" "$refused
refused(lambda: rrl.PendulumLearner().learn(10**8))"
    expect_rc 0
    expect_stdout "^ValueError learn\(trials=100000000\) would need about 6\.4 GB, more than the [0-9]+ MB this run may use \(half of the 1\.0 GB of the address-space limit \(ulimit -v\)\)$"
    expect_fast
    finish
  fi

  begin "evaluate_tests(10**6), SIGINT after 1 s: KeyboardInterrupt within 3 s"
  if py_has_module; then
    run_py -t 30 "import os, signal, threading, time, rrl
l = rrl.PendulumLearner(seed=1)
l.learn(2)
threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT)).start()
start = time.monotonic()
try:
    l.evaluate_tests(10**6)
    print('returned')
except KeyboardInterrupt:
    print('KeyboardInterrupt after %.1f s' % (time.monotonic() - start))"
    expect_rc 0
    expect_stdout "^KeyboardInterrupt after (1|2|3)\.[0-9] s$"
    finish
  fi
}
