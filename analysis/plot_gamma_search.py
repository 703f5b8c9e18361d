#!/usr/bin/python3
"""Draw the search for the smallest γ with which a robust scheme acquires the swing-up (4.2.1).

    /usr/bin/python3 analysis/plot_gamma_search.py DIR [--png PATH]

Reads DIR/min_gamma_vg-robust.json and DIR/min_gamma_adc.json (output of
`build/bin/robustness_search --search min-gamma --scheme S --method both --result DIR/min_gamma_S.json`; at least
one of them must exist) and writes PATH (default DIR/gamma_search.png): one panel per scheme,
the γ values tested by the paper's sweep (1.0, 0.95, ... down to --gamma-lo) and by the
NLopt search (numbered in the order tried) as pass/fail markers on two lanes, the two answers
as vertical lines and the paper's γ as a broad orange line; on the right the same zoomed on the
answers, where the bisection steps crowd. Writes PATH's stem +
"_stats.json" (default DIR/gamma_search_stats.json) with the numbers that reproduce.py reports:
per scheme the answers, their difference, learner runs, whether an answer lies on the end of
the searched range, and the pairs of tested γ that contradict a monotone acquisition (a failure
at a larger γ than a pass). Exit status 2 with a one-line error for a missing or malformed file,
1 for any other failure; the files are written atomically.
"""

import os
import sys

from rrl_analysis import cli, gamma_search
from rrl_analysis.files import save_figure, write_json
from rrl_analysis.swingup import SCHEME_TITLES

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402



LANES = (("sweep", 1.0, "paper's sweep\n(1.0, 0.95, …)"),
         ("nlopt", 0.0, "NLopt\n(DIRECT-L +\nbisection)"))
LINES = (("sweep", "--", "tab:blue", "sweep answer"),
         ("nlopt", "-.", "tab:purple", "NLopt answer"))


def order_labels(ax, tried, y, skip=None):
    """Number NLopt's tests in the order tried; close neighbours alternate below/above.
    Points inside `skip` (the zoomed interval) are numbered only in the zoom."""
    lo, hi = ax.get_xlim()
    placed = []   # (x fraction, level) of the labels already drawn
    levels = ((-12, "top"), (10, "bottom"), (-22, "top"), (20, "bottom"))
    for i, (g, _) in sorted(enumerate(tried, start=1), key=lambda t: t[1][0]):
        if not lo <= g <= hi or (skip is not None and skip[0] <= g <= skip[1]):
            continue
        f = (g - lo) / (hi - lo)
        for level, (dy, va) in enumerate(levels):
            if all(abs(f - pf) > 0.035 or pl != level for pf, pl in placed):
                break
        placed.append((f, level))
        ax.annotate(str(i), (g, y), xytext=(0, dy), textcoords="offset points", ha="center",
                    va=va, fontsize=7.5, color="0.15",
                    bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8))


def draw_panel(ax, s, st, xlim, labels, skip=None):
    for key, y, _ in LANES:
        tried = s[key]["tried"]
        ok = [g for g, p in tried if p]
        bad = [g for g, p in tried if not p]
        ax.scatter(ok, [y] * len(ok), marker="o", s=55, color="tab:green", zorder=3)
        ax.scatter(bad, [y] * len(bad), marker="X", s=65, color="tab:red", zorder=3)
    lo, hi = st["nlopt"]["bounds"]
    if lo is not None and hi is not None:
        ax.axvspan(lo, hi, color="0.93", zorder=0)
    if st["paper"] is not None:
        ax.axvline(st["paper"], color="tab:orange", lw=7, alpha=0.35, zorder=1)
    for key, style, color, _ in LINES:
        v = st[key]["value"]
        if v is not None:
            ax.axvline(v, ls=style, color=color, lw=1.6, zorder=2)
    ax.set_xlim(*xlim)
    ax.set_ylim(-0.8, 1.55)
    ax.set_yticks([y for _, y, _ in LANES])
    ax.set_yticklabels([t for _, _, t in LANES] if labels else [], fontsize=8.5)
    ax.set_xlabel("γ")
    ax.grid(axis="x", alpha=0.3)
    order_labels(ax, s["nlopt"]["tried"], 0.0, skip)


def answer_text(r):
    if r.get("not_run"):
        return "not run"
    if r["value"] is not None:
        return f"{r['value']:.3f}"
    return f"none (fails at {r['tried'][0][0]:g})" if len(r["tried"]) == 1 else "none"


def draw(searches, stats):
    n = len(searches)
    height = 3.3 * n + 0.9
    fig = plt.figure(figsize=(10.0, height), layout="constrained")
    legend_strip = 0.45 / height
    subs = fig.subfigures(n + 1, 1, squeeze=False,
                          height_ratios=[(1 - legend_strip) / n] * n + [legend_strip])[:, 0]
    for sub, s, st in zip(subs, searches, stats):
        ax, az = sub.subplots(1, 2, gridspec_kw={"width_ratios": [2.2, 1.0]})
        xs = [g for key, _, _ in LANES for g, _ in s[key]["tried"]]
        xs += [x for x in st["nlopt"]["bounds"] + [st["paper"]] if x is not None]
        pad = max(0.03, 0.04 * (max(xs) - min(xs)))
        # zoom on the answers (and the paper's γ when it is near), where bisection crowds
        ans = [st[k]["value"] for k in ("sweep", "nlopt") if st[k]["value"] is not None]
        if ans and st["paper"] is not None and min(abs(st["paper"] - a) for a in ans) < 0.1:
            ans.append(st["paper"])
        if ans:
            zl, zh = min(ans) - 0.06, max(ans) + 0.06
            draw_panel(ax, s, st, (min(xs) - pad, max(xs) + pad), True, skip=(zl, zh))
            draw_panel(az, s, st, (zl, zh), False)
        else:
            draw_panel(ax, s, st, (min(xs) - pad, max(xs) + pad), True)
            az.set_axis_off()
            az.text(0.5, 0.5, "no γ acquires in either search:\nno answer to zoom on",
                    ha="center", va="center", fontsize=9, transform=az.transAxes)
        ax.set_title("all tests" + (" (NLopt's numbers in the zoomed interval: see the zoom)"
                                    if ans else ""), fontsize=8.5)
        az.set_title("zoom on the answers", fontsize=8.5)
        d = st["difference"]
        sub.suptitle(f"{SCHEME_TITLES.get(s['scheme'], s['scheme'])} ({s['scheme']}): acquires = at "
                     f"least {s['required']} of {s['controllers']} learners swing up after "
                     f"{s['trials']} trials\nsweep answer {answer_text(st['sweep'])}, NLopt "
                     f"answer {answer_text(st['nlopt'])}"
                     + (f" (|difference| {d:.3f})" if d is not None else "")
                     + (f", paper {st['paper']:g}" if st["paper"] is not None else "")
                     + ";  learner runs: sweep "
                     + ("not run" if st["sweep"]["not_run"] else str(st["sweep"]["learner_runs"]))
                     + f", NLopt {st['nlopt']['learner_runs']}", fontsize=9.5)
    handles = [Line2D([], [], ls="none", marker="o", color="tab:green", ms=7, label="acquires"),
               Line2D([], [], ls="none", marker="X", color="tab:red", ms=8,
                      label="does not acquire"),
               Patch(color="0.93", label="NLopt range")]
    handles += [Line2D([], [], ls=style, color=color, lw=1.6, label=label)
                for _, style, color, label in LINES]
    handles.append(Line2D([], [], color="tab:orange", lw=7, alpha=0.35, label="paper's γ"))
    subs[-1].legend(handles=handles, loc="center", ncol=6, fontsize=8.5, frameon=False)
    return fig


@cli.script(__file__, __doc__,
            [("folder", dict(metavar="DIR", help="folder with min_gamma_<scheme>.json"))],
            png="DIR/gamma_search.png")
def main(args):
    searches, missing = gamma_search.read_all(args.folder)
    stats = [gamma_search.stats_of(s) for s in searches]
    png = cli.output_png(args.png, os.path.join(args.folder, "gamma_search.png"))
    save_figure(draw(searches, stats), png)
    write_json(cli.stem(png) + "_stats.json",
               {"schemes": {st["scheme"]: st for st in stats}, "missing": missing})
    return png


if __name__ == "__main__":
    sys.exit(main())
