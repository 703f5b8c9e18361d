"""Learners from Python: learn() and a Python-driven learner (the step-level interface with a
numpy RK4 loop over the plant's f) end with the program's controller file, byte for byte."""

import json

import numpy as np
import pytest

import rrl
from conftest import learn_with_program, run_program, same_controller_files
from test_plants import python_rk4

TRIALS = 8  # enough for the terminal phase and the model to be exercised; the loop is Python


def python_driven_learning(learner, trials, query=False):
    """The learning trials of the program, simulated here: RK4 in numpy over plant.f. `query`:
    the learned functions are asked before every step (which must change nothing)."""
    plant, dt = learner.plant, learner.dt
    results = []
    for trial in range(trials):
        x = learner.initial_state()
        learner.begin_trial(x, learn=True, trial=trial)
        while not learner.trial_over:
            if query:
                learner.value(x + 0.1), learner.value_gradient(x), learner.greedy_action(x + 0.1)
            u, w = learner.act()
            x = python_rk4(plant, x, u, w, dt)
            learner.observe(x)
        results.append(learner.end_trial())
    return results


@pytest.mark.parametrize("scheme", ["vg-robust", "adc"])
def test_python_driven_learner_writes_the_programs_controller(scheme, tmp_path):
    expected = learn_with_program(tmp_path / "program", scheme, TRIALS, 11)
    learner = rrl.PendulumLearner(scheme, seed=11)
    results = python_driven_learning(learner, TRIALS)
    assert len(results) == TRIALS and all(r["duration"] > 0 for r in results)
    learner.save(tmp_path / "python.json")
    same_controller_files(expected, tmp_path / "python.json")


@pytest.mark.parametrize("scheme", ["vg-robust", "adc"])
def test_queries_during_a_trial_change_nothing(scheme, tmp_path):
    expected = learn_with_program(tmp_path / "program", scheme, TRIALS, 11)
    learner = rrl.PendulumLearner(scheme, seed=11)
    python_driven_learning(learner, TRIALS, query=True)
    learner.save(tmp_path / "python.json")
    same_controller_files(expected, tmp_path / "python.json")


def test_learn_in_cpp_writes_the_programs_controller_and_reports_progress(tmp_path):
    expected = learn_with_program(tmp_path / "program", "vg-standard", TRIALS, 3,
                                  "--setting", "eta=12.5", "--set", "m=1.2")
    learner = rrl.PendulumLearner("vg-standard", seed=3, settings={"eta": 12.5},
                                  plant={"m": 1.2})
    seen = []
    curve = learner.learn(TRIALS, progress=lambda trial, t_up: seen.append((trial, t_up)))
    assert curve["complete"] and curve["divergence"] is None
    assert [t for t, _ in seen] == list(range(TRIALS))
    np.testing.assert_array_equal([t_up for _, t_up in seen], curve["t_up"])
    assert curve["failed"].dtype == bool and curve["failed"].shape == (TRIALS,)
    learner.save(tmp_path / "python.json")
    same_controller_files(expected, tmp_path / "python.json")


def test_a_progress_callback_that_raises_stops_learning():
    learner = rrl.PendulumLearner("vg-robust")

    def stop(trial, t_up):
        raise KeyError("enough")

    with pytest.raises(KeyError, match="enough"):
        learner.learn(5, progress=stop)


def test_settings_are_those_of_the_setting_flag():
    learner = rrl.PendulumLearner("adc", gamma=0.6, settings={"eta": 20, "charge_noise": True,
                                                             "noise": "inside_output"})
    s = learner.settings
    assert (s["eta"], s["charge_noise"], s["noise"]) == (20.0, True, "inside_output")
    assert learner.gamma == pytest.approx(0.6, rel=1e-15)
    # The messages name the arguments (recipes/request.h's RequestNames), the values typed: a
    # number for a flag is refused as such, not read as the text "1".
    with pytest.raises(ValueError, match=r"^settings: unknown setting 'etta' \(known: "):
        rrl.PendulumLearner(settings={"etta": 1})
    with pytest.raises(ValueError, match=r"^settings charge_noise=maybe: "):
        rrl.PendulumLearner(settings={"charge_noise": "maybe"})
    with pytest.raises(ValueError, match=r"^settings charge_noise: the value must be true or false"):
        rrl.PendulumLearner(settings={"charge_noise": 1})
    with pytest.raises(ValueError, match=r"^settings eta: must be a number"):
        rrl.PendulumLearner(settings={"eta": True})
    with pytest.raises(ValueError, match=r"^plant m=-1: pendulum: parameter m = -1 kg"):
        rrl.PendulumLearner(plant={"m": -1})
    with pytest.raises(ValueError, match=r"^plant must be a dict of NAME: VALUE$"):
        rrl.PendulumLearner(plant=[("m", 1.2)])
    with pytest.raises(ValueError, match=r"^settings must be a dict of NAME: VALUE$"):
        rrl.PendulumLearner(settings="eta=20")
    with pytest.raises(ValueError, match=r"^plant must be a dict of NAME: VALUE$"):
        rrl.PendulumLearner().evaluate(plant=1.2)
    with pytest.raises(ValueError, match=r"unknown scheme 'robust'"):
        rrl.PendulumLearner("robust")
    with pytest.raises(ValueError, match=r"^gamma: '-1' is out of range: must be > 0 and "):
        rrl.PendulumLearner(gamma=-1)
    with pytest.raises(ValueError, match=r"^gamma is for the robust schemes"):
        rrl.PendulumLearner("vg-standard", gamma=0.5)
    with pytest.raises(ValueError, match=r"cart_pole_swing_up: unknown scheme 'adc'"):
        rrl.CartPoleLearner("adc")


def test_the_step_api_refuses_calls_out_of_order():
    learner = rrl.PendulumLearner("vg-robust")
    with pytest.raises(RuntimeError, match="no trial under way"):
        learner.act()
    with pytest.raises(RuntimeError, match="call act"):
        learner.observe([0.0, 0.0])
    with pytest.raises(ValueError, match="initial state must be finite"):
        learner.begin_trial([1e9, 0.0])
    learner.begin_trial([1.0, 0.0], learn=False)
    with pytest.raises(RuntimeError, match="a trial is under way"):
        learner.learn(1)
    learner.act()
    with pytest.raises(rrl.DivergenceError, match="the greedy trial diverged"):
        learner.observe([2e6, 0.0])
    assert issubclass(rrl.DivergenceError, RuntimeError)
    learner.end_trial()
    learner.learn(1)  # outside a trial again


def test_cart_pole_learner_acts_within_its_force_limit():
    learner = rrl.CartPoleLearner("vg-robust", input_gain="exact")
    learner.begin_trial(learner.start_at(np.pi), learn=True)
    u, w = learner.act()
    assert u.shape == (1,) and w.shape == (2,)
    assert abs(u[0]) < 20.0 and np.all(np.abs(w) < [1.0, 10.0])


def test_min_gamma_matches_the_program():
    flags = {"trials": 3, "controllers": 2, "required": 1, "seed": 4, "threads": 1,
             "max_evaluations": 4, "global_evaluations": 3, "xtol": 0.1}
    args = []
    for name, value in flags.items():
        args += ["--" + name.replace("_", "-"), value]
    expected = json.loads(run_program("robustness_search", "min-gamma", "--scheme", "vg-robust",
                                      "--quiet", *args))["nlopt"]
    got = rrl.min_gamma("vg-robust", **flags)
    assert got["evaluations"] == expected["evaluations"] <= 4
    assert [list(t) for t in got["tried"]] == expected["tried"]
    assert got["found"] == expected["found"] and got["value"] == expected["value"]
    assert got["learner_runs"] == expected["learner_runs"] > 0
    with pytest.raises(ValueError, match="scheme must be adc or vg-robust"):
        rrl.min_gamma("vg-standard", trials=1)
