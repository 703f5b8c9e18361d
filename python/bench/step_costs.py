"""The cost of one step from Python (docs/PERFORMANCE.md, "Python"): microseconds per step of
  - a Python-driven learner: act(), plant.rk4_step(...), observe(x) (the step-level API);
  - env.step((u, w)) of rrl.PendulumSwingUpEnv with the adversary channel.
Each over at least STEPS steps, the median of REPEATS repeats (time.perf_counter).

Usage: PYTHONPATH=build/python /usr/bin/python3 python/bench/step_costs.py [STEPS] [REPEATS]
"""
import statistics
import sys
import time

import rrl


def learn_from_python(steps):
    learner = rrl.PendulumLearner("vg-robust", seed=1)
    plant, dt, done = learner.plant, learner.dt, 0
    start = time.perf_counter()
    while done < steps:
        x = learner.initial_state()
        learner.begin_trial(x, learn=True, trial=0)
        while not learner.trial_over:
            u, w = learner.act()
            x = plant.rk4_step(x, u, w, dt=dt)
            learner.observe(x)
            done += 1
        learner.end_trial()
    return time.perf_counter() - start, done


def env_steps(steps):
    env = rrl.PendulumSwingUpEnv()
    env.reset(seed=1)
    u, w = env.action_space.sample(), env.adversary_action_space.sample()
    start = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step((u, w))
        if terminated or truncated:
            env.reset()
    return time.perf_counter() - start, steps


def main(argv):
    steps = int(argv[1]) if len(argv) > 1 else 20000
    repeats = int(argv[2]) if len(argv) > 2 else 5
    for name, run in [("Python-driven learner", learn_from_python),
                      ("env.step((u, w))", env_steps)]:
        per_step = []
        for _ in range(repeats):
            seconds, done = run(steps)
            per_step.append(1e6 * seconds / done)
        print(f"{name:24s} {statistics.median(per_step):7.2f} us per step "
              f"(median of {repeats}, {min(per_step):.2f} to {max(per_step):.2f})")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
