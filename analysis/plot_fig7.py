#!/usr/bin/python3
"""Draw Fig. 7 of Morimoto & Doya (2005): swing-up with a changed pendulum, robust vs standard.

    plot_fig7.py ROBUST_DIR STANDARD_DIR [--evaluate PATH] [--controller K] [--png PATH]

ROBUST_DIR and STANDARD_DIR are pendulum_swingup output folders of the schemes vg-robust and
vg-standard. For every pair k (controller-k.json of both folders, k = 0 .. min(K_r, K_s) - 1)
the script runs build/bin/evaluate (greedy, no noise, no disturber; θ(0) = 5π/6, θ̇(0) = 0,
20 s) under the two conditions of the paper:

  A: m = 1.0 kg, μ = 0.01 (the training pendulum),   B: m = 3.0 kg, μ = 0.5,

with --trace, and counts the pairs in which the robust controller succeeds and the standard one
fails (success: t_up > 5 s). Top row: θ(t) of pair K (default 0; the paper shows one pair),
(A) and (B); bottom row: all pairs. Dash-dot lines mark the upright positions θ = 2πk.

Writes, next to the PNG (default: fig7.png in the folder above ROBUST_DIR):
  fig7_traces/<scheme>-<k>-<A|B>.csv   the traces (t, theta, theta_dot, u0), from evaluate
  fig7_pairs.csv                       one row per pair, condition and scheme (up_at_end:
                                       |θ wrapped| < π/4 at the end of the trial)
  fig7_pairs.json                      the conditions, the evaluate results and the counts
(the names follow the PNG's: <stem>_traces/, <stem>_pairs.*).

--evaluate: the evaluate program (default: build/bin/evaluate of the repository that holds
this script).

Exit status: 0 success, 2 missing or malformed input (one-line message), 1 other failures
(e.g. evaluate fails).
"""

import argparse
import json
import math
import os
import sys

import numpy as np

import pendulum_common as pc

PROGRAM = "plot_fig7.py"
CONDITIONS = (("A", {"m": 1.0, "mu": 0.01}), ("B", {"m": 3.0, "mu": 0.5}))
THETA0 = 5 * math.pi / 6
DURATION = 20.0
SUCCESS_T_UP = 5.0
UP_ANGLE = math.pi / 4  # "up": |θ wrapped| < π/4, as for t_up


def read_trace(path):
    header, data = pc._read_csv(path, ["t", "theta"])
    return data[:, header.index("t")], data[:, header.index("theta")]


def pi_label(j):
    return {0: "0", 1: "π", -1: "-π"}.get(j, f"{j}π")


def draw(pairs, traces, counts, shown_k, facts, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    colors = {"vg-robust": "C0", "vg-standard": "C1"}
    names = {"vg-robust": "robust (γ = {})".format(facts["vg-robust"]),
             "vg-standard": "standard (γ = ∞)"}
    fig, axes = plt.subplots(2, 2, figsize=(13, 8.6), sharex=True)
    all_theta = np.concatenate([th for (_, th) in traces.values()])
    lo = min(-0.5, all_theta.min()) - 0.4
    hi = max(all_theta.max(), 2 * math.pi) + 0.4
    for col, (cond, params) in enumerate(CONDITIONS):
        label = f"m = {params['m']:g} kg, μ = {params['mu']:g}"
        for row in range(2):
            ax = axes[row, col]
            for k in range(math.floor(lo / (2 * math.pi)), math.ceil(hi / (2 * math.pi)) + 1):
                ax.axhline(2 * math.pi * k, color="0.3", ls="-.", lw=1.0, zorder=1)
            ax.axhline(THETA0, color="0.6", ls=":", lw=0.8, zorder=1)
            ax.set_ylim(lo, hi + 0.24 * (hi - lo))  # headroom for the legend / the counts
            ax.set_xlim(0, DURATION)
            ticks = [j * math.pi for j in range(math.ceil(lo / math.pi), math.floor(hi / math.pi) + 1)]
            ax.set_yticks(ticks)
            ax.set_yticklabels([pi_label(round(t / math.pi)) for t in ticks])
            ax.grid(True, axis="x", alpha=0.3)
            ax.set_ylabel(r"$\theta$ [rad]")
        ax = axes[0, col]
        for scheme in ("vg-standard", "vg-robust"):
            t, th = traces[(scheme, shown_k, cond)]
            r = pairs[shown_k][cond][scheme]
            ax.plot(t, th, "-", color=colors[scheme], lw=1.6, zorder=3,
                    label=f"{names[scheme]}: t_up = {r['t_up']:.2f} s, "
                          f"{'success' if r['success'] else 'failure'}"
                          + (" (over-rotated)" if r.get("failed") else ""))
        ax.legend(loc="upper left", fontsize=8.5, framealpha=0.92)
        ax.set_title(f"({cond}) {label}: controller {shown_k} of each scheme", fontsize=10.5,
                     loc="left")
        ax = axes[1, col]
        for (scheme, k, c), (t, th) in sorted(traces.items()):
            if c == cond:
                ax.plot(t, th, "-", color=colors[scheme], lw=0.8, alpha=0.55, zorder=2)
        n = counts["pairs"]
        if cond == "A":
            text = (f"both succeed in {counts['A_both_succeed']} of {n} pairs "
                    f"(robust {counts['A_robust_success']}, standard "
                    f"{counts['A_standard_success']})")
        else:
            text = (f"robust succeeds and standard fails in {counts['B_robust_only']} of {n} "
                    f"pairs\n(robust {counts['B_robust_success']}, standard "
                    f"{counts['B_standard_success']} successes)")
        ax.set_title(f"({cond}) {label}: all {n} pairs", fontsize=10.5, loc="left")
        ax.text(0.98, 0.97, text, transform=ax.transAxes, ha="right", va="top", fontsize=8.5,
                bbox=dict(boxstyle="round", fc="white", ec="0.7", alpha=0.92))
        ax.set_xlabel("t [s]")
    handles = [Line2D([], [], color="C0", lw=1.6), Line2D([], [], color="C1", lw=1.6),
               Line2D([], [], color="0.3", ls="-.", lw=1.0),
               Line2D([], [], color="0.6", ls=":", lw=0.8)]
    fig.legend(handles, [f"value-gradient {names['vg-robust']}",
                         f"value-gradient {names['vg-standard']}",
                         "upright positions θ = 2πk", "θ(0) = 5π/6"],
               loc="lower center", ncol=4, fontsize=9, frameon=False)
    fig.suptitle(f"Fig. 7 reproduction: swing-up from θ(0) = 5π/6, greedy controllers after "
                 f"{facts['trials']} trials (success: t_up > {SUCCESS_T_UP:g} s)", fontsize=11)
    fig.tight_layout(rect=(0, 0.04, 1, 0.96))
    pc.save_png(fig, png)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Draw Fig. 7 (swing-up trajectories of the "
                                     "robust and the standard value-gradient controllers with "
                                     "a changed pendulum) and count the successful pairs.")
    pc.add_pair_arguments(parser, "pendulum_swingup")
    parser.add_argument("--controller", type=int, default=0, metavar="K",
                        help="pair drawn in the top row (default 0)")
    parser.add_argument("--png", metavar="PATH",
                        help="output PNG (default: fig7.png in the folder above ROBUST_DIR)")
    args = parser.parse_args(argv)

    def body():
        runs = pc.read_pair(args.robust, args.standard)
        summaries = {scheme: s for scheme, (s, _) in runs.items()}
        n = min(len(f) for _, f in runs.values())
        if not 0 <= args.controller < n:
            raise pc.InputError(f"--controller {args.controller}: there are {n} pairs")
        dirs = {"vg-robust": args.robust, "vg-standard": args.standard}
        pc.check_evaluate(args.evaluate)
        png = args.png or os.path.join(os.path.dirname(os.path.abspath(args.robust)), "fig7.png")
        pc.check_png_folder(png)
        stem = os.path.splitext(png)[0]
        trace_dir = stem + "_traces"
        os.makedirs(trace_dir, exist_ok=True)

        pairs, traces, rows = [], {}, []
        for k in range(n):
            pair = {}
            for cond, params in CONDITIONS:
                pair[cond] = {}
                for scheme in dirs:
                    c, controller = runs[scheme][1][k]
                    trace = os.path.join(trace_dir, f"{scheme}-{k}-{cond}.csv")
                    r = pc.run_evaluate(args.evaluate, controller, params,
                                        ["--theta0", repr(THETA0), "--duration", repr(DURATION)],
                                        trace)
                    r["success"] = bool(r.get("success", float(r["t_up"]) > SUCCESS_T_UP))
                    r["seed"] = c["seed"]
                    r["trace"] = trace
                    pair[cond][scheme] = r
                    traces[(scheme, k, cond)] = read_trace(trace)
                    th_end = traces[(scheme, k, cond)][1][-1]
                    r["up_at_end"] = bool(abs(math.atan2(math.sin(th_end), math.cos(th_end)))
                                          < UP_ANGLE)
                    rows.append([k, cond, scheme, r["seed"], params["m"], params["mu"],
                                 r["t_up"], int(bool(r.get("failed"))), int(r["success"]),
                                 int(r["up_at_end"])])
            pairs.append(pair)

        def count(cond, pred):
            return sum(1 for p in pairs if pred(p[cond]["vg-robust"]["success"],
                                                p[cond]["vg-standard"]["success"]))

        counts = {
            "pairs": n,
            "A_both_succeed": count("A", lambda r, s: r and s),
            "A_robust_success": count("A", lambda r, s: r),
            "A_standard_success": count("A", lambda r, s: s),
            "B_robust_only": count("B", lambda r, s: r and not s),
            "B_robust_success": count("B", lambda r, s: r),
            "B_standard_success": count("B", lambda r, s: s),
            "B_standard_only": count("B", lambda r, s: s and not r),
            # failures that are nevertheless up at t = 20 s (swung up too late for t_up > 5 s)
            "B_robust_failed_but_up_at_end": sum(
                1 for p in pairs if not p["B"]["vg-robust"]["success"]
                and p["B"]["vg-robust"]["up_at_end"]),
            "B_standard_failed_but_up_at_end": sum(
                1 for p in pairs if not p["B"]["vg-standard"]["success"]
                and p["B"]["vg-standard"]["up_at_end"]),
        }
        seeds = {s: [c["seed"] for c in summaries[s]["per_controller"][:n]] for s in summaries}
        facts = {"vg-robust": pc.gamma_text(summaries["vg-robust"]),
                 "trials": summaries["vg-robust"]["trials"]}
        draw(pairs, traces, counts, args.controller, facts, png)

        csv_lines = ["pair,condition,scheme,seed,m,mu,t_up,over_rotated,success,up_at_end"]
        csv_lines += [",".join(str(x) for x in row) for row in rows]
        pc.write_text(stem + "_pairs.csv", "\n".join(csv_lines) + "\n")
        pc.write_json(stem + "_pairs.json", {
            "conditions": {c: p for c, p in CONDITIONS}, "theta0": THETA0,
            "duration": DURATION, "success_t_up": SUCCESS_T_UP, "evaluate": args.evaluate,
            "folders": {s: os.path.abspath(d) for s, d in dirs.items()}, "seeds": seeds,
            "counts": counts, "shown_pair": args.controller,
            "pairs": [{"pair": k, **p} for k, p in enumerate(pairs)]})
        print(png)
        return 0

    return pc.run_main(PROGRAM, body)


if __name__ == "__main__":
    sys.exit(main())
