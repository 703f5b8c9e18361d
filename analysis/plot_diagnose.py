#!/usr/bin/python3
"""Draw a diagnosis: why a controller does or does not learn.

    /usr/bin/python3 analysis/plot_diagnose.py DIR [--out PNG]

Reads DIR/diagnosis.json, DIR/slice.csv and DIR/trials.csv only (the output of a task
program's `PROGRAM diagnose --controller FILE --out DIR`, include/rrl/cli/diagnose_program.h;
nothing is run) and writes PNG (default DIR/diagnose.png):

  top row     over the slice, the angle × the next state (the plant's state names), the other
              states at the goal: V, the greedy control u0, the scheme's worst disturbance w0
              (0 for a standard scheme), and the relative error of the input gain the policy
              uses (the learned model's) against the plant's exact ∂f/∂u; the goal is starred;
  bottom row  t_up of every learning trial (noise, disturber, learning on a copy) and greedy
              trial (from the starts of evaluate --tests N --seed S) with the success time; the
              mean |TD error| of the learning trials; per mode the share of the steps at which
              each control and disturbance sits at its bound (|a| >= 0.95 maximum; none for a
              cost without a bound); the summary and the hints.

Exit status: 0 success, 2 missing or malformed input (one-line message), 1 other failures.
"""

import argparse
import math
import os
import sys
import textwrap

import numpy as np

from rrl_analysis import cli
from rrl_analysis.files import InputError, get, load_object, read_csv, save_figure

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODE_COLORS = {"learn": "C1", "greedy": "C0"}


def edges(values):
    """Cell edges around sorted grid values (midpoints; the ends half a step out)."""
    v = np.asarray(values, float)
    mid = 0.5 * (v[1:] + v[:-1])
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def read(folder):
    """(diagnosis.json, slice columns reshaped to size × size, trial rows)."""
    record = load_object(os.path.join(folder, "diagnosis.json"))
    if record.get("format") != "rrl-diagnosis":
        raise InputError(f"{folder}/diagnosis.json is not a diagnosis (format rrl-diagnosis)")
    names = get(record, "slice", "names", where="diagnosis.json")
    size = int(get(record, "slice", "points", where="diagnosis.json"))
    header, data = read_csv(os.path.join(folder, "slice.csv"), list(names) + ["value", "u0"],
                            min_rows=size * size)
    grid = {h: data[:, i].reshape(size, size) for i, h in enumerate(header)}
    trials = read_trials(os.path.join(folder, "trials.csv"))
    return record, grid, trials


def read_trials(path):
    """trials.csv as a list of dicts (numbers as floats, empty cells NaN)."""
    import csv
    if not os.path.isfile(path):
        raise InputError(f"missing file {path}")
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    if not rows or "mode" not in rows[0] or "t_up" not in rows[0]:
        raise InputError(f"{path} has no trials (or no mode, t_up columns)")
    out = []
    for r in rows:
        d = {}
        for k, v in r.items():
            if k in ("mode", "ended"):
                d[k] = v
            else:
                try:
                    d[k] = float(v) if v.strip() else math.nan
                except ValueError:
                    raise InputError(f"{path}: not a number in column {k}: {v!r}")
        out.append(d)
    return out


def heat(ax, fig, grid, names, column, title, cmap, symmetric=None):
    """One heat map of `column` over the slice; `symmetric`: a bound for a colour scale ±."""
    x, y = grid[names[0]][:, 0], grid[names[1]][0, :]
    c = grid[column]
    kw = {"cmap": cmap, "shading": "flat"}
    if symmetric is not None:
        lim = symmetric if symmetric and math.isfinite(symmetric) else np.nanmax(np.abs(c))
        lim = lim if lim > 0 else 1.0
        kw.update(vmin=-lim, vmax=lim)
    mesh = ax.pcolormesh(edges(x), edges(y), c.T, **kw)
    fig.colorbar(mesh, ax=ax, shrink=0.9, pad=0.02)
    ax.plot([0], [0], marker="*", ms=11, color="white", mec="k", mew=0.7, ls="none")
    ax.set_xlabel(names[0])
    ax.set_ylabel(names[1])
    ax.set_title(title, fontsize=9.5)


def bound(record, key, i):
    values = record.get(key) or []
    return values[i] if i < len(values) and isinstance(values[i], (int, float)) else None


def draw_slice(axes, fig, record, grid):
    names = record["slice"]["names"]
    at = ", ".join(f"{n} = 0" for n in record["state_names"] if n not in names) or "-"
    heat(axes[0], fig, grid, names, "value", f"V(x)   (other states at the goal: {at})",
         "viridis")
    u_max = bound(record, "control_max", 0)
    heat(axes[1], fig, grid, names, "u0",
         "greedy u0" + (f"  (bound ±{u_max:g})" if u_max else ""), "RdBu_r", u_max or 0)
    if "w0" in grid:
        w_max = bound(record, "disturbance_max", 0)
        heat(axes[2], fig, grid, names, "w0",
             f"worst w0 ({record['scheme']})" + (f"  (bound ±{w_max:g})" if w_max else ""),
             "PuOr_r", w_max or 0)
    else:
        axes[2].axis("off")
    gain = record["slice"]["input_gain"]
    if gain["source"] == "none" or "gain_error" not in grid:
        axes[3].axis("off")
        axes[3].text(0.5, 0.5, "model-free scheme:\nno input gain", ha="center", va="center")
        return
    grid = dict(grid, gain_pct=100 * grid["gain_error"])
    med, top = gain["median_relative_error"], gain["max_relative_error"]
    heat(axes[3], fig, grid, names, "gain_pct",
         f"input gain ({gain['source']}) vs exact: error [%]\n"
         f"row {gain['row_name']}; median {100 * (med or 0):.1f} %, max {100 * (top or 0):.1f} %",
         "magma")


def draw_trials(ax_t, ax_d, record, trials):
    for mode, marker in (("learn", "o"), ("greedy", "s")):
        rows = [t for t in trials if t["mode"] == mode]
        s = record[mode]
        ax_t.plot([t["trial"] for t in rows], [t["t_up"] for t in rows], marker, ls="-", lw=0.8,
                  ms=4, color=MODE_COLORS[mode],
                  label=f"{mode}: mean {s['mean_t_up'] or 0:.2f} s, {s['successes']}/"
                        f"{s['trials']} succeed")
        for t in rows:
            if t["ended"] != "time":
                ax_t.plot(t["trial"], t["t_up"], "x", color="k", ms=7)
    ax_t.axhline(record.get("success_time", 5), color="0.4", ls=":", lw=1)
    ax_t.set_xlabel("trial")
    ax_t.set_ylabel("t_up [s]")
    ax_t.set_title("t_up per trial (x: ended by failure or divergence; dotted: success time)",
                   fontsize=9.5)
    ax_t.legend(fontsize=8, loc="best")
    rows = [t for t in trials if t["mode"] == "learn"]
    ax_d.bar([t["trial"] for t in rows], [t["mean_abs_td"] for t in rows],
             color=MODE_COLORS["learn"])
    ax_d.set_xlabel("learning trial")
    ax_d.set_ylabel("mean |δ|")
    ax_d.set_title(f"mean |TD error| per learning trial (mean {record['learn']['mean_abs_td'] or 0:.3g})",
                   fontsize=9.5)


def channel_shares(record, mode):
    """Per channel (u0.., w0..) its label, the share of the steps at its bound and its mean |a|
    as a share of the bound, in % (NaN: no bound)."""
    out = []
    for at, mean, bounds, letter in (("control_at_bound", "control_mean_abs", "control_max", "u"),
                                     ("disturbance_at_bound", "disturbance_mean_abs",
                                      "disturbance_max", "w")):
        for i, v in enumerate(record[mode][at]):
            b = bound(record, bounds, i)
            m = (record[mode].get(mean) or [None] * (i + 1))[i]
            out.append((f"{letter}{i}", np.nan if v is None else 100 * v,
                        100 * m / b if b and m is not None else np.nan))
    return out


def draw_saturation(ax, record):
    modes = ("learn", "greedy")
    labels = [c[0] for c in channel_shares(record, "learn")]
    x = np.arange(len(labels))
    for k, mode in enumerate(modes):
        shares = channel_shares(record, mode)
        xs = x + (k - 0.5) * 0.38
        at = np.array([c[1] for c in shares], float)
        mean = np.array([c[2] for c in shares], float)
        ax.bar(xs, np.nan_to_num(at), 0.38, color=MODE_COLORS[mode],
               label=f"{mode}: steps at the bound")
        ax.plot(xs, mean, "D", color=MODE_COLORS[mode], mec="k", ms=7, ls="none",
                label=f"{mode}: mean |a| / bound")
        for xi, v in zip(xs, at):
            ax.text(xi, 1.5 if np.isnan(v) else v + 1.5, "no bound" if np.isnan(v) else f"{v:.0f}",
                    ha="center", fontsize=7.5, rotation=90 if np.isnan(v) else 0)
    ax.axhline(50, color="0.4", ls=":", lw=1)
    ax.set_xticks(x)
    ax.set_xticklabels(labels)
    ax.set_ylim(0, 105)
    ax.set_ylabel("% of the steps / % of the bound")
    ax.set_title("bars: steps with |a| >= 0.95 bound; diamonds: mean |a| / bound\n"
                 "(dotted: the hints' 50 %)", fontsize=9.5)
    ax.legend(fontsize=7.5, loc="upper right")


def draw_summary(ax, record):
    ax.axis("off")
    rate = record["critic_rate"]
    gain = record["slice"]["input_gain"]
    lines = [f"{record['task']}, {record['scheme']}, input gain: {gain['source']}",
             f"critic: eta = {rate['eta']:g} ({rate['eta_rule']}), normalised "
             f"{rate['normalized']:.2f} (band {rate['band'][0]:g}-{rate['band'][1]:g})",
             "learning trials ended: " + ", ".join(f"{k} {v}" for k, v in
                                                    record["learn"]["ended"].items()),
             "", "hints:" if record["hints"] else "hints: none"]
    for h in record["hints"]:
        lines += textwrap.wrap("- " + h, 58, subsequent_indent="  ")
    ax.text(0.0, 1.0, "\n".join(lines), va="top", ha="left", fontsize=8.3, family="monospace",
            transform=ax.transAxes)


def draw(record, grid, trials):
    fig, axes = plt.subplots(2, 4, figsize=(22, 10), constrained_layout=True)
    draw_slice(axes[0], fig, record, grid)
    draw_trials(axes[1][0], axes[1][1], record, trials)
    draw_saturation(axes[1][2], record)
    draw_summary(axes[1][3], record)
    fig.suptitle(f"diagnose {record['controller']}  ({record['trials']} learning + "
                 f"{record['trials']} greedy trials, seed {record['seed']})", fontsize=11)
    return fig


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folder", metavar="DIR", help="the --out folder of a diagnose run")
    p.add_argument("--out", metavar="PNG", help="the figure (default DIR/diagnose.png)")
    a = p.parse_args(argv[1:])

    def body():
        png = cli.output_png(a.out, os.path.join(a.folder, "diagnose.png"))
        record, grid, trials = read(a.folder)
        save_figure(draw(record, grid, trials), png)
        print(png)
        return 0
    return cli.run_main("plot_diagnose", body)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
