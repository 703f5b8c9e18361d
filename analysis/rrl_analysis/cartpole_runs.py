"""The runs of Figs. 8 and 9 and their results, what fig8_rates.* and fig9_pairs.* record:
Fig. 8's one evaluate_grid command and the reading of its grid.json, Fig. 9's evaluate runs
(their command lines made for reproduce.py's steps and for plot_fig8.py / plot_fig9.py
alike)."""

import os

import numpy as np

from . import evaluations, paper, swingup
from .files import InputError, get, is_number, load_object, read_columns

TARGET_ROBUST_AT_035 = 0.70   # issue 6: robust ≥ 70 % at 0.35 kg
TASK = "cart_pole_swing_up"
GRID_FORMAT, GRID_VERSION = "rrl-evaluation-grid", 1   # evaluate_grid's grid.json
FIG8_AXIS = "mp"                                       # Fig. 8's one axis: the pole mass


def remedy(figure):
    return (f"run reproduce.py --only cartpole, or analysis/run_evaluations.py {figure} with the "
            f"arguments of plot_{figure}.py")


def _tests_options(tests, seed):
    return (["--tests", str(tests), "--seed", str(seed)], {"tests": tests, "seed": seed})


# --- Fig. 8 -----------------------------------------------------------------------------------


def fig8_controllers(pair):
    """The controller files of Fig. 8, in the grid's order: those of vg-robust, then of
    vg-standard, each in index order."""
    return [path for _, files in pair.values() for _, path in files]


def fig8_command(evaluate_grid, pair, grid, masses, tests, seed, threads=None):
    """The one evaluate_grid command of Fig. 8: every controller of both folders at every pole
    mass, `tests` greedy trials from θ(0) ~ U(-π, π) (the same starts everywhere: --seed), each
    run to its end; its output in the folder `grid` (an earlier one replaced). A cell is what
    `evaluate --controller FILE --tests N --seed S --set mp=M` gives (the masses written as that --set writes them: repr, the same doubles)."""
    options, _ = _tests_options(tests, seed)
    return ([evaluate_grid, "--controller"] + fig8_controllers(pair)
            + ["--grid", f"{FIG8_AXIS}=" + ",".join(repr(m) for m in masses)] + options
            + ["--out", grid, "--replace"]
            + (["--threads", str(threads)] if threads is not None else []))


def _ran_in(grid, command_line):
    """The folder evaluate_grid ran from, as its --out (relative to it) and the grid's place
    tell; None when --out was absolute or does not end the grid's path."""
    if "--out" not in command_line[:-1]:
        return None
    out = os.path.normpath(command_line[command_line.index("--out") + 1])
    here = os.path.abspath(grid)
    if os.path.isabs(out) or not here.endswith(os.sep + out):
        return None
    return here[:-len(out) - 1] or os.sep


def _grid_mismatch(g, grid, pair, masses, tests, seed):
    """Why the grid.json `g` (in the folder `grid`) is not Fig. 8's grid of these arguments
    (None: it is)."""
    if g.get("format") != GRID_FORMAT or g.get("version") != GRID_VERSION:
        return f"format {g.get('format')!r} version {g.get('version')!r}, not {GRID_FORMAT} 1"
    if g.get("task") != TASK:
        return f"task {g.get('task')!r}, not {TASK}"
    command_line = get(g, "provenance", "command_line", where=os.path.join(grid, "grid.json"))
    if not isinstance(command_line, list):
        return "no command line in its provenance"
    held = [a for a in command_line if a in ("--set", "--duration")]
    if held:
        return f"made with {held[0]}, which Fig. 8 does not use"
    base = _ran_in(grid, command_line) or os.getcwd()
    asked = [(scheme, c, path) for scheme, (_, files) in pair.items() for c, path in files]
    got = g.get("controllers") or []
    if len(got) != len(asked):
        return f"{len(got)} controllers, the folders have {len(asked)}"
    for k, (c, (scheme, entry, path)) in enumerate(zip(got, asked)):
        file = os.path.join(base, str(c.get("file")))
        if os.path.realpath(file) != os.path.realpath(path):
            return f"controller {k} is {c.get('file')}, not {path}"
        if c.get("scheme") != scheme or c.get("seed") != entry["seed"]:
            return (f"controller {k} ({path}) has scheme {c.get('scheme')} seed "
                    f"{c.get('seed')}, the folder's has {scheme} seed {entry['seed']}")
    axes = [{"name": FIG8_AXIS, "values": list(masses)}]
    if [{k: a.get(k) for k in ("name", "values")} for a in g.get("axes") or []] != axes:
        return f"axes {g.get('axes')!r}, Fig. 8 asks for {axes!r}"
    starts = {"tests": tests, "seed": seed}
    if g.get("starts") != starts:
        return f"starts {g.get('starts')!r}, Fig. 8 asks for {starts!r}"
    cells = g.get("cells") or []
    if len(cells) != len(asked) * len(masses):
        return f"{len(cells)} cells, not {len(asked)} controllers × {len(masses)} masses"
    for i, cell in enumerate(cells):
        k, m = divmod(i, len(masses))
        if cell.get("controller") != k or cell.get("values") != [masses[m]]:
            return f"cell {i} is of controller {cell.get('controller')} at {cell.get('values')}"
        if cell.get("tests") != tests or not all(is_number(cell.get(key)) for key in
                                                 ("successes", "success_rate")):
            return f"cell {i} has no successes and success_rate of {tests} tests"
    made = os.path.getmtime(os.path.join(grid, "grid.json"))
    newer = [path for _, _, path in asked if os.path.getmtime(path) > made]
    return f"older than {newer[0]}" if newer else None


def read_fig8_grid(grid, pair, masses, tests, seed):
    """The grid.json that evaluate_grid wrote into the folder `grid`, checked to be Fig. 8's
    for these folders (`pair`, swingup.read_pair: the controller files in order, their schemes
    and seeds), masses, tests and seed (no --set or --duration) and to be newer than the
    controllers; InputError naming the remedy when it is missing, malformed or stale."""
    path = os.path.join(grid, "grid.json")
    if not os.path.isfile(path):
        raise InputError(f"missing {path} (the grid of Fig. 8): {remedy('fig8')}")
    g = load_object(path)
    why = _grid_mismatch(g, grid, pair, masses, tests, seed)
    if why:
        raise InputError(f"{path} is not the grid of plot_fig8.py's arguments ({why}): "
                         f"{remedy('fig8')}")
    return g


def _fig8_scheme(s, files, cells, masses, command):
    rates = np.array([c["success_rate"] for c in cells]).reshape(len(files), len(masses))
    return {"controllers": len(files), "seeds": swingup.seeds_text(s),
            "controller_seeds": [int(c["seed"]) for c, _ in files],
            "rates": rates.tolist(), "mean": rates.mean(axis=0).tolist(),
            "sd": rates.std(axis=0).tolist(), "diverged": len(s.get("diverged", [])),
            "settings": s.get("settings"), "input_gain": s.get("input_gain"),
            "commands": [command]}


def fig8_results(pair, g, masses, command):
    """(per-scheme statistics, CSV rows, checks) of the grid of read_fig8_grid; `command`: the
    fig8_command that makes it, as recorded with the results."""
    stats, rows, k0 = {}, [], 0
    for scheme, (s, files) in pair.items():
        cells = g["cells"][k0 * len(masses):(k0 + len(files)) * len(masses)]
        stats[scheme] = _fig8_scheme(s, files, cells, masses, command)
        for i, cell in enumerate(cells):
            c, path = files[i // len(masses)]
            rows.append([scheme, int(c["seed"]), os.path.basename(path), masses[i % len(masses)],
                         cell["successes"], cell["tests"], cell["success_rate"]])
        k0 += len(files)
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
