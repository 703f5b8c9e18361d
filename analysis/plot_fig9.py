#!/usr/bin/python3
"""Draw Fig. 9 of Morimoto & Doya (2005): cart-pole swing-up with a changed cart-pole.

    plot_fig9.py ROBUST_DIR STANDARD_DIR [--evaluate PATH] [--controller K] [--png PATH]

ROBUST_DIR and STANDARD_DIR are cartpole_swingup output folders of the schemes vg-robust and
vg-standard. For every pair k (the k-th controller of both folders) the script runs
build/bin/evaluate (greedy, no noise, no disturber, 20 s) with --trace on the cart-pole of the
paper's Fig. 9,

    m_p = 0.35 kg, μ_p = 0.005, m_c = 1.5 kg (trained with 0.1 kg, 2e-6, 1.0 kg), θ(0) = π,

and counts the pairs in which the robust controller succeeds (t_up > 5 s, |θ| < 12°) and the
standard one fails. On the same cart-pole it also runs every controller from --tests random starts
θ(0) ~ U(-π, π) (evaluate --tests N --seed S, the starts of Fig. 8) and reports the success rates. The figure shows pair K (default: the first such pair, else 0; the paper
shows one): θ(t), x(t) and the force F(t) of the robust (A) and the standard (B) controller, and
θ(t) of all pairs below.

Writes, next to the PNG (default: fig9.png in the folder above ROBUST_DIR):
  fig9_traces/<scheme>-<k>.csv   the traces (t, x, v, theta, theta_dot, u0), from evaluate
  fig9_pairs.csv                 one row per pair and scheme
  fig9_pairs.json                the condition, the evaluate results and the counts, and the
                                 closed loop's poles at the start (evaluate --linearize): how fast
                                 each controller pumps the swing and drifts the cart there

Exit status: 0 success, 2 missing or malformed input (one-line message), 1 other failures.
"""

import argparse
import math
import os
import sys

import numpy as np

import pendulum_common as pc

PROGRAM = "plot_fig9.py"
CONDITION = {"mp": 0.35, "mu_p": 0.005, "mc": 1.5}
THETA0 = math.pi
DURATION = 20.0
TRACK = 3.6  # m (appendix C)
NAMES = {"vg-robust": "robust", "vg-standard": "standard"}
COLORS = {"vg-robust": "C0", "vg-standard": "C1"}


def bottom_poles(results):
    """The closed loop at rest at the bottom, per controller, from evaluate --linearize: the growth
    rate [1/s] of the pole's swing (the real part of the pole pair with the largest frequency,
    about 4 rad/s here: > 0 pumps energy into the swing) and the fastest of the other modes (the
    cart's; > 0 drifts the cart away)."""
    swing, other = [], []
    for r in results:
        cl = r["closed_loop"]
        poles = list(zip(cl["poles_real"], cl["poles_imag"]))
        fastest = max(abs(im) for _, im in poles)
        swing.append(max(re for re, im in poles if abs(im) == fastest))
        other.append(max((re for re, im in poles if abs(im) != fastest), default=None))
    return {"swing_growth": swing, "other_growth": other,
            "swing_growth_mean": float(np.mean(swing)),
            "pumping": int(sum(g > 0 for g in swing))}


def read_trace(path):
    header, data = pc._read_csv(path, ["t", "x", "theta", "u0"])
    return {k: data[:, header.index(k)] for k in ("t", "x", "theta", "u0")}


def draw(pairs, traces, counts, shown_k, trials, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rs = counts["random_starts"]
    fig, axes = plt.subplots(4, 2, figsize=(12.5, 11), sharex=True,
                             gridspec_kw={"height_ratios": [1.2, 0.8, 0.8, 1.2]})
    all_theta = np.concatenate([tr["theta"] for tr in traces.values()])
    lo, hi = min(-0.5, all_theta.min()) - 0.4, max(all_theta.max(), 2 * math.pi) + 0.4
    for col, scheme in enumerate(("vg-robust", "vg-standard")):
        tr = traces[(scheme, shown_k)]
        r = pairs[shown_k][scheme]
        outcome = "success" if r["success"] else "failure"
        if r.get("failed"):
            outcome += ", hit the track end" if np.abs(tr["x"]).max() > TRACK else ", over-rotated"
        ax = axes[0, col]
        for k in range(math.floor(lo / (2 * math.pi)), math.ceil(hi / (2 * math.pi)) + 1):
            ax.axhline(2 * math.pi * k, color="0.3", ls="-.", lw=1.0)
        ax.plot(tr["t"], tr["theta"], color=COLORS[scheme], lw=1.6)
        ax.set_ylim(lo, hi)
        ax.set_ylabel(r"$\theta$ [rad]")
        ax.set_title(f"({'AB'[col]}) {NAMES[scheme]} controller {shown_k} (seed {r['seed']}): "
                     f"t_up = {r['t_up']:.2f} s, {outcome}", fontsize=10, loc="left")
        ax = axes[1, col]
        for edge in (-TRACK, TRACK):
            ax.axhline(edge, color="0.3", ls="--", lw=1.0)
        ax.plot(tr["t"], tr["x"], color=COLORS[scheme], lw=1.4)
        ax.set_ylim(-TRACK - 0.5, TRACK + 0.5)
        ax.set_ylabel("x [m]")
        ax = axes[2, col]
        ax.plot(tr["t"][1:], tr["u0"][1:], color=COLORS[scheme], lw=0.9)
        ax.set_ylim(-21, 21)
        ax.set_ylabel("F [N]")
        ax = axes[3, col]
        for k in range(math.floor(lo / (2 * math.pi)), math.ceil(hi / (2 * math.pi)) + 1):
            ax.axhline(2 * math.pi * k, color="0.3", ls="-.", lw=1.0)
        for (s, k), t in sorted(traces.items()):
            if s == scheme:
                ax.plot(t["t"], t["theta"], color=COLORS[scheme], lw=0.8, alpha=0.55)
        ax.set_ylim(lo, hi)
        ax.set_ylabel(r"$\theta$ [rad]")
        ax.set_xlabel("t [s]")
        ax.set_title(f"all {counts['pairs']} {NAMES[scheme]} controllers: "
                     f"{counts[scheme + '_success']} succeed", fontsize=10, loc="left")
        for a in axes[:, col]:
            a.grid(True, axis="x", alpha=0.3)
            a.set_xlim(0, DURATION)
    fig.suptitle(f"Fig. 9 reproduction: m_p = {CONDITION['mp']} kg, μ_p = {CONDITION['mu_p']}, "
                 f"m_c = {CONDITION['mc']} kg, θ(0) = π; greedy controllers after {trials} trials"
                 f"\nrobust succeeds and standard fails in {counts['robust_only']} of "
                 f"{counts['pairs']} pairs (dash-dot: upright θ = 2πk, dashed: track ends)\n"
                 f"from {rs['tests']} random starts θ(0) ~ U(-π, π) the same cart-pole is swung up "
                 f"in {100 * rs['vg-robust']['mean']:.0f} % (robust) and "
                 f"{100 * rs['vg-standard']['mean']:.0f} % (standard) of the trials",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    pc.save_png(fig, png)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Draw Fig. 9 (cart-pole swing-up trajectories "
                                     "of the robust and the standard controllers with a changed "
                                     "cart-pole) and count the pairs.")
    pc.add_pair_arguments(parser, "cartpole_swingup")
    parser.add_argument("--controller", type=int, metavar="K",
                        help="pair drawn in the top rows (default: the first pair in which only "
                             "the robust controller succeeds, else 0)")
    parser.add_argument("--tests", type=int, default=50,
                        help="random starts per controller on the changed cart-pole (default 50)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random starts (default 1)")
    parser.add_argument("--png", metavar="PATH",
                        help="output PNG (default: fig9.png in the folder above ROBUST_DIR)")
    args = parser.parse_args(argv)

    def body():
        if args.tests < 1 or args.seed < 0:
            raise pc.InputError("--tests must be >= 1 and --seed >= 0")
        dirs = {"vg-robust": args.robust, "vg-standard": args.standard}
        runs = pc.read_pair(args.robust, args.standard, "cart_pole_swing_up")
        files = {scheme: f for scheme, (_, f) in runs.items()}
        trials = runs["vg-robust"][0]["trials"]
        n = min(len(f) for f in files.values())
        if args.controller is not None and not 0 <= args.controller < n:
            raise pc.InputError(f"--controller {args.controller}: there are {n} pairs")
        pc.check_evaluate(args.evaluate)
        png = args.png or os.path.join(os.path.dirname(os.path.abspath(args.robust)), "fig9.png")
        pc.check_png_folder(png)
        stem = os.path.splitext(png)[0]
        trace_dir = stem + "_traces"
        os.makedirs(trace_dir, exist_ok=True)

        pairs, traces, rows = [], {}, []
        options = ["--theta0", repr(THETA0), "--duration", repr(DURATION), "--linearize"]
        for k in range(n):
            pair = {}
            for scheme in dirs:
                c, controller = files[scheme][k]
                trace = os.path.join(trace_dir, f"{scheme}-{k}.csv")
                r = pc.run_evaluate(args.evaluate, controller, CONDITION, options, trace)
                r["seed"] = int(c["seed"])
                r["trace"] = trace
                pair[scheme] = r
                traces[(scheme, k)] = read_trace(trace)
                rows.append([k, scheme, r["seed"], r["t_up"], int(bool(r.get("failed"))),
                             int(bool(r["success"]))])
            pairs.append(pair)
        counts = {"pairs": n,
                  "vg-robust_success": sum(p["vg-robust"]["success"] for p in pairs),
                  "vg-standard_success": sum(p["vg-standard"]["success"] for p in pairs),
                  "robust_only": sum(p["vg-robust"]["success"] and not p["vg-standard"]["success"]
                                     for p in pairs),
                  "standard_only": sum(p["vg-standard"]["success"]
                                       and not p["vg-robust"]["success"] for p in pairs)}
        counts["bottom_poles"] = {scheme: bottom_poles([p[scheme] for p in pairs])
                                  for scheme in dirs}
        random_starts = {}
        for scheme in dirs:
            rates = [pc.run_evaluate(args.evaluate, controller, CONDITION,
                                     ["--tests", str(args.tests), "--seed", str(args.seed),
                                      "--stop-at-success"])
                     ["success_rate"] for _, controller in files[scheme][:n]]
            random_starts[scheme] = {"rates": rates, "mean": float(np.mean(rates))}
        counts["random_starts"] = {"tests": args.tests, "seed": args.seed, **random_starts}
        shown = args.controller
        if shown is None:
            shown = next((k for k, p in enumerate(pairs) if p["vg-robust"]["success"]
                          and not p["vg-standard"]["success"]), 0)
        draw(pairs, traces, counts, shown, trials, png)
        csv_lines = ["pair,scheme,seed,t_up,failed,success"]
        csv_lines += [",".join(str(x) for x in row) for row in rows]
        pc.write_text(stem + "_pairs.csv", "\n".join(csv_lines) + "\n")
        pc.write_json(stem + "_pairs.json", {
            "condition": CONDITION, "theta0": THETA0, "duration": DURATION,
            "evaluate": args.evaluate, "counts": counts, "shown_pair": shown,
            "folders": {s: os.path.abspath(d) for s, d in dirs.items()},
            "pairs": [{"pair": k, **p} for k, p in enumerate(pairs)]})
        print(png)
        return 0

    return pc.run_main(PROGRAM, body)


if __name__ == "__main__":
    sys.exit(main())
