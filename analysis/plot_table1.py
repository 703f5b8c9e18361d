#!/usr/bin/python3
"""Draw Table 1 of Morimoto & Doya (2005): the heaviest pendulum each controller swings up.

    /usr/bin/python3 analysis/plot_table1.py DIR [--png PATH]

Reads DIR/table1.json (output of `build/bin/robustness_search --search table1 --result DIR/table1.json`) and
writes PATH (default DIR/table1.png): for each γ ∈ {0.25, 0.5, 1.0, ∞} (categorical x axis) the
maximum mass of every controller (points, slightly spread sideways; hollow red points at 0: the
controller swung up none of the masses tried in [1, 10] kg; robustness_search calls this "not
even the nominal pendulum", though m = 1 kg itself is not necessarily tried), the mean ± one
standard deviation over all controllers (zeros included, as in table1.json) and the paper's
value (star). Also writes PATH's stem + "_stats.json" (default DIR/table1_stats.json): the numbers
that reproduce.py reports (per γ: mean, sd, per-controller values, failures, evaluations; the
targets: do the means fall as γ grows, ratio of the γ = 0.25 and γ = ∞ means). Exit status 2 with a one-line error for a missing or malformed file, 1 for any
other failure; the PNG is written atomically.
"""

import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pendulum_common as pc  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PROGRAM = "plot_table1.py"
GAMMAS = ("0.25", "0.5", "1.0", "inf")          # the paper's columns, keys of "paper"
GAMMA_LABELS = {"0.25": "0.25", "0.5": "0.5", "1.0": "1.0", "inf": "∞"}
# The mass range robustness_search --search table1 searches: [m, 10 m] with the training m = 1 kg
# (experiments/robustness_search.cc); a value at the top end is a lower bound only.
SEARCH_UPPER = 10.0


def gamma_key(g):
    """The paper key of a row's gamma: 0.25 -> '0.25', 1.0 -> '1.0', 'inf' -> 'inf'."""
    if isinstance(g, str):
        if g.strip().lower() in ("inf", "infinity", "∞"):
            return "inf"
        g = float(g)
    if isinstance(g, (int, float)) and not isinstance(g, bool):
        if math.isinf(g):
            return "inf"
        for k in GAMMAS[:-1]:
            if abs(float(k) - g) < 1e-9:
                return k
        return repr(float(g))
    raise ValueError(f"gamma {g!r}")


def _num(x, what, path):
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
        raise pc.InputError(f"{path}: {what} is not a finite number ({x!r})")
    return float(x)


def read_table1(folder):
    """table1.json of `folder`, checked; rows as dicts keyed by the paper's γ keys."""
    path = os.path.join(folder, "table1.json")
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except FileNotFoundError:
        raise pc.InputError(f"{path} not found (run robustness_search --search table1 --result "
                            f"{path})")
    except (OSError, ValueError) as e:
        raise pc.InputError(f"cannot read {path}: {e}")
    if not isinstance(data, dict) or data.get("search") != "table1":
        raise pc.InputError(f"{path}: not the output of --search table1")
    for key in ("trials", "controllers", "seed", "rows"):
        if key not in data:
            raise pc.InputError(f"{path}: missing {key}")
    rows = {}
    for i, r in enumerate(data["rows"]):
        try:
            k = gamma_key(r["gamma"])
            per = [{"seed": c["seed"], "max_m": _num(c["max_m"], f"rows.{i} max_m", path),
                    "evaluations": int(c["evaluations"])} for c in r["controllers"]]
            rows[k] = {"gamma": k, "scheme": r.get("scheme"),
                       "mean": _num(r["mean_max_m"], f"rows.{i}.mean_max_m", path),
                       "std": _num(r["std_max_m"], f"rows.{i}.std_max_m", path),
                       "controllers": per}
        except (KeyError, TypeError, ValueError) as e:
            raise pc.InputError(f"{path}: malformed rows.{i} ({type(e).__name__}: {e})")
        if not per:
            raise pc.InputError(f"{path}: rows.{i} has no controllers")
    missing = [GAMMA_LABELS[k] for k in GAMMAS if k not in rows]
    if missing:
        raise pc.InputError(f"{path}: no row for γ = {', '.join(missing)}")
    data["by_gamma"] = rows
    data["path"] = path
    return data


def table1_stats(data):
    """The numbers that reproduce.py reports (also drawn): per γ and the two targets."""
    rows, paper = data["by_gamma"], data.get("paper") or {}
    per_gamma = {}
    for k in GAMMAS:
        per = rows[k]["controllers"]
        m = [c["max_m"] for c in per]
        up = [x for x in m if x > 0]
        per_gamma[k] = {
            "label": GAMMA_LABELS[k], "scheme": rows[k]["scheme"], "paper": paper.get(k),
            "mean": rows[k]["mean"], "std": rows[k]["std"], "controllers": len(m),
            "seeds": [c["seed"] for c in per], "max_m": m,
            "failed_nominal": len(m) - len(up),
            "at_upper_end": sum(1 for x in m if x >= SEARCH_UPPER - 1e-6),
            "mean_of_successful": sum(up) / len(up) if up else None,
            "min": min(m), "max": max(m),
            "evaluations_mean": sum(c["evaluations"] for c in per) / len(per),
            "evaluations": [c["evaluations"] for c in per],
        }
    pairs = []
    for a, b in zip(GAMMAS, GAMMAS[1:]):
        ma, mb = per_gamma[a]["mean"], per_gamma[b]["mean"]
        pairs.append({"from": GAMMA_LABELS[a], "to": GAMMA_LABELS[b], "mean_from": ma,
                      "mean_to": mb, "falls": mb < ma})
    inf_mean = per_gamma["inf"]["mean"]
    ratio = per_gamma["0.25"]["mean"] / inf_mean if inf_mean > 0 else None
    p_ratio = (paper["0.25"] / paper["inf"]
               if isinstance(paper.get("0.25"), (int, float)) and paper.get("inf") else None)
    return {"file": os.path.abspath(data["path"]), "trials": data["trials"],
            "controllers": data["controllers"], "seed": data["seed"], "xtol": data.get("xtol"),
            "theta0": data.get("theta0"), "mu": data.get("mu"), "gammas": per_gamma,
            "checks": {"adjacent_pairs": pairs,
                       "means_fall": all(p["falls"] for p in pairs),
                       "ratio_025_inf": ratio, "ratio_target": 1.5,
                       "ratio_met": ratio is not None and ratio >= 1.5,
                       "paper_ratio_025_inf": p_ratio}}


def draw(data, png):
    rows = data["by_gamma"]
    paper = data.get("paper") or {}
    fig, ax = plt.subplots(figsize=(7.6, 5.0), constrained_layout=True)
    top = max([max(c["max_m"] for c in rows[k]["controllers"]) for k in GAMMAS]
              + [rows[k]["mean"] + rows[k]["std"] for k in GAMMAS]
              + [float(v) for v in paper.values() if isinstance(v, (int, float))] + [1.0])
    labels, bottom = [], 0.0
    for i, k in enumerate(GAMMAS):
        per = rows[k]["controllers"]
        m = np.array([c["max_m"] for c in per])
        n = len(m)
        offsets = (np.linspace(-0.34, 0.0, n) if n > 1 else np.zeros(1)) - (0 if n > 1 else 0.17)
        ok = m > 0
        ax.scatter(i + offsets[ok], m[ok], s=26, color="tab:blue", alpha=0.75, zorder=3,
                   label="one controller" if i == 0 else None)
        ax.scatter(i + offsets[~ok], m[~ok], s=30, facecolors="none", edgecolors="tab:red",
                   zorder=3, label="max m = 0: no mass tried passes" if i == 0 else None)
        ax.errorbar(i + 0.15, rows[k]["mean"], yerr=rows[k]["std"], fmt="s", color="black",
                    ms=7, capsize=5, lw=1.5, zorder=4, label="ours: mean ± sd" if i == 0 else None)
        text = f"ours {rows[k]['mean']:.2f} ± {rows[k]['std']:.2f}"
        if isinstance(paper.get(k), (int, float)):
            ax.scatter([i + 0.33], [paper[k]], marker="*", s=190, color="tab:orange",
                       edgecolors="black", linewidths=0.6, zorder=5,
                       label="paper (Table 1, mean of 10)" if i == 0 else None)
            text += f"\npaper {paper[k]:g}"
        fails = int((~ok).sum())
        labels.append(f"γ = {GAMMA_LABELS[k]}\n{text}\n{n - fails}/{n} with max m > 0")
        bottom = min(bottom, rows[k]["mean"] - rows[k]["std"])
    if top >= SEARCH_UPPER - 1e-6:
        ax.axhline(SEARCH_UPPER, color="tab:red", ls="--", lw=1)
        ax.text(-0.55, SEARCH_UPPER, "upper end of the search (10 kg)", ha="left", va="bottom",
                fontsize=8, color="tab:red")
    ax.axhline(1.0, color="0.6", ls=":", lw=1)
    ax.text(-0.55, 1.0, "training mass 1 kg", ha="left", va="bottom", fontsize=8,
            color="0.4")
    ax.set_xticks(range(len(GAMMAS)))
    ax.set_xticklabels(labels, fontsize=9)
    ax.set_xlim(-0.6, len(GAMMAS) - 0.4)
    ax.set_ylim(min(bottom, 0.0) - 0.04 * top, 1.3 * top)
    ax.set_yticks([t for t in ax.get_yticks() if 0 <= t <= 1.3 * top])
    ax.axhline(0.0, color="0.8", lw=0.8, zorder=0)
    ax.set_xlabel("γ (0.25-1.0: value-gradient robust policy; ∞: value-gradient standard policy)")
    ax.set_ylabel("max m [kg]")
    ax.grid(axis="y", alpha=0.3)
    ax.set_title(f"Table 1: heaviest pendulum swung up from θ(0) = 5π/6 (μ = "
                 f"{data.get('mu', 0.01)}, t_up > 5 s)\n{data['controllers']} controllers per γ "
                 f"(seeds {data['seed']}..{data['seed'] + data['controllers'] - 1}), "
                 f"{data['trials']} learning trials each", fontsize=10.5)
    ax.legend(loc="upper center", ncol=2, fontsize=8.5, framealpha=0.9)
    pc.save_png(fig, png)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Draw Table 1 (max m per γ).")
    parser.add_argument("folder", metavar="DIR", help="folder with table1.json")
    parser.add_argument("--png", metavar="PATH", help="output PNG (default: DIR/table1.png)")
    args = parser.parse_args(argv)

    def body():
        data = read_table1(args.folder)
        png = args.png or os.path.join(args.folder, "table1.png")
        pc.check_png_folder(png)
        draw(data, png)
        pc.write_json(os.path.splitext(png)[0] + "_stats.json", table1_stats(data))
        print(png)
        return 0

    return pc.run_main(PROGRAM, body)


if __name__ == "__main__":
    sys.exit(main())
