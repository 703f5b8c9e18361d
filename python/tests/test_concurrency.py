"""Python as safe as the programs, concurrency (docs/PYTHON.md#safety, issue 31): one learner
refuses a second call while learn() runs on it, with a clear RuntimeError, instead of tearing
its state; what runs before the rule holds runs in a child interpreter (safety_util.child)."""

import re
import threading

import numpy as np
import pytest

import rrl
from safety_util import CHILD_TIMEOUT_S, child


# ------------------------------------------------------------------------------- concurrency

def test_two_threads_learning_one_learner_end_cleanly():
    """The issue's segfault: two threads call learn() on one learner. One learns, the other is
    refused with a RuntimeError naming the object and the call; never a crash."""
    r = child("""
        import threading, rrl
        for attempt in range(3):
            l = rrl.PendulumLearner('vg-robust', seed=1)
            errors = []
            def run():
                try:
                    l.learn(40)
                except RuntimeError as e:
                    errors.append(str(e))
            t = [threading.Thread(target=run) for _ in range(2)]
            [x.start() for x in t]
            [x.join() for x in t]
            print(len(errors), errors[0] if errors else '')
    """)
    assert r.returncode == 0, r.stderr
    counts = []
    for line in r.stdout.splitlines():
        count, _, message = line.partition(" ")
        # Both may succeed one after the other if the first ended before the second began.
        assert count in ("0", "1"), line
        if count == "1":
            assert message.startswith("PendulumLearner.learn: refused: learn() is running"), line
        counts.append(count)
    assert len(counts) == 3 and "1" in counts, r.stdout  # 40 trials outlast a thread's start


def test_queries_while_learn_runs_are_refused_not_torn():
    """Another thread asking the learner all along while it learns: every call is refused
    until learn() returns, none reads half-updated weights or crashes."""
    r = child("""
        import threading, rrl
        l = rrl.PendulumLearner('vg-robust', seed=1)
        x = l.start_at(1.0)
        done, refused, answered = threading.Event(), [0], [0]
        def ask():
            while not done.is_set():
                for call in (lambda: l.value(x), lambda: l.evaluate(), l.to_json, l.copy):
                    try:
                        call()
                        answered[0] += 1
                    except RuntimeError as e:
                        assert 'refused: learn() is running' in str(e), e
                        refused[0] += 1
        t = threading.Thread(target=ask)
        t.start()
        l.learn(40)
        done.set()
        t.join()
        print(refused[0] > 0)
    """)
    assert r.returncode == 0 and r.stdout == "True\n", (r.returncode, r.stdout, r.stderr[-400:])


class PausedLearning:
    """learn(trials) on a thread of its own, held in its progress callback after the first
    trial until release(): meanwhile the learner is busy, deterministically."""

    def __init__(self, learner, trials=3, inside=None):
        self.learner, self.inside = learner, inside
        self.started, self.go_on = threading.Event(), threading.Event()
        self.errors, self.inside_results = [], []
        self.thread = threading.Thread(target=self._run, args=(trials,))

    def _progress(self, trial, t_up):
        if trial == 0:
            if self.inside:
                self.inside_results.extend(self.inside(self.learner))
            self.started.set()
            self.go_on.wait(CHILD_TIMEOUT_S)

    def _run(self, trials):
        try:
            self.curve = self.learner.learn(trials, progress=self._progress)
        except BaseException as e:  # noqa: B902 - reported to the test
            self.errors.append(e)

    def __enter__(self):
        self.thread.start()
        assert self.started.wait(CHILD_TIMEOUT_S)
        return self

    def __exit__(self, *exc):
        self.go_on.set()
        self.thread.join()
        assert not self.errors, self.errors


def busy_calls(learner, controller_file):
    """Every call on a learner, by name: each must be refused while learn() runs elsewhere."""
    x = learner.start_at(1.0)

    def set_environment():
        learner.environment = rrl.Pendulum(m=2.0)

    return {
        "learn": lambda: learner.learn(1),
        "initial_state": learner.initial_state,
        "begin_trial": lambda: learner.begin_trial(x),
        "act": learner.act,
        "observe": lambda: learner.observe(x),
        "end_trial": learner.end_trial,
        "greedy_action": lambda: learner.greedy_action(x),
        "value": lambda: learner.value(x),
        "value_gradient": lambda: learner.value_gradient(x),
        "input_gain": lambda: learner.input_gain(x),
        "closed_loop_jacobian": lambda: learner.closed_loop_jacobian(x),
        "evaluate": lambda: learner.evaluate(),
        "evaluate_tests": lambda: learner.evaluate_tests(1),
        "save": lambda: learner.save(controller_file),
        "to_json": learner.to_json,
        "copy": learner.copy,
        "environment": set_environment,
        "max_param": lambda: rrl.max_param(learner, "m", max_evaluations=1,
                                           global_evaluations=1),
        "min_param": lambda: rrl.min_param(learner, "m", max_evaluations=1,
                                           global_evaluations=1),
        "memory_bytes": learner.memory_bytes,
    }


def test_every_call_is_refused_while_learn_runs_on_another_thread(tmp_path):
    learner = rrl.PendulumLearner("vg-robust", seed=2)
    calls = busy_calls(learner, tmp_path / "c.json")
    with PausedLearning(learner):
        for name, call in calls.items():
            with pytest.raises(RuntimeError) as e:
                call()
            assert re.match(rf"PendulumLearner\.{name}: refused: learn\(\) is running on this "
                            r"learner in another thread", str(e.value)), (name, str(e.value))
        # What learn() does not change may be read: what the learner was made with.
        assert learner.scheme == "vg-robust" and learner.seed == 2
    assert not (tmp_path / "c.json").exists()
    learner.value(learner.start_at(1.0))  # free again


def test_the_progress_callback_may_query_but_not_mutate():
    def inside(learner):
        x = learner.start_at(1.0)
        out = [learner.value(x), learner.greedy_action(x), learner.evaluate()["t_up"]]
        for mutate in (lambda: learner.learn(1), lambda: learner.begin_trial(x),
                       learner.initial_state):
            try:
                mutate()
                out.append("allowed")
            except RuntimeError as e:
                out.append(str(e))
        return out

    learner = rrl.PendulumLearner("vg-robust", seed=2)
    with PausedLearning(learner, inside=inside) as p:
        pass
    value, action, t_up, *refusals = p.inside_results
    assert np.isfinite(value) and len(action) == 2 and t_up >= 0
    for message, call in zip(refusals, ("learn", "begin_trial", "initial_state")):
        assert message.startswith(f"PendulumLearner.{call}: refused: called from the progress "
                                  "callback of learn()"), message


@pytest.mark.parametrize("scheme", ["vg-robust", "adc"])
def test_queries_from_the_progress_callback_leave_the_learning_unchanged(scheme):
    alone = rrl.PendulumLearner(scheme, seed=3)
    alone.learn(4)
    learner = rrl.PendulumLearner(scheme, seed=3)

    def queries(trial, t_up):
        x = learner.start_at(1.0 + trial)
        learner.value(x), learner.greedy_action(x), learner.value_gradient(x)
        learner.closed_loop_jacobian(x), learner.input_gain(x), learner.evaluate()

    learner.learn(4, progress=queries)
    assert learner.to_json() == alone.to_json()


def test_a_refused_call_leaves_the_learning_unchanged():
    alone = rrl.PendulumLearner("vg-robust", seed=5)
    alone.learn(3)
    learner = rrl.PendulumLearner("vg-robust", seed=5)
    with PausedLearning(learner, trials=3):
        with pytest.raises(RuntimeError):
            learner.learn(2)
        with pytest.raises(RuntimeError):
            learner.initial_state()
    assert learner.to_json() == alone.to_json()


def test_a_copy_is_a_learner_of_its_own():
    learner = rrl.PendulumLearner("vg-robust", seed=5)
    other = learner.copy()
    with PausedLearning(learner):
        other.learn(1)  # the copy is free while the original learns
        other.value(other.start_at(1.0))


def test_cart_pole_learners_refuse_too():
    learner = rrl.CartPoleLearner("vg-robust", seed=1)
    with PausedLearning(learner, trials=2):
        with pytest.raises(RuntimeError, match=r"^CartPoleLearner\.value: refused: learn\(\)"):
            learner.value(learner.start_at(1.0))
