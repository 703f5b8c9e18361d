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

import argparse
import os
import sys

import numpy as np

import pendulum_common as pc

PROGRAM = "plot_fig4.py"


def draw(runs, window, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(12, 8.8), sharey=True)
    letters = "ABCD"
    for k, scheme in enumerate(pc.SCHEMES):
        ax = axes.flat[k]
        title = f"({letters[k]}) {pc.SCHEME_TITLES[scheme]}"
        if scheme not in runs:
            ax.set_title(title + " — not given", fontsize=10.5, loc="left")
            ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes,
                    color="0.5")
            ax.set_ylim(0, pc.T_UP_MAX)
            continue
        r = runs[scheme]
        trials, t_up, stats = r["trials"], r["t_up"], r["stats"]
        smoothed = pc.smooth(t_up, window)
        mean = t_up.mean(axis=1)
        mean_s = pc.smooth(mean, window)
        lo, hi = np.percentile(smoothed, [25, 75], axis=1)
        color = "C0" if scheme in ("adc", "vg-robust") else "C1"
        for c in range(smoothed.shape[1]):
            ax.plot(trials, smoothed[:, c], "-", color="0.35", lw=0.5, alpha=0.35, zorder=1)
        ax.plot(trials, mean, "-", color=color, lw=0.5, alpha=0.3, zorder=2)
        ax.fill_between(trials, lo, hi, color=color, alpha=0.3, lw=0, zorder=3)
        ax.plot(trials, mean_s, "-", color=color, lw=2.0, zorder=4)
        ax.axhline(pc.UP_THRESHOLD, color="0.4", ls=":", lw=1)
        first = stats["first_above_smoothed"]
        if first is not None:
            ax.axvline(first, color="0.4", ls=":", lw=1)
            right = first > trials[0] + 0.7 * (trials[-1] - trials[0])
            ax.annotate(f"> {pc.UP_THRESHOLD:g} s from trial {first}", (first, pc.UP_THRESHOLD),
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
        ax.set_ylim(0, pc.T_UP_MAX)
        ax.grid(True, alpha=0.3)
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
              "mean, not smoothed", f"{pc.UP_THRESHOLD:g} s and the first trial the mean exceeds it"]
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=9, frameon=False)
    fig.suptitle("Fig. 4 reproduction: learning the pendulum swing-up\n"
                 "($t_{up}$ = time with |θ| < π/4 in a 20 s trial; curves and band smoothed by a "
                 f"trailing moving average over {window} trials)", fontsize=11)
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    pc.save_png(fig, png)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Draw Fig. 4 (learning curves) from "
                                     "pendulum_swingup output folders.")
    parser.add_argument("dirs", nargs="+", metavar="DIR", help="pendulum_swingup output folder")
    parser.add_argument("--png", metavar="PATH",
                        help="output PNG (default: fig4.png in the folder above the first DIR)")
    parser.add_argument("--window", type=int, default=pc.SMOOTH_WINDOW, metavar="N",
                        help=f"moving-average window in trials (default {pc.SMOOTH_WINDOW})")
    args = parser.parse_args(argv)

    def body():
        if args.window < 1:
            raise pc.InputError("--window must be >= 1")
        runs = {}
        for d in args.dirs:
            s = pc.read_summary(d)
            if s["scheme"] in runs:
                raise pc.InputError(f"two folders of scheme {s['scheme']}: "
                                    f"{runs[s['scheme']]['dir']} and {d}")
            trials, t_up = pc.read_learning_curves(d)
            runs[s["scheme"]] = {"dir": d, "trials": trials, "t_up": t_up,
                                 "stats": pc.learning_stats(d)}
        png = args.png or os.path.join(os.path.dirname(os.path.abspath(args.dirs[0])), "fig4.png")
        pc.check_png_folder(png)
        draw(runs, args.window, png)
        stats = {s: dict(r["stats"], folder=os.path.abspath(r["dir"])) for s, r in runs.items()}
        pc.write_json(os.path.splitext(png)[0] + "_stats.json",
                      {"window": args.window, "threshold": pc.UP_THRESHOLD, "schemes": stats})
        print(png)
        return 0

    return pc.run_main(PROGRAM, body)


if __name__ == "__main__":
    sys.exit(main())
