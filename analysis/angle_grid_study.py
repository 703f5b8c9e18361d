#!/usr/bin/python3
"""The angle representation of the swing-up critics (issue 22): periodic, bounded, wrapped.

    /usr/bin/python3 analysis/angle_grid_study.py --out DIR [--grids periodic,bounded,wrapped]
        [--only cartpole,pendulum] [--controllers 10] [--trials 1000] [--seed 1]
        [--threads 2] [--jobs 2] [--table-only]

For every representation G (`--angle-grid G` of the learning programs, learn/angle_grid.h) it
runs, from the repository root, with the programs in build/bin/:

  cart-pole  cartpole_swingup --scheme vg-robust|vg-standard --angle-grid G
             -> DIR/G/cartpole/<scheme>; then run_evaluations.py and plot_fig8.py, plot_fig9.py
             on the pair (Fig. 8's rates at every pole mass; Fig. 9 from θ(0) = π, with
             evaluate --linearize at the start: ∇V and the greedy closed loop's poles at rest
             at the bottom of the Fig. 9 cart-pole); and evaluate --linearize from rest at
             θ = π ∓ 0.5 per controller (V and ∂V/∂θ either side of the bottom), and greedy
             trials on the Fig. 9 cart-pole from rest at θ(0) = π - 0.2 and π - 0.5 (off the
             tie at the bottom)
  pendulum   pendulum_swingup --scheme vg-robust (γ = 0.25) | vg-standard --angle-grid G, and
             vg-robust --gamma 0.5 and 1.0 -> DIR/G/pendulum/<run>; run_evaluations.py and
             plot_fig7.py on the first two (Fig. 7); Table 1 as robustness_search table1
             makes it, a row per γ of robustness_search max-param --param m on each
             controller (robustness_search table1 itself learns with the recipe's periodic
             grid only); and per controller of the first two evaluate --theta0 π --linearize
             on the training pendulum and on Fig. 7's heavier one (m = 3, μ = 0.5): ∇V, the
             poles and the swing-up from rest at the bottom; and the heavier one from rest at
             θ(0) = π - 0.2

A learning run whose folder already holds a complete summary.json of the same command is kept
(delete the folder to learn again), and so is a figure's or a batch's output that is newer than
the controllers it reads. Then it writes DIR/angle_grid_table.md and prints it: one
column per representation. --table-only reads the files and makes the table without running.
Exit status: 0 success, 2 bad input, 1 a command failed.
"""

import argparse
import json
import math
import os
import sys

import numpy as np

from rrl_analysis import REPO, cartpole_runs, paper
from rrl_analysis.files import write_text
from rrl_analysis.runner import Failure, Log, command_text, run_batch, run_command, shown

PROGRAM = "angle_grid_study.py"
GRIDS = ("periodic", "bounded", "wrapped")
SCHEMES = ("vg-robust", "vg-standard")
TABLE1_RUNS = (("0.25", "vg-robust"), ("0.5", "gamma-0.5"), ("1.0", "gamma-1.0"),
               ("∞", "vg-standard"))                  # Table 1's rows: γ and run folder
PENDULUM_BOTTOM = (("A", {"m": 1.0, "mu": 0.01}), ("B", {"m": 3.0, "mu": 0.5}))
THETA_BOTTOM = math.pi
PROFILE_OFFSETS = (-0.5, 0.5)   # V and ∇V at rest at θ = π ∓ 0.5: either side of the bottom
NEAR_BOTTOM = (-0.2, -0.5)      # starts at rest at θ = π + a on the changed plants: off the tie
PENDULUM_ANGLE, CARTPOLE_ANGLE = 0, 2                # θ's index in the state


def bin_path(name):
    return os.path.join("build", "bin", name)


def script(name):
    return ["/usr/bin/python3", os.path.join("analysis", name)]


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def controllers(folder):
    """The controller files of a learning run, in index order."""
    s = load(os.path.join(REPO, folder, "summary.json"))
    return [os.path.join(folder, f"controller-{c['index']}.json") for c in s["per_controller"]]


def learn(log, argv, folder, grid, args):
    """Run a learning program into `folder` unless it holds a complete run of this command."""
    path = os.path.join(REPO, folder, "summary.json")
    if os.path.isfile(path):
        s = load(path)
        asked = [a for a in s.get("provenance", {}).get("command_line", [])[1:] if a != "--replace"]
        if s.get("angle_grid") == grid and not s.get("interrupted") and asked == argv[1:]:
            log(f"  kept {folder} (complete, same command)")
            return
    argv = argv + (["--replace"] if os.path.isdir(os.path.join(REPO, folder)) else [])
    run_command(argv, os.path.join(REPO, folder + ".log"), log)


def newer(outputs, pair):
    """Whether every output exists and is newer than every controller file of the `pair` runs."""
    files = [os.path.join(REPO, c) for folder in pair for c in controllers(folder)]
    made = max(os.path.getmtime(f) for f in files)
    return all(os.path.isfile(os.path.join(REPO, o)) and os.path.getmtime(os.path.join(REPO, o))
               > made for o in outputs)


def batch(log, name, top, make, pair, jobs):
    """The evaluate or search runs of make(top) into top/name/, unless all are there already."""
    os.makedirs(os.path.join(REPO, top, name), exist_ok=True)
    commands, outputs = make(top)
    if newer(outputs, pair):
        log(f"  kept {top}/{name} ({len(outputs)} results newer than the controllers)")
        return
    run_batch(commands, outputs, os.path.join(REPO, top, name + ".log"), log, jobs)


def figure(log, fig, top, pair, jobs):
    """run_evaluations.py and plot_<fig>.py on the pair, unless <fig>_*.json is newer than the
    controllers."""
    data = {"fig7": "fig7_pairs.json", "fig8": "fig8_rates.json", "fig9": "fig9_pairs.json"}
    if newer([os.path.join(top, data[fig])], pair):
        log(f"  kept {top}/{data[fig]} (newer than the controllers)")
        return
    run_command(script("run_evaluations.py") + [fig] + pair + ["--jobs", str(jobs)],
                os.path.join(REPO, top, f"run_evaluations_{fig}.log"), log)
    run_command(script(f"plot_{fig}.py") + pair, os.path.join(REPO, top, f"plot_{fig}.log"), log)


def size_flags(args):
    return ["--controllers", str(args.controllers), "--trials", str(args.trials), "--seed",
            str(args.seed), "--threads", str(args.threads), "--quiet"]


def profile_commands(top, angle_offsets):
    """evaluate --linearize from rest at θ = π + a for each a (V and ∇V there), per controller
    of both schemes of the pair in `top` (the trial's outcome is not used)."""
    commands, outputs = [], []
    for scheme in SCHEMES:
        for k, c in enumerate(controllers(os.path.join(top, scheme))):
            for a in angle_offsets:
                commands.append([bin_path("evaluate"), "--controller", c, "--theta0",
                                 repr(THETA_BOTTOM + a), "--linearize"])
                outputs.append(os.path.join(top, "profile", f"{scheme}-{k}-{a:+g}.json"))
    return commands, outputs


def near_commands(top, params, offsets):
    """A greedy trial from rest at θ = π + a on the plant `params`, per controller and a."""
    commands, outputs = [], []
    for scheme in SCHEMES:
        for k, c in enumerate(controllers(os.path.join(top, scheme))):
            for a in offsets:
                argv = [bin_path("evaluate"), "--controller", c, "--theta0",
                        repr(THETA_BOTTOM + a)]
                for name, value in params.items():
                    argv += ["--set", f"{name}={value!r}"]
                commands.append(argv)
                outputs.append(os.path.join(top, "near", f"{scheme}-{k}-{a:+g}.json"))
    return commands, outputs


def near_rows(top, offsets, label):
    rows = []
    for a in offsets:
        counts = []
        for scheme in SCHEMES:
            n = len(controllers(os.path.relpath(os.path.join(top, scheme), REPO)))
            ok = sum(load(os.path.join(top, "near", f"{scheme}-{k}-{a:+g}.json"))["success"]
                     for k in range(n))
            counts.append(f"{ok} of {n}")
        rows.append((f"{label} from rest at θ(0) = π - {-a:g}: successes, robust / standard",
                     " / ".join(counts)))
    return rows


def run_cartpole(log, grid, args):
    top = os.path.join(args.out, grid, "cartpole")
    pair = [os.path.join(top, s) for s in SCHEMES]
    for scheme, folder in zip(SCHEMES, pair):
        learn(log, [bin_path("cartpole_swingup"), "--scheme", scheme, "--angle-grid", grid]
              + size_flags(args) + ["--out", folder], folder, grid, args)
    for fig in ("fig8", "fig9"):
        figure(log, fig, top, pair, args.jobs)
    batch(log, "profile", top, lambda t: profile_commands(t, PROFILE_OFFSETS), pair, args.jobs)
    batch(log, "near", top, lambda t: near_commands(t, paper.FIG9_CONDITION, NEAR_BOTTOM), pair, args.jobs)


def pendulum_runs(args, grid):
    """(folder, learning command) of each pendulum run."""
    top = os.path.join(args.out, grid, "pendulum")
    runs = []
    for name, scheme, gamma in (("vg-robust", "vg-robust", None),
                                ("vg-standard", "vg-standard", None),
                                ("gamma-0.5", "vg-robust", "0.5"),
                                ("gamma-1.0", "vg-robust", "1.0")):
        folder = os.path.join(top, name)
        argv = [bin_path("pendulum_swingup"), "--scheme", scheme, "--angle-grid", grid]
        argv += (["--gamma", gamma] if gamma else []) + size_flags(args) + ["--out", folder]
        runs.append((folder, argv))
    return top, runs


def bottom_commands(top):
    """evaluate from rest at θ = π with --linearize, per controller and condition."""
    commands, outputs = [], []
    for scheme in SCHEMES:
        for k, c in enumerate(controllers(os.path.join(top, scheme))):
            for cond, params in PENDULUM_BOTTOM:
                argv = [bin_path("evaluate"), "--controller", c, "--theta0", repr(THETA_BOTTOM),
                        "--linearize"]
                for name, value in params.items():
                    argv += ["--set", f"{name}={value!r}"]
                commands.append(argv)
                outputs.append(os.path.join(top, "bottom", f"{scheme}-{k}-{cond}.json"))
    return commands, outputs


def table1_commands(top):
    commands, outputs = [], []
    for gamma, run in TABLE1_RUNS:
        for k, c in enumerate(controllers(os.path.join(top, run))):
            commands.append([bin_path("robustness_search"), "max-param", "--controller", c,
                             "--param", "m"])
            outputs.append(os.path.join(top, "table1", f"{run}-{k}.json"))
    return commands, outputs


def run_pendulum(log, grid, args):
    top, runs = pendulum_runs(args, grid)
    for folder, argv in runs:
        learn(log, argv, folder, grid, args)
    pair = [os.path.join(top, s) for s in SCHEMES]
    figure(log, "fig7", top, pair, args.jobs)
    batch(log, "bottom", top, bottom_commands, pair, args.jobs)
    batch(log, "table1", top, table1_commands, [folder for folder, _ in runs], args.jobs)
    heavy = dict(PENDULUM_BOTTOM)["B"]
    batch(log, "near", top, lambda t: near_commands(t, heavy, NEAR_BOTTOM[:1]), pair, args.jobs)


# --- the table ---------------------------------------------------------------------------------


def rng(values, fmt="{:.2f}"):
    return f"{fmt.format(np.mean(values))} ({fmt.format(min(values))} to {fmt.format(max(values))})"


def bottom_rows(loops, angle, label, gradient=True):
    """∂V/∂θ, |∇V| and the poles at rest at the bottom, per scheme: the swing's growth rate
    (real part of the fastest-turning pole pair, > 0 pumps) and the fastest other mode, as
    plot_fig9.py records them (cartpole_runs.bottom_poles)."""
    rows = []
    for scheme in SCHEMES:
        cl = loops[scheme]
        dtheta = [c["value_gradient"][angle] for c in cl]
        norm = [float(np.linalg.norm(c["value_gradient"])) for c in cl]
        poles = cartpole_runs.bottom_poles([{"closed_loop": c} for c in cl])
        swing = poles["swing_growth"]
        if gradient:
            rows.append((f"{label}: ∂V/∂θ at rest at θ = π, {scheme} (mean (min to max))",
                         rng(dtheta, "{:+.3f}")))
            rows.append((f"{label}: \\|∇V\\| there, {scheme}", rng(norm, "{:.3f}")))
            u = [c["control"][0] for c in cl]
            rows.append((f"{label}: greedy u there [N or N·m], {scheme} (mean \\|u\\|; u's range)",
                         f"{np.mean(np.abs(u)):.2f}; {min(u):+.2f} to {max(u):+.2f}"))
        rows.append((f"{label}: swing growth [1/s] there, {scheme} (pumping: > 0)",
                     f"{rng(swing)}; {sum(g > 0 for g in swing)} of {len(swing)} pump"))
        other = [g for g in poles["other_growth"] if g is not None]
        if other:
            rows.append((f"{label}: fastest other mode [1/s], {scheme} (> 0: the cart drifts)",
                         rng(other)))
    return rows


def cartpole_rows(out, grid):
    top = os.path.join(REPO, out, grid, "cartpole")
    f8 = load(os.path.join(top, "fig8_rates.json"))
    rows = []
    for scheme in SCHEMES:
        s = load(os.path.join(top, scheme, "summary.json"))
        rows.append((f"learning: mean t_up of the last 100 trials [s], {scheme}",
                     f"{s['mean_t_up_last_100']:.2f} ({len(s['diverged'])} diverged)"))
    st = f8["schemes"]
    for k, m in enumerate(f8["masses"]):
        rows.append((f"Fig. 8: success at m_p = {m:.2f} kg, robust / standard",
                     f"{100 * st['vg-robust']['mean'][k]:.1f} % / "
                     f"{100 * st['vg-standard']['mean'][k]:.1f} %"))
    f9 = load(os.path.join(top, "fig9_pairs.json"))
    c = f9["counts"]
    rows.append(("Fig. 9 from θ(0) = π: pairs robust succeeds, standard fails",
                 f"**{c['robust_only']} of {c['pairs']}** (robust {c['vg-robust_success']}, "
                 f"standard {c['vg-standard_success']} succeed)"))
    rows += near_rows(top, NEAR_BOTTOM, "Fig. 9 cart-pole")
    rs = c["random_starts"]
    rows.append((f"Fig. 9 cart-pole from {rs['tests']} random starts, robust / standard",
                 f"{100 * rs['vg-robust']['mean']:.0f} % / {100 * rs['vg-standard']['mean']:.0f} %"))
    loops = {s: [p[s]["closed_loop"] for p in f9["pairs"]] for s in SCHEMES}
    rows += bottom_rows(loops, CARTPOLE_ANGLE, "Fig. 9 cart-pole")
    for scheme in SCHEMES:
        side = {}
        for a in PROFILE_OFFSETS:
            side[a] = [load(os.path.join(top, "profile", f"{scheme}-{k}-{a:+g}.json"))
                       ["closed_loop"] for k in range(len(loops[scheme]))]
        rows.append((f"V at rest at θ = π - 0.5 / π / π + 0.5, {scheme} (mean)",
                     " / ".join(f"{np.mean([c['value'] for c in cl]):.3f}"
                                for cl in (side[-0.5], loops[scheme], side[0.5]))))
        rows.append((f"∂V/∂θ at rest at θ = π - 0.5 / π + 0.5, {scheme} (mean)",
                     " / ".join(f"{np.mean([c['value_gradient'][CARTPOLE_ANGLE] for c in side[a]]):+.3f}"
                                for a in PROFILE_OFFSETS)))
    return rows


def pendulum_rows(out, grid):
    top = os.path.join(REPO, out, grid, "pendulum")
    rows = []
    for scheme in SCHEMES:
        s = load(os.path.join(top, scheme, "summary.json"))
        rows.append((f"pendulum learning: mean t_up of the last 100 trials [s], {scheme}",
                     f"{s['mean_t_up_last_100']:.2f} ({len(s['diverged'])} diverged)"))
    c = load(os.path.join(top, "fig7_pairs.json"))["counts"]
    rows.append(("Fig. 7 (A) m = 1, μ = 0.01 from 5π/6: pairs both succeed",
                 f"{c['A_both_succeed']} of {c['pairs']}"))
    rows.append(("Fig. 7 (B) m = 3, μ = 0.5 from 5π/6: pairs robust succeeds, standard fails",
                 f"**{c['B_robust_only']} of {c['pairs']}** (robust {c['B_robust_success']}, "
                 f"standard {c['B_standard_success']} succeed)"))
    for gamma, run in TABLE1_RUNS:
        n = len(controllers(os.path.relpath(os.path.join(top, run), REPO)))
        masses = []
        for k in range(n):
            r = load(os.path.join(top, "table1", f"{run}-{k}.json"))
            masses.append(r["value"] if r["found"] else 0.0)
        sd = np.std(masses, ddof=1) if len(masses) > 1 else 0.0
        rows.append((f"Table 1: heaviest m [kg] swung up from 5π/6, γ = {gamma}",
                     f"{np.mean(masses):.2f} ± {sd:.2f}"))
    loops = {}
    for cond, params in PENDULUM_BOTTOM:
        results = {s: [] for s in SCHEMES}
        for scheme in SCHEMES:
            k = 0
            while os.path.isfile(path := os.path.join(top, "bottom", f"{scheme}-{k}-{cond}.json")):
                results[scheme].append(load(path))
                k += 1
        rows.append((f"pendulum m = {params['m']:g}, μ = {params['mu']:g} from rest at θ = π: "
                     "successes, robust / standard",
                     " / ".join(f"{sum(r['success'] for r in results[s])} of {len(results[s])}"
                                for s in SCHEMES)))
        if cond == "B":
            rows += near_rows(top, NEAR_BOTTOM[:1], "pendulum m = 3, μ = 0.5")
        loops[cond] = {s: [r["closed_loop"] for r in results[s]] for s in SCHEMES}
    # ∇V is the network's, the same on both pendulums; the poles are the closed loop's.
    return (rows + bottom_rows(loops["A"], PENDULUM_ANGLE, "pendulum m = 1")
            + bottom_rows(loops["B"], PENDULUM_ANGLE, "pendulum m = 3, μ = 0.5", gradient=False))


def table(args):
    """The markdown table: a row per quantity, a column per representation."""
    columns = {}
    for grid in args.grids:
        rows = []
        if "cartpole" in args.only:
            rows += cartpole_rows(args.out, grid)
        if "pendulum" in args.only:
            rows += pendulum_rows(args.out, grid)
        columns[grid] = rows
    names = [name for name, _ in columns[args.grids[0]]]
    lines = ["| quantity | " + " | ".join(f"`--angle-grid {g}`" for g in args.grids) + " |",
             "|---|" + "---|" * len(args.grids)]
    for i, name in enumerate(names):
        lines.append(f"| {name} | " + " | ".join(columns[g][i][1] for g in args.grids) + " |")
    scale = (f"{args.controllers} controllers per scheme (seeds {args.seed}-"
             f"{args.seed + args.controllers - 1}), {args.trials} trials")
    return "\n".join([f"Angle representation study ({scale}); `{command_text(sys.argv)}`", ""]
                     + lines) + "\n"


def main(argv=None):
    parser = argparse.ArgumentParser(prog=PROGRAM, description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True, help="results folder (made if missing)")
    parser.add_argument("--grids", default=",".join(GRIDS), help="representations, in order")
    parser.add_argument("--only", default="cartpole,pendulum", help="tasks: cartpole, pendulum")
    parser.add_argument("--controllers", type=int, default=10)
    parser.add_argument("--trials", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=2, help="threads of a learning run")
    parser.add_argument("--jobs", type=int, default=2, help="evaluate processes at once")
    parser.add_argument("--table-only", action="store_true", help="only read and tabulate")
    args = parser.parse_args(argv)
    args.grids = args.grids.split(",")
    args.only = args.only.split(",")
    bad = ([g for g in args.grids if g not in GRIDS]
           + [t for t in args.only if t not in ("cartpole", "pendulum")])
    if bad or min(args.controllers, args.trials, args.threads, args.jobs) < 1 or args.seed < 0:
        print(f"{PROGRAM}: error: bad --grids, --only or size: {bad or 'sizes must be >= 1'}",
              file=sys.stderr)
        return 2
    args.out = shown(args.out)
    os.makedirs(os.path.join(REPO, args.out), exist_ok=True)
    log = Log(os.path.join(REPO, args.out, "angle_grid_study.log"))
    try:
        if not args.table_only:
            for grid in args.grids:
                if "cartpole" in args.only:
                    run_cartpole(log, grid, args)
                if "pendulum" in args.only:
                    run_pendulum(log, grid, args)
        text = table(args)
    except Failure as e:
        print(f"{PROGRAM}: error: {e}", file=sys.stderr)
        return 1
    except (OSError, KeyError, ValueError) as e:
        print(f"{PROGRAM}: error: reading the results: {e!r}", file=sys.stderr)
        return 2
    write_text(os.path.join(REPO, args.out, "angle_grid_table.md"), text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
