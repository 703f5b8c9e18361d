#!/usr/bin/python3
"""Draw Fig. 8 of Morimoto & Doya (2005): cart-pole swing-up success rate against pole mass.

    plot_fig8.py ROBUST_DIR STANDARD_DIR [--evaluate PATH] [--masses M,M,...] [--tests N]
                 [--seed S] [--jobs J] [--png PATH]

ROBUST_DIR and STANDARD_DIR are cartpole_swingup output folders of the schemes vg-robust and
vg-standard. For every controller of both folders and every pole mass m_p (default 0.10 to
0.35 kg in steps of 0.05, the paper's) the script runs

    build/bin/evaluate --controller FILE --tests N --seed S --set mp=M

(greedy, no noise, no disturber; N trials of 20 s from θ(0) ~ U(-π, π), the rest zero; success:
t_up > 5 s with t_up the time with |θ| < 12°). Every controller and mass sees the same N initial
angles (the same seed S), so the schemes are compared on the same starts. The figure shows the
mean success rate over the controllers of each scheme against m_p, with the spread over the
controllers (bars: the range, boxes: the standard deviation), the paper's values at 0.35 kg, and
the training mass.

Writes, next to the PNG (default: fig8.png in the folder above ROBUST_DIR):
  fig8_rates.csv    one row per scheme, controller and mass: seed, successes, tests, rate
  fig8_rates.json   the same with the means, standard deviations, the commands and the checks
                    of the issue's targets (robust >= standard at every mass, robust >= 70 % at
                    0.35 kg)

Exit status: 0 success, 2 missing or malformed input (one-line message), 1 other failures
(e.g. evaluate fails).
"""

import argparse
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import pendulum_common as pc

PROGRAM = "plot_fig8.py"
MASSES = (0.10, 0.15, 0.20, 0.25, 0.30, 0.35)  # kg (4.3)
TRAINING_MASS = 0.10
PAPER_AT_035 = {"vg-robust": 0.80, "vg-standard": 0.30}  # "about 80 %" and "about 30 %" (4.3)
TARGET_ROBUST_AT_035 = 0.70
NAMES = {"vg-robust": "robust", "vg-standard": "standard"}
COLORS = {"vg-robust": "C0", "vg-standard": "C1"}


def parse_masses(text):
    try:
        masses = [float(x) for x in text.split(",")]
    except ValueError:
        raise pc.InputError(f"--masses {text!r}: not a comma-separated list of numbers")
    if not masses or any(not (m > 0 and np.isfinite(m)) for m in masses):
        raise pc.InputError(f"--masses {text!r}: masses must be finite and > 0")
    return sorted(set(masses))


def draw(stats, masses, facts, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.6, 6.0))
    width = 0.012
    for offset, scheme in ((-0.5, "vg-robust"), (0.5, "vg-standard")):
        st = stats[scheme]
        x = np.array(masses) + offset * width * 0.9
        rates = 100 * np.array(st["rates"])  # controllers × masses
        mean, sd = rates.mean(axis=0), rates.std(axis=0)
        ax.vlines(x, rates.min(axis=0), rates.max(axis=0), color=COLORS[scheme], lw=1.0,
                  alpha=0.6)
        for xi, m, s in zip(x, mean, sd):
            ax.add_patch(plt.Rectangle((xi - width / 2.6, max(0, m - s)), width / 1.3,
                                       min(100, m + s) - max(0, m - s), color=COLORS[scheme],
                                       alpha=0.22, lw=0))
        ax.plot(x, mean, "o-", color=COLORS[scheme], lw=1.8,
                label=f"{NAMES[scheme]} ({st['controllers']} controllers, {st['seeds']})")
        ax.plot([0.35], [100 * PAPER_AT_035[scheme]], marker="*", ms=13, ls="none",
                color=COLORS[scheme], mec="k", mew=0.6,
                label=f"paper, {NAMES[scheme]}: about {100 * PAPER_AT_035[scheme]:.0f} % at 0.35 kg")
    ax.axvline(TRAINING_MASS, color="0.5", ls=":", lw=1.0)
    ax.text(TRAINING_MASS - 0.002, 2, "training mass", color="0.4", fontsize=8.5, rotation=90,
            va="bottom", ha="right")
    ax.set_xlim(min(masses) - 0.03, max(masses) + 0.03)
    ax.set_ylim(0, 104)
    ax.set_xticks(masses)
    ax.set_xlabel(r"pole mass $m_p$ [kg]")
    ax.set_ylabel("success rate [%]  (t_up > 5 s, |θ| < 12°)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, fontsize=8.5,
              frameon=False)
    ax.set_title(f"Fig. 8 reproduction: cart-pole swing-up after {facts['trials']} trials\n"
                 f"{facts['tests']} tests per controller and mass from θ(0) ~ U(-π, π) "
                 f"(seed {facts['seed']}); line: mean, box: ±1 sd, bar: range", fontsize=10)
    fig.tight_layout()
    pc.save_png(fig, png)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Draw Fig. 8 (cart-pole success rate against "
                                     "pole mass, robust against standard controllers).")
    pc.add_pair_arguments(parser, "cartpole_swingup")
    parser.add_argument("--masses", default=",".join(f"{m:g}" for m in MASSES),
                        help="pole masses [kg], comma-separated (default: 0.1 to 0.35 by 0.05)")
    parser.add_argument("--tests", type=int, default=100, help="test trials per controller and "
                        "mass (default 100)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the test starts (default 1)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="evaluate processes at once (default: all cores)")
    parser.add_argument("--png", metavar="PATH",
                        help="output PNG (default: fig8.png in the folder above ROBUST_DIR)")
    args = parser.parse_args(argv)

    def body():
        masses = parse_masses(args.masses)
        if args.tests < 1 or args.seed < 0 or args.jobs < 1:
            raise pc.InputError("--tests and --jobs must be >= 1, --seed >= 0")
        dirs = {"vg-robust": args.robust, "vg-standard": args.standard}
        runs = pc.read_pair(args.robust, args.standard, "cart_pole_swing_up")
        pc.check_evaluate(args.evaluate)
        png = args.png or os.path.join(os.path.dirname(os.path.abspath(args.robust)), "fig8.png")
        pc.check_png_folder(png)
        stem = os.path.splitext(png)[0]

        jobs = [(scheme, c, path, m) for scheme, (_, files) in runs.items()
                for c, path in files for m in masses]
        options = ["--tests", str(args.tests), "--seed", str(args.seed), "--stop-at-success"]
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            results = list(pool.map(
                lambda j: pc.run_evaluate(args.evaluate, j[2], {"mp": j[3]}, options), jobs))

        stats, rows = {}, []
        for scheme, (s, files) in runs.items():
            per = [r for j, r in zip(jobs, results) if j[0] == scheme]
            rates = np.array([r["success_rate"] for r in per]).reshape(len(files), len(masses))
            stats[scheme] = {
                "controllers": len(files), "seeds": pc.seeds_text(s),
                "controller_seeds": [int(c["seed"]) for c, _ in files],
                "rates": rates.tolist(), "mean": rates.mean(axis=0).tolist(),
                "sd": rates.std(axis=0).tolist(), "diverged": len(s.get("diverged", [])),
                "settings": s.get("settings"), "input_gain": s.get("input_gain"),
                "commands": [r["command"] for r in per]}
        for (scheme, c, path, m), r in zip(jobs, results):
            rows.append([scheme, int(c["seed"]), os.path.basename(path), m, r["successes"],
                         r["tests"], r["success_rate"]])
        robust, standard = np.array(stats["vg-robust"]["mean"]), np.array(stats["vg-standard"]["mean"])
        checks = {"robust_at_least_standard_everywhere": bool(np.all(robust >= standard))}
        if 0.35 in masses:
            k = masses.index(0.35)
            checks["robust_at_0.35"] = float(robust[k])
            checks["standard_at_0.35"] = float(standard[k])
            checks["robust_at_least_70_percent_at_0.35"] = bool(robust[k] >= TARGET_ROBUST_AT_035)
        trials = runs["vg-robust"][0]["trials"]
        draw(stats, masses, {"trials": trials, "tests": args.tests, "seed": args.seed}, png)
        csv_lines = ["scheme,controller_seed,controller,mp,successes,tests,success_rate"]
        csv_lines += [",".join(str(x) for x in row) for row in rows]
        pc.write_text(stem + "_rates.csv", "\n".join(csv_lines) + "\n")
        pc.write_json(stem + "_rates.json", {
            "masses": masses, "tests": args.tests, "seed": args.seed, "trials": trials,
            "evaluate": args.evaluate, "paper_at_0.35": PAPER_AT_035, "checks": checks,
            "folders": {s: os.path.abspath(d) for s, d in dirs.items()}, "schemes": stats})
        print(png)
        return 0

    return pc.run_main(PROGRAM, body)


if __name__ == "__main__":
    sys.exit(main())
