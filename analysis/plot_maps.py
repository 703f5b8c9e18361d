#!/usr/bin/python3
"""Draw a robustness map: where the controllers of each group swing up, over two plant parameters.

    /usr/bin/python3 analysis/plot_maps.py MAP_DIR [--png PATH]

Reads MAP_DIR/map.json only (the output of `build/bin/robustness_search map --group NAME=DIR ...
--x NAME=LO:HI:N --y NAME=LO:HI:N ... --out MAP_DIR`; its other files are not read, and nothing
is run) and writes PATH (default: <MAP_DIR>.png, i.e. MAP_DIR's name + .png in the folder above
MAP_DIR, e.g. maps/pendulum_m_mu.png for maps/pendulum_m_mu/): one panel per group, the heat map
of its success rate (the share of its controllers × starts that swing up: t_up > 5 s and no
failure, include/rrl/learn/success.h) at every
(x, y) of the grid on one colour scale 0-100 %, x horizontal; over it the group's boundary, per
y the largest x up to which its controllers swing up from the test angle (line: the mean over the
controllers that pass at their nominal x, band: min-max; gaps where none does). A last panel:
the first group's rate minus the second's (diverging colours, symmetric about 0) with both mean
boundaries. The training plant (x.nominal, y.nominal) is starred on every panel.

Also writes PATH's stem + "_stats.json" (default <MAP_DIR>_stats.json): the numbers that
reproduce.py reports, all from map.json. Per group: the fraction of the map's points with a
success rate >= 50 % (fraction_points_at_least_50; also _all: 100 %, _none: 0 %), the mean success
rate over the map, the rate at the grid point closest to the training plant, the boundary at the
y value closest to the training y (mean, min, max, the controllers failing at their nominal x, at
the grid's top: a lower bound) and its mean over y; the difference first minus second (mean,
range, fraction of points where either is ahead).

Exit status: 0 success, 2 missing or malformed map.json (one-line message), 1 other failures.
"""

import math
import os
import sys

import numpy as np

from rrl_analysis import cli
from rrl_analysis.files import save_figure, write_json
from rrl_analysis.map_files import (angle_text, parameter_label, parameter_symbol,
                                    parameter_value, read, stats)

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.patheffects as pe  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

TASKS = {"pendulum_swing_up": "pendulum swing-up", "cart_pole_swing_up": "cart-pole swing-up"}
LINE_COLORS = ("C0", "C1", "C2", "C3")


def edges(values):
    """Cell edges around sorted grid values (midpoints; the ends half a step out)."""
    v = np.asarray(values, float)
    if v.size == 1:
        half = 0.5 * max(abs(v[0]), 1.0) * 0.1
        return np.array([v[0] - half, v[0] + half])
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def default_png(folder):
    folder = os.path.abspath(folder)
    return os.path.join(os.path.dirname(folder), os.path.basename(folder) + ".png")


def _boundary(ax, y, curve, color, band=True, label=None):
    """The boundary x against y: the mean (NaN: a gap), with `band` the min-max range."""
    mean, lo, hi = curve["mean"], curve["min"], curve["max"]
    if np.all(np.isnan(mean)):
        ax.text(0.03, 0.97, "no boundary: no controller swings up\nits training plant from the "
                "test angle", transform=ax.transAxes, ha="left", va="top", fontsize=8,
                color=color if color != "white" else "black",
                bbox=dict(facecolor="white", alpha=0.8, lw=0))
        return
    if band:
        ax.fill_betweenx(y, lo, hi, where=~np.isnan(mean), color="white", alpha=0.35, lw=0,
                         label="boundary: min-max")
        for edge in (lo, hi):
            ax.plot(edge, y, color="white", lw=0.8, ls="--")
    ax.plot(mean, y, color=color, lw=2.0, marker="o", ms=2.5, label=label,
            path_effects=[pe.Stroke(linewidth=3.6, foreground="black"), pe.Normal()])


def _nominal(ax, data):
    ax.plot([data["x"]["nominal"]], [data["y"]["nominal"]], marker="*", ms=15, ls="none",
            color="tab:red", mec="white", mew=1.0, zorder=5,
            label="training plant (" + parameter_value(data["x"], data["x"]["nominal"])
            + ", " + parameter_value(data["y"], data["y"]["nominal"]) + ")")


def title(data):
    task = TASKS.get(data["task"], data["task"] or "unknown task")
    s = data["starts"]
    starts = (f"{s['tests']} random starts θ(0) ~ U(-π, π) per controller and point "
              f"(seed {s.get('seed', '—')})" if "tests" in s else
              f"from rest at θ(0) = {angle_text(s['theta0'])}, one trial per controller and point")
    line1 = (f"Robustness map, {task}: success rate over {parameter_label(data['x'])} "
             f"× {parameter_label(data['y'])}")
    dur = data.get("duration")
    line2 = (f"{starts}; greedy {dur:g} s trials, success: t_up > "
             f"{data.get('success_time') or 5:g} s, no failure" if isinstance(dur, (int, float))
             else starts)
    b = data["boundary"]
    if b is None:
        line3 = "no boundary searched (--no-boundary)"
    else:
        line3 = (f"boundary: per controller and {parameter_symbol(data['y']['name'])}, the "
                 f"largest {parameter_symbol(data['x']['name'])} from its training value up to "
                 "which it swings up from "
                 f"θ(0) = {angle_text(b.get('theta0'))} ({b.get('method')}, xtol "
                 f"{b.get('xtol')}); line: mean, band: min-max")
    return "\n".join([line1, line2, line3])


def draw(data, st):
    groups, rate = data["groups"], data["rate"]
    x, y = np.array(data["x"]["values"]), np.array(data["y"]["values"])
    ex, ey = edges(x), edges(y)
    diff = len(groups) >= 2
    n = len(groups) + (1 if diff else 0)
    fig, axes = plt.subplots(1, n, figsize=(5.0 * n + 1.2, 5.6), squeeze=False,
                             constrained_layout=True)
    axes = axes[0]
    xl, yl = parameter_label(data["x"]), parameter_label(data["y"])
    mesh = None
    for g, (group, gs) in enumerate(zip(groups, st["groups"])):
        ax = axes[g]
        mesh = ax.pcolormesh(ex, ey, 100 * rate[g].T, cmap="viridis", vmin=0, vmax=100,
                             shading="flat")
        if data["curves"] is not None:
            _boundary(ax, y, data["curves"][g], "white", label="boundary: mean")
        _nominal(ax, data)
        seeds = gs["seeds"]
        who = (f"{group['controllers']} controllers"
               + (f", seeds {int(min(seeds))}-{int(max(seeds))}" if seeds else ""))
        ax.set_title(f"{group['name']} ({', '.join(group['schemes'])}; {who})\n"
                     f"rate ≥ 50 % on {100 * gs['fraction_points_at_least_50']:.0f} % of the "
                     f"points, mean {100 * gs['mean_success_rate']:.0f} %", fontsize=9.5)
        ax.legend(loc="upper right", fontsize=7.5, framealpha=0.8)
    cb = fig.colorbar(mesh, ax=list(axes[:len(groups)]), shrink=0.9, pad=0.02)
    cb.set_label("success rate [%]")
    if diff:
        ax = axes[-1]
        d = 100 * (rate[0] - rate[1])
        lim = max(10.0, 10.0 * math.ceil(np.max(np.abs(d)) / 10.0))
        dm = ax.pcolormesh(ex, ey, d.T, cmap="RdBu_r", vmin=-lim, vmax=lim, shading="flat")
        if data["curves"] is not None:
            for g in (0, 1):
                _boundary(ax, y, data["curves"][g], LINE_COLORS[g], band=False,
                          label=f"boundary of {groups[g]['name']}: mean")
        _nominal(ax, data)
        dd = st["difference"]
        ax.set_title(f"{groups[0]['name']} − {groups[1]['name']}: ahead on "
                     f"{100 * dd['fraction_points_first_ahead']:.0f} % of the points, behind on "
                     f"{100 * dd['fraction_points_second_ahead']:.0f} %", fontsize=9.5)
        ax.legend(loc="upper right", fontsize=7.5, framealpha=0.8)
        cb = fig.colorbar(dm, ax=ax, shrink=0.9, pad=0.02)
        cb.set_label(f"{groups[0]['name']} − {groups[1]['name']} [percentage points]")
    for ax in axes:
        ax.set_xlim(ex[0], ex[-1])
        ax.set_ylim(ey[0], ey[-1])
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
    fig.suptitle(title(data), fontsize=10.5)
    return fig


@cli.script(__file__, __doc__, [("folder", dict(metavar="MAP_DIR",
                                                help="output folder of robustness_search map"))],
            png="MAP_DIR's name + .png, in the folder above MAP_DIR")
def main(args):
    png = cli.output_png(args.png, default_png(args.folder))
    data = read(args.folder)
    st = stats(data)
    save_figure(draw(data, st), png)
    write_json(cli.stem(png) + "_stats.json", st)
    return png


if __name__ == "__main__":
    sys.exit(main())
