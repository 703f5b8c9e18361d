"""The evaluate runs of Figs. 8 and 9 (their command lines, made for reproduce.py's steps and
for plot_fig8.py / plot_fig9.py alike) and their results: what fig8_rates.* and fig9_pairs.*
record."""

import os

import numpy as np

from . import evaluations, paper, swingup
from .files import InputError, read_columns

TARGET_ROBUST_AT_035 = 0.70   # issue 6: robust ≥ 70 % at 0.35 kg
TASK = "cart_pole_swing_up"


def remedy(figure):
    return (f"run reproduce.py --only cartpole, or analysis/run_evaluations.py {figure} with the "
            f"arguments of plot_{figure}.py")


def _tests_options(tests, seed):
    return (["--tests", str(tests), "--seed", str(seed), "--stop-at-success"],
            {"tests": tests, "seed": seed, "stop_at_success": True})


def fig8_runs(evaluate, pair, stem, masses, tests, seed):
    """Per scheme, controller and pole mass: `tests` greedy trials from θ(0) ~ U(-π, π) (the
    same starts everywhere: --seed), each ended once it has succeeded; files <stem>_runs/."""
    options, expect = _tests_options(tests, seed)
    runs = []
    for scheme, (_, files) in pair.items():
        for k, (c, controller) in enumerate(files):
            for m in masses:
                result = os.path.join(stem + "_runs", f"{scheme}-{k}-mp{m!r}.json")
                runs.append(evaluations.make_run(evaluate, controller, options, {"mp": m},
                                                 result, (scheme, k, m), c, expect=expect))
    return runs


def _fig8_scheme(s, files, results, masses):
    rates = np.array([r["success_rate"] for r in results]).reshape(len(files), len(masses))
    return {"controllers": len(files), "seeds": swingup.seeds_text(s),
            "controller_seeds": [int(c["seed"]) for c, _ in files],
            "rates": rates.tolist(), "mean": rates.mean(axis=0).tolist(),
            "sd": rates.std(axis=0).tolist(), "diverged": len(s.get("diverged", [])),
            "settings": s.get("settings"), "input_gain": s.get("input_gain"),
            "commands": [r["command"] for r in results]}


def fig8_results(pair, runs, masses):
    """(per-scheme statistics, CSV rows, checks) of the runs of fig8_runs."""
    results = []
    for run in runs:
        r = evaluations.read(run, remedy("fig8"))
        r["command"] = run.command()
        results.append(r)
    stats = {scheme: _fig8_scheme(s, files, [r for run, r in zip(runs, results)
                                             if run.key[0] == scheme], masses)
             for scheme, (s, files) in pair.items()}
    rows = [[run.key[0], int(run.controller["seed"]), os.path.basename(run.argv[2]),
             run.key[2], r["successes"], r["tests"], r["success_rate"]]
            for run, r in zip(runs, results)]
    robust, standard = np.array(stats["vg-robust"]["mean"]), np.array(stats["vg-standard"]["mean"])
    checks = {"robust_at_least_standard_everywhere": bool(np.all(robust >= standard))}
    if 0.35 in masses:
        k = masses.index(0.35)
        checks["robust_at_0.35"] = float(robust[k])
        checks["standard_at_0.35"] = float(standard[k])
        checks["robust_at_least_70_percent_at_0.35"] = bool(robust[k] >= TARGET_ROBUST_AT_035)
    return stats, rows, checks


def parse_masses(text):
    try:
        masses = [float(x) for x in text.split(",")]
    except ValueError:
        raise InputError(f"--masses {text!r}: not a comma-separated list of numbers")
    if not masses or any(not (m > 0 and np.isfinite(m)) for m in masses):
        raise InputError(f"--masses {text!r}: masses must be finite and > 0")
    return sorted(set(masses))


# --- Fig. 9 -----------------------------------------------------------------------------------


def fig9_runs(evaluate, pair, stem, tests, seed):
    """(traces, random): per pair k and scheme a greedy trial on the paper's Fig. 9 cart-pole
    from rest at θ(0) = π with --trace and --linearize; and per controller `tests` trials from
    random starts on the same cart-pole. Files <stem>_runs/, <stem>_traces/."""
    files = {scheme: f for scheme, (_, f) in pair.items()}
    n = min(len(f) for f in files.values())
    options = ["--theta0", repr(paper.FIG9_THETA0), "--duration", repr(paper.FIG9_DURATION),
               "--linearize"]
    expect = {"theta0": paper.FIG9_THETA0, "duration": paper.FIG9_DURATION}
    test_options, test_expect = _tests_options(tests, seed)
    traces, random = [], []
    for k in range(n):
        for scheme in files:
            c, controller = files[scheme][k]
            name = os.path.join(stem + "_runs", f"{scheme}-{k}")
            traces.append(evaluations.make_run(
                evaluate, controller, options, paper.FIG9_CONDITION, name + ".json",
                (k, scheme), c, trace=os.path.join(stem + "_traces", f"{scheme}-{k}.csv"),
                expect=expect))
            random.append(evaluations.make_run(
                evaluate, controller, test_options, paper.FIG9_CONDITION, name + "-random.json",
                (k, scheme), c, expect=test_expect))
    return traces, random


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


def _fig9_pairs(trace_runs):
    pairs, traces, rows = [], {}, []
    for run in trace_runs:
        k, scheme = run.key
        r = evaluations.read(run, remedy("fig9"))
        r["command"] = run.command()
        r["seed"] = int(run.controller["seed"])
        r["trace"] = run.trace
        if k == len(pairs):
            pairs.append({})
        pairs[k][scheme] = r
        traces[(scheme, k)] = read_columns(run.trace, ["t", "x", "theta", "u0"])
        rows.append([k, scheme, r["seed"], r["t_up"], int(bool(r.get("failed"))),
                     int(bool(r["success"]))])
    return pairs, traces, rows


def fig9_results(trace_runs, random_runs, tests, seed):
    """(pairs, traces {(scheme, k): columns}, CSV rows, counts) of the runs of fig9_runs."""
    pairs, traces, rows = _fig9_pairs(trace_runs)
    schemes = swingup.PAIR_SCHEMES
    counts = {"pairs": len(pairs),
              "vg-robust_success": sum(p["vg-robust"]["success"] for p in pairs),
              "vg-standard_success": sum(p["vg-standard"]["success"] for p in pairs),
              "robust_only": sum(p["vg-robust"]["success"] and not p["vg-standard"]["success"]
                                 for p in pairs),
              "standard_only": sum(p["vg-standard"]["success"]
                                   and not p["vg-robust"]["success"] for p in pairs)}
    counts["bottom_poles"] = {s: bottom_poles([p[s] for p in pairs]) for s in schemes}
    random_starts = {}
    for scheme in schemes:
        rates = [evaluations.read(run, remedy("fig9"))["success_rate"] for run in random_runs
                 if run.key[1] == scheme]
        random_starts[scheme] = {"rates": rates, "mean": float(np.mean(rates))}
    counts["random_starts"] = {"tests": tests, "seed": seed, **random_starts}
    return pairs, traces, rows, counts


def first_robust_only(pairs):
    """The first pair in which only the robust controller succeeds, else 0."""
    return next((k for k, p in enumerate(pairs) if p["vg-robust"]["success"]
                 and not p["vg-standard"]["success"]), 0)
