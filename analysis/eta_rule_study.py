#!/usr/bin/env python3
"""The study behind kDefaultNormalizedEta (include/rrl/learn/settings.h): under eta_rule =
feature_energy, how well each normalised rate eta (η = eta / E|φ|²) learns on three grids: the
DC-motor example's 21×21×7 (examples/dc_motor), the pendulum recipe's 21×21 and the cart-pole
recipe's 7×7×21×21 (docs/TUTORIAL.md#the-critics-learning-rate prints the table).

    analysis/eta_rule_study.py --bin BUILD/bin --dc-motor DC_MOTOR_BINARY --out WORK
        [--etas 1,1.5,2,3,4,6] [--seeds 5] [--cartpole-seeds 3] [--trials 1000] [--threads 2]

For each eta and task it learns controllers with seeds 1..N and reports the mean t_up of the
last 100 learning trials and how many controllers swing up greedily: from rest at the test
angle 5π/6 (pendulum, DC motor: t_up > 5 s), or, for the cart-pole, the mean success rate of
`evaluate --tests 20 --seed 1`. Every run is deterministic for its seeds; results are printed
as a Markdown table and written to WORK/eta_rule_study.json. Bad arguments exit 2.
"""

import argparse
import json
import os
import subprocess
import sys


def run(command):
    """Runs a command, returns its stdout; a failure ends the study with the command's stderr."""
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"eta_rule_study: {' '.join(command)} failed ({done.returncode}): "
                 f"{done.stderr.strip()}")
    return done.stdout


def bad_input(message):
    """Bad arguments: one line on stderr, exit 2 (as rrl's programs)."""
    print(f"eta_rule_study: error: {message}", file=sys.stderr)
    sys.exit(2)


def learn_and_evaluate(learn, evaluate, scheme, eta, controllers, a, out, evaluate_args):
    """Learns `controllers` controllers of a program (the command `learn`, e.g. pendulum_swingup
    or dc_motor learn) at this eta into `out`, and runs each through `evaluate` (evaluate, or
    dc_motor evaluate) with `evaluate_args`. Returns the mean t_up of the last 100 trials over
    the controllers, the sum of their greedy scores (success 1/0, or --tests' success rate) and
    the number of controllers; a controller whose learning diverged scores 0."""
    run(learn + ["--scheme", scheme, "--setting", "eta_rule=feature_energy", "--setting",
                 f"eta={eta}", "--trials", str(a.trials), "--controllers", str(controllers),
                 "--seed", "1", "--threads", str(a.threads), "--quiet", "--out", out,
                 "--replace"])
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    scores = []
    for c in summary["per_controller"]:
        if c.get("diverged"):
            scores.append(0.0)
            continue
        controller = os.path.join(out, f"controller-{c['index']}.json")
        result = json.loads(run(evaluate + ["--controller", controller] + evaluate_args)
                            .strip().splitlines()[-1])
        scores.append(result["success_rate"] if "success_rate" in result
                      else float(result["success"]))
    return summary["mean_t_up_last_100"], sum(scores), len(scores)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--bin", required=True, help="rrl's build/bin")
    p.add_argument("--dc-motor", required=True, help="the built examples/dc_motor program")
    p.add_argument("--out", required=True, help="folder for the runs (created)")
    p.add_argument("--etas", default="1,1.5,2,3,4,6")
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--cartpole-seeds", type=int, default=3)
    p.add_argument("--trials", type=int, default=1000)
    p.add_argument("--threads", type=int, default=2)
    a = p.parse_args()
    try:
        etas = [float(e) for e in a.etas.split(",")]
    except ValueError:
        bad_input(f"--etas must be comma-separated numbers, not '{a.etas}'")
    if a.seeds < 1 or a.cartpole_seeds < 1 or a.trials < 100 or a.threads < 1:
        bad_input("--seeds, --cartpole-seeds and --threads must be >= 1, --trials >= 100")
    os.makedirs(a.out, exist_ok=True)
    program = lambda name: [os.path.join(a.bin, name)]
    cases = [("dc_motor vg-robust", [a.dc_motor, "learn"], [a.dc_motor, "evaluate"], "vg-robust",
              a.seeds, []),
             ("dc_motor vg-standard", [a.dc_motor, "learn"], [a.dc_motor, "evaluate"],
              "vg-standard", a.seeds, []),
             ("pendulum vg-robust", program("pendulum_swingup"), program("evaluate"), "vg-robust",
              a.seeds, []),
             ("cart-pole vg-robust", program("cartpole_swingup"), program("evaluate"),
              "vg-robust", a.cartpole_seeds, ["--tests", "20", "--seed", "1"])]
    tasks = [(name, lambda e, c=(name, learn, evaluate, scheme, n, args): learn_and_evaluate(
        c[1], c[2], c[3], e, c[4], a, os.path.join(a.out, f"{c[0].replace(' ', '-')}-{e:g}"),
        c[5])) for name, learn, evaluate, scheme, n, args in cases]
    results = {name: {} for name, _ in tasks}
    print("| eta | " + " | ".join(name for name, _ in tasks) + " |")
    print("|---|" + "---|" * len(tasks))
    for eta in etas:
        cells = []
        for name, learn in tasks:
            t_up, successes, n = learn(eta)
            results[name][str(eta)] = {"mean_t_up_last_100": t_up, "greedy": successes, "of": n}
            cells.append(f"{t_up:.1f} s, {successes:g}/{n}")
        print(f"| {eta:g} | " + " | ".join(cells) + " |", flush=True)
    with open(os.path.join(a.out, "eta_rule_study.json"), "w") as f:
        json.dump({"args": vars(a), "results": results}, f, indent=1)


if __name__ == "__main__":
    main()
