#!/usr/bin/python3
"""Draw Fig. 4 of Morimoto & Doya (2005): learning curves of the pendulum swing-up.

    plot_fig4.py DIR [DIR ...] [--png PATH] [--window N]

Each DIR is an output folder of build/bin/pendulum_swingup (summary.json, learning_curves.csv);
its scheme (adc, ac, vg-robust, vg-standard) decides the panel, in the paper's order
(A) actor-disturber-critic, (B) actor-critic, (C) value-gradient robust, (D) value-gradient
standard. Every panel shows t_up against the trial: the mean over the controllers, smoothed
with a trailing moving average over N trials (default 20), and the band between the 25th and
the 75th percentile over the controllers of the per-controller curves smoothed the same way;
the unsmoothed mean is drawn faintly. The default PNG is fig4.png in the folder above the first
DIR. Also writes the numbers of the report as <PNG without .png>_stats.json.

Exit status: 0 success, 2 missing or malformed input (one-line message), 1 other failures.
"""

import os
import sys

import numpy as np

from rrl_analysis import cli, swingup as sw, tasks
from rrl_analysis.files import InputError, save_figure, write_json



def panel(ax, title, run, window):
    """One scheme's learning curves (run: None when the scheme was not given)."""
    if run is None:
        ax.set_title(title + " — not given", fontsize=10.5, loc="left")
        ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes,
                color="0.5")
        ax.set_ylim(0, tasks.PENDULUM_TRIAL)
        return
    trials, t_up, stats = run["trials"], run["t_up"], run["stats"]
    smoothed = sw.smooth(t_up, window)
    mean = t_up.mean(axis=1)
    mean_s = sw.smooth(mean, window)
    lo, hi = np.percentile(smoothed, [25, 75], axis=1)
    color = "C0" if stats["scheme"] in ("adc", "vg-robust") else "C1"
    for c in range(smoothed.shape[1]):
        ax.plot(trials, smoothed[:, c], "-", color="0.35", lw=0.5, alpha=0.35, zorder=1)
    ax.plot(trials, mean, "-", color=color, lw=0.5, alpha=0.3, zorder=2)
    ax.fill_between(trials, lo, hi, color=color, alpha=0.3, lw=0, zorder=3)
    ax.plot(trials, mean_s, "-", color=color, lw=2.0, zorder=4)
    ax.axhline(sw.UP_THRESHOLD, color="0.4", ls=":", lw=1)
    first = stats["first_above_smoothed"]
    if first is not None:
        ax.axvline(first, color="0.4", ls=":", lw=1)
        right = first > trials[0] + 0.7 * (trials[-1] - trials[0])
        ax.annotate(f"> {sw.UP_THRESHOLD:g} s from trial {first}", (first, sw.UP_THRESHOLD),
                    xytext=(-6 if right else 6, -14), textcoords="offset points",
                    ha="right" if right else "left", fontsize=8.5, color="0.25", zorder=6,
                    bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.85))
    ax.set_title(f"{title}, γ = {stats['gamma']}", fontsize=10.5, loc="left")
    ax.text(0.98, 0.04,
            f"mean t_up, last {stats['last_n']} trials: {stats['mean_last_100']:.2f} s\n"
            f"{stats['seeds']}",
            ha="right", va="bottom", transform=ax.transAxes, fontsize=8.5,
            bbox=dict(boxstyle="round", fc="white", ec="0.7", alpha=0.9))
    ax.set_xlim(trials[0], trials[-1])
    ax.set_ylim(0, tasks.PENDULUM_TRIAL)
    ax.grid(True, alpha=0.3)


def draw(runs, window):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(12, 8.8), sharey=True)
    for k, scheme in enumerate(sw.SCHEMES):
        panel(axes.flat[k], f"({'ABCD'[k]}) {sw.SCHEME_TITLES[scheme]}", runs.get(scheme), window)
    for ax in axes[1]:
        ax.set_xlabel("trial")
    for ax in axes[:, 0]:
        ax.set_ylabel(f"$t_{{up}}$ [s]  (moving average over {window} trials)")
    for ax in axes[0]:
        ax.tick_params(labelbottom=True)
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles = [Line2D([], [], color="C0", lw=2.0), Line2D([], [], color="C1", lw=2.0),
               Patch(color="0.5", alpha=0.4), Line2D([], [], color="0.35", lw=0.6, alpha=0.6),
               Line2D([], [], color="C0", lw=0.6, alpha=0.4),
               Line2D([], [], color="0.4", ls=":", lw=1)]
    labels = ["mean over the controllers, robust scheme", "mean, standard scheme",
              "25th-75th percentile over the controllers", "single controllers",
              "mean, not smoothed", f"{sw.UP_THRESHOLD:g} s and the first trial the mean exceeds it"]
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=9, frameon=False)
    fig.suptitle("Fig. 4 reproduction: learning the pendulum swing-up\n"
                 "($t_{up}$ = time with |θ| < π/4 in a 20 s trial; curves and band smoothed by a "
                 f"trailing moving average over {window} trials)", fontsize=11)
    return fig


def arguments(parser):
    parser.add_argument("dirs", nargs="+", metavar="DIR", help="pendulum_swingup output folder")
    cli.add_png_argument(parser, "fig4.png in the folder above the first DIR")
    parser.add_argument("--window", type=int, default=sw.SMOOTH_WINDOW, metavar="N",
                        help=f"moving-average window in trials (default {sw.SMOOTH_WINDOW})")


@cli.script(__file__, __doc__, arguments)
def main(args):
    if args.window < 1:
        raise InputError("--window must be >= 1")
    runs = {}
    for d in args.dirs:
        s = sw.read_summary(d)
        if s["scheme"] in runs:
            raise InputError(f"two folders of scheme {s['scheme']}: "
                             f"{runs[s['scheme']]['dir']} and {d}")
        trials, t_up = sw.read_learning_curves(d)
        runs[s["scheme"]] = {"dir": d, "trials": trials, "t_up": t_up,
                             "stats": sw.learning_stats(d)}
    png = cli.output_png(args.png, cli.above(args.dirs[0], "fig4.png"))
    save_figure(draw(runs, args.window), png, tight=(0, 0.06, 1, 0.95))
    stats = {s: dict(r["stats"], folder=os.path.abspath(r["dir"])) for s, r in runs.items()}
    write_json(cli.stem(png) + "_stats.json",
               {"window": args.window, "threshold": sw.UP_THRESHOLD, "schemes": stats})
    return png


if __name__ == "__main__":
    sys.exit(main())
