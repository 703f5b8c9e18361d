"""Fig. 7's evaluate runs (their command lines, made for reproduce.py's step and for
plot_fig7.py alike) and their results: per pair and condition, what fig7_pairs.json records."""

import math
import os

from . import evaluations, paper, swingup, tasks
from .files import read_columns

REMEDY = ("run reproduce.py --only pendulum, or analysis/run_evaluations.py fig7 with the "
          "arguments of plot_fig7.py")


def fig7_runs(evaluate, pair, stem):
    """The evaluate runs of Fig. 7: for every pair k (controller-k of the vg-robust and the
    vg-standard folder of `pair`, swingup.read_pair) and condition of the paper, a greedy trial
    from θ(0) = 5π/6 with its trace; files <stem>_runs/, <stem>_traces/."""
    files = {scheme: f for scheme, (_, f) in pair.items()}
    options = ["--theta0", repr(paper.FIG7_THETA0), "--duration", repr(paper.FIG7_DURATION)]
    expect = {"theta0": paper.FIG7_THETA0, "duration": paper.FIG7_DURATION}
    runs = []
    for k in range(min(len(f) for f in files.values())):
        for cond, params in paper.FIG7_CONDITIONS:
            for scheme in swingup.PAIR_SCHEMES:
                c, controller = files[scheme][k]
                name = f"{scheme}-{k}-{cond}"
                runs.append(evaluations.make_run(
                    evaluate, controller, options, params,
                    os.path.join(stem + "_runs", name + ".json"), (k, cond, scheme), c,
                    trace=os.path.join(stem + "_traces", name + ".csv"), expect=expect))
    return runs


def _fig7_result(run, remedy):
    """A run's result as fig7_pairs.json records it, and its trace (t, θ)."""
    r = evaluations.read(run, remedy)
    r["command"] = run.command()
    r["success"] = bool(r.get("success", float(r["t_up"]) > tasks.PENDULUM_SUCCESS_TIME))
    r["seed"] = run.controller["seed"]
    r["trace"] = run.trace
    trace = read_columns(run.trace, ["t", "theta"])
    th_end = trace["theta"][-1]
    r["up_at_end"] = bool(abs(math.atan2(math.sin(th_end), math.cos(th_end)))
                          < tasks.PENDULUM_UP_ANGLE)
    return r, (trace["t"], trace["theta"])


def _fig7_counts(pairs):
    def count(cond, pred):
        return sum(1 for p in pairs if pred(p[cond]["vg-robust"]["success"],
                                            p[cond]["vg-standard"]["success"]))

    def late(scheme):  # failures that are nevertheless up at t = 20 s (swung up too late)
        return sum(1 for p in pairs
                   if not p["B"][scheme]["success"] and p["B"][scheme]["up_at_end"])

    return {"pairs": len(pairs),
            "A_both_succeed": count("A", lambda r, s: r and s),
            "A_robust_success": count("A", lambda r, s: r),
            "A_standard_success": count("A", lambda r, s: s),
            "B_robust_only": count("B", lambda r, s: r and not s),
            "B_robust_success": count("B", lambda r, s: r),
            "B_standard_success": count("B", lambda r, s: s),
            "B_standard_only": count("B", lambda r, s: s and not r),
            "B_robust_failed_but_up_at_end": late("vg-robust"),
            "B_standard_failed_but_up_at_end": late("vg-standard")}


def fig7_results(runs, remedy=REMEDY):
    """(pairs [{cond: {scheme: result}}], traces {(scheme, k, cond): (t, θ)}, CSV rows,
    counts) of the runs of fig7_runs."""
    n = max(r.key[0] for r in runs) + 1
    pairs, traces, rows = [{c: {} for c, _ in paper.FIG7_CONDITIONS} for _ in range(n)], {}, []
    params = dict(paper.FIG7_CONDITIONS)
    for run in runs:
        k, cond, scheme = run.key
        r, traces[(scheme, k, cond)] = _fig7_result(run, remedy)
        pairs[k][cond][scheme] = r
        rows.append([k, cond, scheme, r["seed"], params[cond]["m"], params[cond]["mu"],
                     r["t_up"], int(bool(r.get("failed"))), int(r["success"]),
                     int(r["up_at_end"])])
    return pairs, traces, rows, _fig7_counts(pairs)


def fig7_record(pair, folders_, evaluate, pairs, counts, shown_pair):
    """The content of fig7_pairs.json."""
    n = counts["pairs"]
    seeds = {s: [c["seed"] for c in pair[s][0]["per_controller"][:n]] for s in pair}
    return {"conditions": {c: p for c, p in paper.FIG7_CONDITIONS},
            "theta0": paper.FIG7_THETA0, "duration": paper.FIG7_DURATION,
            "success_t_up": tasks.PENDULUM_SUCCESS_TIME, "evaluate": evaluate,
            "folders": {s: os.path.abspath(d) for s, d in folders_.items()}, "seeds": seeds,
            "counts": counts, "shown_pair": shown_pair,
            "pairs": [{"pair": k, **p} for k, p in enumerate(pairs)]}


def step(runs):
    return evaluations.step(runs, "evaluate-fig7")
