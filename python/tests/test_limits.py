"""Python as safe as the programs, limits (docs/PYTHON.md#safety, issue 31): every limit of the
programs' flags applies to the same Python argument with the programs' message, every long call
stops on Ctrl-C with KeyboardInterrupt, and memory is checked up front (ValueError with the
programs' message) or, when it still runs out, is a clean MemoryError rather than an aborted
interpreter. What may crash or hang runs in a child interpreter (safety_util.child)."""

import os
import pathlib
import re
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import rrl
from conftest import BIN
from safety_util import ENV, INSIDE_CALL_S, STOP_S, child


# ------------------------------------------------------------------------------------ limits

def program_refusal(program, *args):
    """The programs' message for a flag's value: stderr without "PROGRAM: error: --FLAG: "."""
    r = subprocess.run([str(BIN / program), *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 2, (program, args, r.stderr)
    m = re.match(rf"{program}: error: (?:[a-z-]+: )?--[a-z0-9-]+: (.*)\n$", r.stderr)
    assert m, r.stderr
    return m.group(1)


def needs_programs():
    if not (BIN / "evaluate").exists():
        pytest.skip(f"the programs are not built in {BIN}")


@pytest.fixture(scope="module")
def controller(robust_controller):
    return rrl.load_controller(robust_controller)


# (Python call, its argument, the bad value, the program and the flag it stands for)
LIMITS = [
    ("evaluate_tests", "tests", 10**9, "evaluate", ["--tests"]),
    ("evaluate_tests", "tests", 10**6 + 1, "evaluate", ["--tests"]),
    ("evaluate_tests", "tests", 0, "evaluate", ["--tests"]),
    ("evaluate_tests", "seed", -1, "evaluate", ["--tests", 1, "--seed"]),
    ("evaluate_tests", "seed", 2**64, "evaluate", ["--tests", 1, "--seed"]),
    ("evaluate_tests", "duration", -1.0, "evaluate", ["--tests", 1, "--duration"]),
    ("evaluate", "theta0", 101.0, "evaluate", ["--theta0"]),
    ("evaluate", "duration", 0.0, "evaluate", ["--duration"]),
    ("max_param", "theta0", -100.5, "robustness_search", ["max-param", "--param", "m",
                                                          "--theta0"]),
    ("max_param", "max_evaluations", 10**6 + 1, "robustness_search",
     ["max-param", "--param", "m", "--max-evaluations"]),
    ("max_param", "global_evaluations", 0, "robustness_search",
     ["max-param", "--param", "m", "--global-evaluations"]),
    ("max_param", "xtol", 0.0, "robustness_search", ["max-param", "--param", "m", "--xtol"]),
    ("min_param", "max_evaluations", 2 * 10**6, "robustness_search",
     ["min-param", "--param", "m", "--max-evaluations"]),
    ("min_gamma", "threads", 1025, "robustness_search", ["min-gamma", "--threads"]),
    ("min_gamma", "controllers", 100_001, "robustness_search", ["min-gamma", "--controllers"]),
    ("min_gamma", "trials", 2**31, "robustness_search", ["min-gamma", "--trials"]),
    ("min_gamma", "max_evaluations", 10**6 + 1, "robustness_search",
     ["min-gamma", "--max-evaluations"]),
    ("min_gamma", "global_evaluations", 10**6 + 1, "robustness_search",
     ["min-gamma", "--global-evaluations"]),
    ("min_gamma", "seed", -3, "robustness_search", ["min-gamma", "--seed"]),
    ("min_gamma", "gamma_lo", 0.0, "robustness_search", ["min-gamma", "--gamma-lo"]),
    ("min_gamma", "required", 0, "robustness_search", ["min-gamma", "--required"]),
    ("learn", "trials", 0, "pendulum_swingup", ["--out", "/nonexistent", "--trials"]),
    ("learn", "trials", 2**31, "pendulum_swingup", ["--out", "/nonexistent", "--trials"]),
    ("PendulumLearner", "seed", -1, "pendulum_swingup", ["--out", "/nonexistent", "--seed"]),
    ("PendulumLearner", "gamma", -1.0, "pendulum_swingup", ["--out", "/nonexistent",
                                                            "--gamma"]),
    ("CartPoleLearner", "w_max", [1.0, 2e6], "cartpole_swingup", ["--out", "/nonexistent",
                                                                  "--w-max"]),
]


def python_call(controller, call, argument, value):
    kwargs = {argument: value}
    if call == "evaluate_tests":
        kwargs.setdefault("tests", 1)
        return lambda: controller.evaluate_tests(**kwargs)
    if call == "evaluate":
        return lambda: controller.evaluate(**kwargs)
    if call in ("max_param", "min_param"):
        return lambda: getattr(rrl, call)(controller, "m", **kwargs)
    if call == "min_gamma":
        return lambda: rrl.min_gamma("vg-robust", **kwargs)
    if call == "learn":
        return lambda: rrl.PendulumLearner().learn(value)
    return lambda: getattr(rrl, call)(**kwargs)


# A refusal comes before any work: at once. A call that is accepted instead may run for hours
# (evaluate_tests(10**9)), so it runs on a daemon thread and the test gives up after this.
ACCEPTED_S = 10


def refusal(call):
    """The exception `call()` raises; fails the test if it returns or still runs after
    ACCEPTED_S (then its thread is left to the end of the process)."""
    out = []

    def run():
        try:
            call()
            out.append(None)
        except BaseException as e:  # noqa: B902 - the test looks at it
            out.append(e)

    t = threading.Thread(target=run, daemon=True)
    t.start()
    t.join(ACCEPTED_S)
    if t.is_alive():
        pytest.fail(f"accepted: still running after {ACCEPTED_S} s")
    assert out[0] is not None, "accepted: the call returned"
    return out[0]


def flag_text(value):
    return ",".join(map(str, value)) if isinstance(value, list) else str(value)


@pytest.mark.parametrize("call, argument, value, program, flags", LIMITS,
                         ids=[f"{c}-{a}={v}" for c, a, v, _, _ in LIMITS])
def test_every_limit_of_the_programs_applies_with_their_message(
        controller, robust_controller, call, argument, value, program, flags):
    needs_programs()
    args = list(flags) + [flag_text(value)]
    if program in ("evaluate", "robustness_search") and "min-gamma" not in flags:
        args = (args[:1] if program == "robustness_search" else []) + \
            ["--controller", robust_controller] + \
            (args[1:] if program == "robustness_search" else args)
    expected = program_refusal(program, *args)
    error = refusal(python_call(controller, call, argument, value))
    assert isinstance(error, ValueError) and str(error) == f"{argument}: {expected}", error


def test_the_largest_values_allowed_are_accepted(controller):
    """The limits are the programs' bounds, not less: the largest values pass the checks (the
    call is then ended by its own budget, or refused by the memory check, not by a limit)."""
    got = rrl.max_param(controller, "m", max_evaluations=1, global_evaluations=1, theta0=100.0)
    assert got["evaluations"] == 1
    # In a child: were the memory check missing, this would learn on 1024 threads.
    r = child("""
        import rrl
        try:
            rrl.min_gamma("vg-robust", trials=2**31 - 1, controllers=100_000, threads=1024,
                          max_evaluations=10**6, global_evaluations=10**6)
        except ValueError as e:
            print(e)
    """, timeout=20)
    assert r.returncode == 0, r.stderr
    assert re.match(r"--trials 2147483647 would need about \S+ \S+, more than", r.stdout), r.stdout


def test_a_seed_range_beyond_64_bits_is_refused():
    with pytest.raises(ValueError, match=r"^--seed 18446744073709551615: the seeds of 2 runs"):
        rrl.min_gamma("vg-robust", seed=2**64 - 1, controllers=2, required=1, trials=1)


# --------------------------------------------------------------------------------- Ctrl-C

def interrupted(setup, call):
    """Runs `setup` then `call` in a child, sends SIGINT once the call runs; asserts that the
    child ends within STOP_S with KeyboardInterrupt raised by the call."""
    code = f"""
        import sys, rrl
        {setup}
        print("calling", flush=True)
        try:
            {call}
        except KeyboardInterrupt:
            print("KeyboardInterrupt", flush=True)
            sys.exit(42)
        print("returned", flush=True)
    """
    p = subprocess.Popen([sys.executable, "-c", textwrap.dedent(code)], env=ENV,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline() == "calling\n", p.stderr.read()
        time.sleep(INSIDE_CALL_S)
        assert p.poll() is None, "the call ended before the signal: " + p.stderr.read()
        start = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=STOP_S)
        elapsed = time.monotonic() - start
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        pytest.fail(f"`{call}` went on for {STOP_S} s after SIGINT")
    assert p.returncode == 42 and out == "KeyboardInterrupt\n", (p.returncode, out, err)
    assert elapsed < STOP_S


PENDULUM = "l = rrl.PendulumLearner('vg-robust', seed=1)"
CONTROLLER = ("l = rrl.PendulumLearner('vg-robust', seed=1)\n"
              "        l.learn(2)")


def test_learn_stops_on_ctrl_c():
    interrupted(PENDULUM, "l.learn(10**6)")


def test_evaluate_tests_stops_on_ctrl_c():
    interrupted(CONTROLLER, "l.evaluate_tests(10**6)")


def test_a_long_greedy_trial_stops_on_ctrl_c():
    interrupted(CONTROLLER, "l.evaluate(duration=1e5)")


def test_max_param_stops_on_ctrl_c():
    interrupted(CONTROLLER, "rrl.max_param(l, 'm', theta0=0.0, upper=1e6, xtol=1e-6, "
                            "max_evaluations=10**6, global_evaluations=10**6)")


def test_min_gamma_stops_on_ctrl_c():
    interrupted("", "rrl.min_gamma('vg-robust', trials=10**6, controllers=2, required=1, "
                    "threads=2)")


def test_a_call_after_ctrl_c_works_again():
    r = child("""
        import os, signal, threading, rrl
        l = rrl.PendulumLearner('vg-robust', seed=1)
        l.learn(2)
        threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT)).start()
        try:
            l.evaluate_tests(10**6)
        except KeyboardInterrupt:
            print("stopped")
        print(l.evaluate_tests(3)["tests"])
    """)
    assert r.returncode == 0 and r.stdout == "stopped\n3\n", (r.stdout, r.stderr)


# --------------------------------------------------------------------------------- memory

# An address space for a child Python with numpy and rrl (under 0.1 GB mapped) and little room
# beyond: the memory check sees it as the available memory (RLIMIT_AS), half of it usable.
SMALL_ADDRESS_SPACE = 1_000_000_000


def test_learning_too_many_trials_is_refused_up_front():
    r = child("""
        import rrl
        try:
            rrl.PendulumLearner().learn(10**8)
        except ValueError as e:
            print(e)
    """, address_space=SMALL_ADDRESS_SPACE, timeout=20)
    assert r.returncode == 0, r.stderr
    assert re.match(r"^learn\(trials=100000000\) would need about 6\.4 GB, more than the \S+ \S+ "
                    r"this run may use \(half of the \S+ \S+ of the address-space limit "
                    r"\(ulimit -v\)\)\n$", r.stdout), r.stdout


def test_min_gamma_is_refused_up_front_as_the_program_refuses_it():
    needs_programs()
    r = child(f"""
        import subprocess, rrl
        p = subprocess.run([{str(BIN / "robustness_search")!r}, "min-gamma", "--trials",
                            "100000000", "--threads", "2", "--controllers", "2", "--required", "1"],
                           capture_output=True, text=True)
        print(p.returncode, p.stderr.strip())
        try:
            rrl.min_gamma("vg-robust", trials=10**8, threads=2, controllers=2, required=1)
        except ValueError as e:
            print(e)
    """, address_space=SMALL_ADDRESS_SPACE, timeout=20)
    assert r.returncode == 0, r.stderr
    program, python = r.stdout.splitlines()
    code, _, message = program.partition(" ")
    assert code == "2" and message.startswith("robustness_search: error: --trials 100000000 "
                                              "would need about"), program
    # The same estimate (the numbers); the limit is the child's own either way.
    assert re.sub(r"more than .*", "", python) == \
        re.sub(r"more than .*", "", message.split(": error: ")[1]), (program, python)


def test_a_long_trace_is_refused_up_front():
    r = child("""
        import rrl
        l = rrl.PendulumLearner()
        try:
            l.evaluate(duration=1e5 - 1, trace=True)
        except ValueError as e:
            print(e)
    """, address_space=SMALL_ADDRESS_SPACE, timeout=20)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("evaluate(trace=True) would need about"), r.stdout


def huge_controller(path, side):
    """A controller file of the pendulum with a critic of side x side bases, all weights 0
    (which the reader accepts), written from a small learner's file: about 4 side^2 bytes."""
    import json
    file = json.loads(rrl.PendulumLearner("vg-standard", input_gain="exact").to_json())
    for axis in file["critic"]["axes"]:
        axis["count"] = side
    file["critic"]["weights"] = "WEIGHTS"
    text = json.dumps(file).replace('"WEIGHTS"', "[[" + "0.0," * (side * side - 1) + "0.0]]")
    pathlib.Path(path).write_text(text)


def test_a_huge_controller_file_is_a_python_exception_not_an_abort(tmp_path):
    """Item 8: a 100 MB controller file under a small address space ends in a Python
    exception (here the refusal up front, by the programs' reader), never in std::terminate."""
    path = tmp_path / "huge.json"
    huge_controller(path, 3200)  # 41 MB: the 100 MB under 1 GB, scaled to half
    assert path.stat().st_size > 40_000_000
    r = child(f"""
        import rrl
        try:
            rrl.load_controller({str(path)!r})
            print("loaded")
        except (ValueError, MemoryError) as e:
            print(type(e).__name__, e)
    """, address_space=SMALL_ADDRESS_SPACE // 2, timeout=60)
    assert r.returncode == 0, (r.returncode, r.stderr[-500:])
    # The programs' reader and its message (rrl/study/controller_file.h).
    assert re.match(rf"ValueError reading --controller {re.escape(str(path))} \(41 MB of JSON\) "
                    r"would need about \S+ \S+, more than the 250 MB this run may use \(half of "
                    r"the 500 MB of the address-space limit \(ulimit -v\)\)\n$", r.stdout), r.stdout


def test_memory_running_out_anyway_is_a_memory_error_of_one_line():
    """Where no check stands before an allocation (here Eigen's copy of a 650 MB matrix),
    std::bad_alloc is MemoryError("out of memory"), and the interpreter goes on."""
    r = child("""
        import numpy as np, rrl
        a = np.zeros((9000, 9000))  # mapped, never touched
        try:
            rrl.hinf_norm(a, [[1.0]], [[1.0]])
        except MemoryError as e:
            print(repr(str(e)))
        print(rrl.PendulumLearner().evaluate()["t_up"] >= 0)
    """, address_space=SMALL_ADDRESS_SPACE, timeout=20)
    assert r.returncode == 0 and r.stdout == "'out of memory'\nTrue\n", (r.stdout, r.stderr)
