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

import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pendulum_common as pc  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

PROGRAM = "plot_gamma_search.py"
SCHEMES = ("vg-robust", "adc")
TITLES = {"vg-robust": "value-gradient robust policy", "adc": "actor-disturber-critic"}
PAPER_GAMMA = {"vg-robust": 0.25, "adc": 0.45}   # 4.2.1: the smallest γ found by hand
EPS = 1e-9


def _num(x, what, path):
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
        raise pc.InputError(f"{path}: {what} is not a finite number ({x!r})")
    return float(x)


NOT_RUN = {"found": False, "value": None, "evaluations": 0, "learner_runs": 0, "tried": [],
           "not_run": True}


def _method(data, key, path, optional=False):
    m = data.get(key)
    if m is None and optional:
        return dict(NOT_RUN)   # --method nlopt: no sweep in this file
    if not isinstance(m, dict):
        raise pc.InputError(f"{path}: missing {key} (run with --method both)")
    try:
        tried = [(_num(g, f"{key}.tried", path), bool(p)) for g, p in m["tried"]]
        found = bool(m["found"])
        value = _num(m["value"], f"{key}.value", path) if found else None
        out = {"found": found, "value": value, "evaluations": int(m["evaluations"]),
               "learner_runs": int(m["learner_runs"]), "tried": tried}
    except (KeyError, TypeError, ValueError) as e:
        raise pc.InputError(f"{path}: malformed {key} ({type(e).__name__}: {e})")
    for k in ("bounds", "xtol", "start", "step", "floor", "last_before_first_failure"):
        if k in m:
            out[k] = m[k]
    return out


def read_search(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        raise pc.InputError(f"cannot read {path}: {e}")
    if not isinstance(data, dict) or data.get("search") != "min-gamma":
        raise pc.InputError(f"{path}: not the output of --search min-gamma")
    for key in ("scheme", "trials", "controllers", "required", "seed"):
        if key not in data:
            raise pc.InputError(f"{path}: missing {key}")
    return {"path": path, "scheme": data["scheme"], "trials": data["trials"],
            "controllers": data["controllers"], "required": data["required"],
            "seed": data["seed"], "theta0": data.get("theta0"),
            "nlopt": _method(data, "nlopt", path),
            "sweep": _method(data, "sweep", path, optional=True)}


def stats_of(s):
    """The numbers reported for one scheme."""
    sw, nl = s["sweep"], s["nlopt"]
    lo, hi = (nl.get("bounds") or [None, None])[:2]
    diff = (abs(sw["value"] - nl["value"]) if sw["found"] and nl["found"] else None)
    # All tested γ of both methods (same seeds, so the same γ gives the same learners).
    tested = sorted(set(sw["tried"]) | set(nl["tried"]))
    contradictions = [[gf, gp] for gf, pf in tested for gp, pp in tested
                      if not pf and pp and gf > gp + EPS]
    disagree = sorted({g for g, p in sw["tried"] for h, q in nl["tried"]
                       if abs(g - h) < EPS and p != q})
    sweep_tried = [g for g, _ in sw["tried"]]
    return {
        "scheme": s["scheme"], "file": os.path.abspath(s["path"]), "trials": s["trials"],
        "controllers": s["controllers"], "required": s["required"], "seed": s["seed"],
        "paper": PAPER_GAMMA.get(s["scheme"]),
        "sweep": {"found": sw["found"], "value": sw["value"], "evaluations": sw["evaluations"],
                  "learner_runs": sw["learner_runs"], "tried": sw["tried"],
                  # the smallest γ tried passed: the answer may lie below the sweep's floor
                  "stopped_at_floor": sw["found"] and bool(sweep_tried)
                  and abs(sw["value"] - min(sweep_tried)) < EPS,
                  "floor": sw.get("floor", lo),
                  "lowest_tried": min(sweep_tried) if sweep_tried else None,
                  # where a sweep that stopped at its first failure would have ended
                  "last_before_first_failure": sw.get("last_before_first_failure"),
                  "not_run": bool(sw.get("not_run"))},
        "nlopt": {"found": nl["found"], "value": nl["value"], "evaluations": nl["evaluations"],
                  "learner_runs": nl["learner_runs"], "tried": nl["tried"], "bounds": [lo, hi],
                  "xtol": nl.get("xtol"),
                  "at_lower_bound": nl["found"] and lo is not None and abs(nl["value"] - lo) < EPS},
        "difference": diff,
        "nlopt_fewer_runs": (None if sw.get("not_run")
                             else nl["learner_runs"] < sw["learner_runs"]),
        # [γ failed, γ passed] with γ failed > γ passed: acquisition not monotone in γ
        "non_monotone_pairs": contradictions,
        "same_gamma_different_outcome": disagree,
    }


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


def draw(searches, stats, png):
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
        sub.suptitle(f"{TITLES.get(s['scheme'], s['scheme'])} ({s['scheme']}): acquires = at "
                     f"least {s['required']} of {s['controllers']} learners swing up after "
                     f"{s['trials']} trials\nsweep answer {answer_text(st['sweep'])}, NLopt "
                     f"answer {answer_text(st['nlopt'])}"
                     + (f" (|difference| {d:.3f})" if d is not None else "")
                     + (f", paper {st['paper']:g}" if st["paper"] is not None else "")
                     + f";  learner runs: sweep "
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
    pc.save_png(fig, png)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Draw the min-γ searches (sweep and NLopt).")
    parser.add_argument("folder", metavar="DIR", help="folder with min_gamma_<scheme>.json")
    parser.add_argument("--png", metavar="PATH",
                        help="output PNG (default: DIR/gamma_search.png)")
    args = parser.parse_args(argv)

    def body():
        files = [os.path.join(args.folder, f"min_gamma_{s}.json") for s in SCHEMES]
        present = [f for f in files if os.path.isfile(f)]
        if not present:
            raise pc.InputError(f"none of {', '.join(files)} exists")
        searches = [read_search(f) for f in present]
        for f, s in zip(present, searches):
            expected = os.path.basename(f)[len("min_gamma_"):-len(".json")]
            if s["scheme"] != expected:
                raise pc.InputError(f"{f} holds scheme {s['scheme']}, expected {expected}")
        stats = [stats_of(s) for s in searches]
        png = args.png or os.path.join(args.folder, "gamma_search.png")
        pc.check_png_folder(png)
        draw(searches, stats, png)
        pc.write_json(os.path.splitext(png)[0] + "_stats.json",
                      {"schemes": {st["scheme"]: st for st in stats},
                       "missing": [f for f in files if f not in present]})
        print(png)
        return 0

    return pc.run_main(PROGRAM, body)


if __name__ == "__main__":
    sys.exit(main())
