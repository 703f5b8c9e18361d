#!/usr/bin/python3
"""Draw Fig. 9 of Morimoto & Doya (2005): cart-pole swing-up with a changed cart-pole.

    plot_fig9.py ROBUST_DIR STANDARD_DIR [--evaluate PATH] [--controller K] [--tests N]
                 [--seed S] [--png PATH]

ROBUST_DIR and STANDARD_DIR are cartpole_swingup output folders of the schemes vg-robust and
vg-standard. For every pair k (the k-th controller of both folders) a greedy run of
build/bin/evaluate (no noise, no disturber, 20 s, --trace, --linearize) on the cart-pole of the
paper's Fig. 9,

    m_p = 0.35 kg, μ_p = 0.005, m_c = 1.5 kg (trained with 0.1 kg, 2e-6, 1.0 kg), θ(0) = π,

has written its result to <stem>_runs/<scheme>-<k>.json and its trace to
<stem>_traces/<scheme>-<k>.csv, and a run from N random starts θ(0) ~ U(-π, π) on the same
cart-pole (evaluate --tests N --seed S, the starts of Fig. 8) its result to
<stem>_runs/<scheme>-<k>-random.json (<stem>: the PNG's path without .png). reproduce.py runs
them; analysis/run_evaluations.py fig9 (same arguments) runs them for folders of your own. This
script only reads them: it counts the pairs in which the robust controller succeeds (t_up > 5 s,
|θ| < 12°) and the standard one fails, and draws pair K (default: the first such pair, else 0;
the paper shows one): θ(t), x(t) and the force F(t) of the robust (A) and the standard (B)
controller, and θ(t) of all pairs below.

Writes, next to the PNG (default: fig9.png in the folder above ROBUST_DIR):
  fig9_pairs.csv                 one row per pair and scheme
  fig9_pairs.json                the condition, the evaluate results and the counts, the
                                 random-start rates, and the closed loop's poles at the start
                                 (evaluate --linearize): how fast each controller pumps the
                                 swing and drifts the cart there

Exit status: 0 success, 2 missing, malformed or stale input (one-line message), 1 other
failures.
"""

import math
import os
import sys

import numpy as np

from rrl_analysis import cartpole_runs, cli, paper, swingup
from rrl_analysis.swingup import PAIR_COLORS as COLORS, PAIR_NAMES as NAMES
from rrl_analysis.files import InputError, get, save_figure



def uprights(ax, lo, hi):
    for k in range(math.floor(lo / (2 * math.pi)), math.ceil(hi / (2 * math.pi)) + 1):
        ax.axhline(2 * math.pi * k, color="0.3", ls="-.", lw=1.0)


def shown_column(axes, scheme, tr, r, k, lo, hi, track):
    """θ(t), x(t) and F(t) of the pair drawn."""
    outcome = "success" if r["success"] else "failure"
    if r.get("failed"):
        outcome += ", hit the track end" if np.abs(tr["x"]).max() > track else ", over-rotated"
    ax = axes[0]
    uprights(ax, lo, hi)
    ax.plot(tr["t"], tr["theta"], color=COLORS[scheme], lw=1.6)
    ax.set_ylim(lo, hi)
    ax.set_ylabel(r"$\theta$ [rad]")
    ax.set_title(f"({'AB'[scheme == 'vg-standard']}) {NAMES[scheme]} controller {k} (seed "
                 f"{r['seed']}): t_up = {r['t_up']:.2f} s, {outcome}", fontsize=10, loc="left")
    ax = axes[1]
    for edge in (-track, track):
        ax.axhline(edge, color="0.3", ls="--", lw=1.0)
    ax.plot(tr["t"], tr["x"], color=COLORS[scheme], lw=1.4)
    ax.set_ylim(-track - 0.5, track + 0.5)
    ax.set_ylabel("x [m]")
    ax = axes[2]
    ax.plot(tr["t"][1:], tr["u0"][1:], color=COLORS[scheme], lw=0.9)
    ax.set_ylim(-21, 21)
    ax.set_ylabel("F [N]")


def all_column(ax, scheme, traces, counts, lo, hi):
    """θ(t) of all controllers of a scheme."""
    uprights(ax, lo, hi)
    for (s, k), t in sorted(traces.items()):
        if s == scheme:
            ax.plot(t["t"], t["theta"], color=COLORS[scheme], lw=0.8, alpha=0.55)
    ax.set_ylim(lo, hi)
    ax.set_ylabel(r"$\theta$ [rad]")
    ax.set_xlabel("t [s]")
    ax.set_title(f"all {counts['pairs']} {NAMES[scheme]} controllers: "
                 f"{counts[scheme + '_success']} succeed", fontsize=10, loc="left")


def draw(record, traces, facts):
    """record: the content of fig9_pairs.json; traces {(scheme, k): columns t, x, theta, u0};
    facts: trials, track."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    counts, k, cond = record["counts"], record["shown_pair"], record["condition"]
    rs = counts["random_starts"]
    fig, axes = plt.subplots(4, 2, figsize=(12.5, 11), sharex=True,
                             gridspec_kw={"height_ratios": [1.2, 0.8, 0.8, 1.2]})
    all_theta = np.concatenate([tr["theta"] for tr in traces.values()])
    lo, hi = min(-0.5, all_theta.min()) - 0.4, max(all_theta.max(), 2 * math.pi) + 0.4
    for col, scheme in enumerate(("vg-robust", "vg-standard")):
        shown_column(axes[:3, col], scheme, traces[(scheme, k)], record["pairs"][k][scheme], k,
                     lo, hi, facts["track"])
        all_column(axes[3, col], scheme, traces, counts, lo, hi)
        for a in axes[:, col]:
            a.grid(True, axis="x", alpha=0.3)
            a.set_xlim(0, record["duration"])
    fig.suptitle(f"Fig. 9 reproduction: m_p = {cond['mp']} kg, μ_p = {cond['mu_p']}, "
                 f"m_c = {cond['mc']} kg, θ(0) = π; greedy controllers after {facts['trials']} "
                 f"trials\nrobust succeeds and standard fails in {counts['robust_only']} of "
                 f"{counts['pairs']} pairs (dash-dot: upright θ = 2πk, dashed: track ends)\n"
                 f"from {rs['tests']} random starts θ(0) ~ U(-π, π) the same cart-pole is swung up "
                 f"in {100 * rs['vg-robust']['mean']:.0f} % (robust) and "
                 f"{100 * rs['vg-standard']['mean']:.0f} % (standard) of the trials",
                 fontsize=11)
    return fig


def arguments(parser):
    """The arguments, shared with run_evaluations.py fig9."""
    cli.add_pair_arguments(parser, "cartpole_swingup")
    parser.add_argument("--controller", type=int, metavar="K",
                        help="pair drawn in the top rows (default: the first pair in which only "
                             "the robust controller succeeds, else 0)")
    parser.add_argument("--tests", type=int, default=50,
                        help="random starts per controller on the changed cart-pole (default 50)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random starts (default 1)")
    cli.add_png_argument(parser, "fig9.png in the folder above ROBUST_DIR")


def runs(args):
    """(the folders' summaries and controllers, (trace runs, random-start runs), the PNG)."""
    if args.tests < 1 or args.seed < 0:
        raise InputError("--tests must be >= 1 and --seed >= 0")
    pair = swingup.read_pair(args.robust, args.standard, cartpole_runs.TASK)
    png = cli.output_png(args.png, cli.above(args.robust, "fig9.png"))
    return pair, cartpole_runs.fig9_runs(args.evaluate, pair, cli.stem(png), args.tests,
                                         args.seed), png


@cli.script(__file__, __doc__, arguments)
def main(args):
    pair, (trace_runs, random_runs), png = runs(args)
    n = len(trace_runs) // 2
    if args.controller is not None and not 0 <= args.controller < n:
        raise InputError(f"--controller {args.controller}: there are {n} pairs")
    pairs, traces, rows, counts = cartpole_runs.fig9_results(trace_runs, random_runs,
                                                             args.tests, args.seed)
    record = {"condition": paper.FIG9_CONDITION, "theta0": paper.FIG9_THETA0,
              "duration": paper.FIG9_DURATION, "evaluate": args.evaluate, "counts": counts,
              "shown_pair": (cartpole_runs.first_robust_only(pairs) if args.controller is None
                             else args.controller),
              "folders": {"vg-robust": os.path.abspath(args.robust),
                          "vg-standard": os.path.abspath(args.standard)},
              "pairs": [{"pair": k, **p} for k, p in enumerate(pairs)]}
    summary = pair["vg-robust"][0]
    track = get(summary, "parameters", "track", where=summary["_path"])
    save_figure(draw(record, traces, {"trials": summary["trials"], "track": track}), png,
                tight=(0, 0, 1, 0.94))
    cli.write_data(png, "pairs", "pair,scheme,seed,t_up,failed,success", rows, record)
    return png


if __name__ == "__main__":
    sys.exit(main())
