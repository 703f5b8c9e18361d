"""Beyond the paper: robustness maps. The registry entry (three `robustness_search map`
commands over the controllers that the pendulum and cartpole experiments trained, then
plot_maps.py) and the report's rows and notes; the reader and statistics of map.json are in
map_files.py.

A map runs every controller of each group greedily on every (x, y) plant of a grid (from rest
at the task's test angle, or from random starts) and, per controller and y, searches the largest
x from the controller's nominal x up to the grid's top to which it still swings up from the test
angle without a gap (the boundary, the same search as max-param)."""

import os
from dataclasses import dataclass

from . import cartpole, cartpole_runs, pendulum, swingup
from .files import InputError, get, load_object
from .map_files import (AT_LEAST, EPS, parameter_symbol, parameter_value,
                        read, stats)  # noqa: F401 (read, stats: the map's reader, for callers)
from .registry import Experiment, Step, script, scripts
from .report import bullets, seeds_range, then
from .runner import shown

GROUPS = (("robust", "vg-robust"), ("standard", "vg-standard"))  # --group NAME=<its folder>
SOURCES = {"pendulum": (pendulum, "pendulum_swing_up"),
           "cartpole": (cartpole, cartpole_runs.TASK)}   # experiment name: (module, task)

# Plant parameters: (symbol, unit or None, what it is). Units hard-coded from the plants'
# equations (include/rrl/plant/); a parameter not listed is shown by its name.

@dataclass(frozen=True)
class Map:
    name: str      # folder under maps/ (and the PNG's stem, next to it)
    source: str    # the experiment whose vg-robust and vg-standard controllers it maps
    title: str     # for the report
    full: tuple    # the options of the map that set the grid, the starts and the search
    quick: tuple

    def options(self, ctx):
        return list(self.quick if ctx.quick else self.full)


QUICK_SEARCH = ("--max-evaluations", "4", "--global-evaluations", "2")
MAPS = (
    Map("pendulum_m_mu", "pendulum", "pendulum mass m × friction μ, from rest at θ(0) = 5π/6",
        ("--x", "m=0.5:8:25", "--y", "mu=0:0.5:21"),
        ("--x", "m=0.5:4:6", "--y", "mu=0:0.5:5") + QUICK_SEARCH),
    Map("pendulum_m_l", "pendulum", "pendulum mass m × length l, from rest at θ(0) = 5π/6",
        ("--x", "m=0.5:8:25", "--y", "l=0.5:1.5:21"),
        ("--x", "m=0.5:4:6", "--y", "l=0.5:1.5:5") + QUICK_SEARCH),
    Map("cartpole_mp_mc", "cartpole", "cart-pole pole mass m_p × cart mass m_c, from random "
        "starts θ(0) ~ U(-π, π)",
        ("--x", "mp=0.05:0.5:10", "--y", "mc=0.5:2:7", "--tests", "10", "--seed", "1"),
        ("--x", "mp=0.1:0.3:3", "--y", "mc=0.5:1.5:3", "--tests", "2", "--seed", "1")
        + QUICK_SEARCH),
)


def source_folders(ctx, source):
    """{scheme: folder as shown} of the vg-robust and vg-standard runs of an experiment."""
    return {scheme: shown(os.path.join(ctx.out, source, scheme)) for _, scheme in GROUPS}


def check_sources(ctx, sources=None):
    """The controllers the maps reuse (those of the experiments `sources`, default all),
    checked to be there: InputError naming the remedy."""
    for source in sorted({m.source for m in MAPS}) if sources is None else sources:
        d = source_folders(ctx, source)
        try:
            swingup.read_pair(d["vg-robust"], d["vg-standard"], SOURCES[source][1])
        except InputError as e:
            raise InputError(f"the maps experiment maps the controllers of the {source} "
                             f"experiment, which are missing or unusable ({e}): run it first "
                             f"into the same results folder (reproduce.py --out "
                             f"{shown(ctx.out)}{' --quick' if ctx.quick else ''} --only "
                             f"pendulum,cartpole,maps)")


def map_command(ctx, exp_dir, m):
    d = source_folders(ctx, m.source)
    argv = [ctx.program("robustness_search"), "map"]
    for name, scheme in GROUPS:
        argv += ["--group", f"{name}={d[scheme]}"]
    return argv + m.options(ctx) + ["--out", shown(os.path.join(exp_dir, m.name)), "--replace"]


def search(ctx, exp_dir):
    """The three map commands (no --threads: all cores, as the other experiments' programs)."""
    check_sources(ctx)
    return Step([map_command(ctx, exp_dir, m) for m in MAPS])


def plot_command(exp_dir, m):
    return ["plot_maps.py", shown(os.path.join(exp_dir, m.name))]


def plot(ctx, exp_dir):
    return scripts(*[plot_command(exp_dir, m) for m in MAPS])


# --- the report ----------------------------------------------------------------------------


def read_stats(exp_dir, m):
    path = os.path.join(exp_dir, f"{m.name}_stats.json")
    return load_object(path), shown(path)


def pct(x):
    return f"{100 * x:.0f} %"


def _boundary_text(st, where):
    x = get(st, "x", where=where)
    groups = get(st, "groups", where=where)
    at = [g.get("boundary_at_nominal_y") for g in groups]
    if st.get("boundary") is None or None in at:
        return "no boundary searched (--no-boundary)"
    y, y_at = get(st, "y", where=where), at[0]["y"]
    where_y = (f"at the nominal {parameter_value(y, y_at)}"
               if abs(y_at - y["nominal"]) <= EPS * max(1, abs(y_at)) else
               f"at {parameter_value(y, y_at)} (the grid's closest to the training "
               f"{y['nominal']:g})")
    symbol, unit = parameter_symbol(x["name"]), x.get("unit")
    unit = f" {unit}" if unit else ""

    def one(g, b):
        if b["mean"] is None:
            return f"{g['name']}: none swings up at its training {symbol}"
        text = f"{g['name']} {b['mean']:.2f}{unit} ({b['min']:.2f}-{b['max']:.2f}"
        if b["failing_at_nominal"]:
            text += f"; {b['failing_at_nominal']} of {g['controllers']} fail at the nominal"
        if b["at_upper_end"]:
            text += f"; {b['at_upper_end']} at the top {x['hi']:g}, a lower bound"
        return text + ")"

    return (f"boundary {symbol} {where_y}, mean (min-max): "
            + ", ".join(one(g, b) for g, b in zip(groups, at)))


def sentence(st, where):
    """The row's text: who succeeds where, the boundary at the nominal y, the difference."""
    groups = get(st, "groups", where=where)
    first, others = groups[0], groups[1:]
    parts = [f"{first['name']} succeeds (rate ≥ {pct(st.get('at_least', AT_LEAST))}) on "
             f"{pct(first['fraction_points_at_least_50'])} of the map's {first['points']} points"
             + "".join(f", {g['name']} on {pct(g['fraction_points_at_least_50'])}"
                       for g in others),
             "mean success rate " + " vs ".join(f"{pct(g['mean_success_rate'])}" for g in groups)
             + "; at the training plant " + " vs ".join(
                 pct(g["success_rate_at_nominal"]) for g in groups),
             _boundary_text(st, where)]
    d = st.get("difference")
    if d:
        parts.append(f"{d['first']} − {d['second']}: ahead on "
                     f"{pct(d['fraction_points_first_ahead'])} of the points, behind on "
                     f"{pct(d['fraction_points_second_ahead'])} (mean {100 * d['mean']:+.0f} "
                     "percentage points)")
    return "; ".join(parts)


def controllers_text(ctx, m, st):
    d = source_folders(ctx, m.source)
    out = []
    for (name, scheme), g in zip(GROUPS, st["groups"]):
        seeds = g.get("seeds")
        out.append(f"{name}: {g['controllers']} controllers of `{d[scheme]}`"
                   + (f" (seeds {seeds_range([int(s) for s in seeds])})" if seeds else ""))
    return "; ".join(out)


def regenerate(ctx, exp_dir, m):
    """The learners (as they made the folders), the map command and the plot."""
    learners = SOURCES[m.source][0].LEARNERS
    source_dir = os.path.join(ctx.out, m.source)
    parts = [learners.made(ctx, source_dir, scheme) for _, scheme in GROUPS]
    return then(parts + [map_command(ctx, exp_dir, m), script(*plot_command(exp_dir, m))])


def rows(ctx, exp_dir):
    out = []
    for m in MAPS:
        st, where = read_stats(exp_dir, m)
        x, y = get(st, "x", where=where), get(st, "y", where=where)
        grid = (f"{x['label']} {x['lo']:g}-{x['hi']:g} ({x['n']} values) × {y['label']} "
                f"{y['lo']:g}-{y['hi']:g} ({y['n']})")
        out.append([m.title, grid, get(st, "starts_text", where=where), sentence(st, where),
                    controllers_text(ctx, m, st), regenerate(ctx, exp_dir, m)])
    return out


def notes(ctx, exp_dir):
    st = {m.name: read_stats(exp_dir, m)[0] for m in MAPS}
    b = next((s["boundary"] for s in st.values() if s.get("boundary")), None)
    lines = ["What a map shows: every controller of a group runs greedily (no noise, no "
             "disturber) on every plant of the grid, the other parameters as trained; a trial "
             f"succeeds when t_up > {next(iter(st.values())).get('success_time') or 5:g} s "
             "and it does not fail (over-rotation, the cart off the track; "
             "docs/DEVIATIONS.md#success). The colour is "
             "the group's success rate (controllers × starts). The boundary (white line: mean "
             "over the controllers that swing up their own training plant at that y; band: "
             "min-max) is, per controller and y, the largest x from the training x up to the "
             "grid's top up to which every x swings up from the task's test angle (pendulum "
             "5π/6, cart-pole π: at rest at the bottom, unlike the map's random starts)"
             + (f", found by NLopt ({b['method']}, xtol {b['xtol']:g}, at most "
                f"{b['max_evaluations']} tests, {b['global_evaluations']} of them global)"
                if b else "")
             + "; a boundary at the grid's top is a lower bound, and successes beyond a "
             "controller's first failure (islands on the map) do not extend it. Right panel: "
             "robust minus "
             "standard. Star: the training plant. The numbers are those of "
             "`maps/<map>_stats.json`.", ""]
    diffs = []
    if ctx.quick:
        diffs.append("This is a quick run: the controllers of the quick pendulum and cartpole "
                     "experiments (2 per scheme, few trials), coarse grids and a small search "
                     "budget; its numbers say nothing about the schemes.")
    for m in MAPS:
        ny = st[m.name]["y"]["n"]
        gaps = [(g["name"], g["boundary_y_without_passing"]) for g in st[m.name]["groups"]
                if g.get("boundary_y_without_passing")]
        if gaps:
            diffs.append(f"{m.name}: no boundary where no controller of a group swings up its "
                         "training x from the test angle: "
                         + ", ".join(f"{name} at {'all' if n == ny else n} of the {ny} "
                                     f"{parameter_symbol(st[m.name]['y']['name'])} values"
                                     for name, n in gaps) + ".")
    return lines + (bullets(diffs) if diffs else [])


EXPERIMENT = Experiment(
    name="maps", steps=[search, plot], rows=rows, notes=notes,
    images=[f"{m.name}.png" for m in MAPS],
    title="Beyond the paper: robustness maps",
    columns=["map", "grid", "starts", "ours", "controllers (seeds)",
             "regenerate (from the repository root)"],
    needs=("pendulum", "cartpole"), check=check_sources,
    # measured (2 cores, /tmp/mapbin at 3ddeff9 + uncommitted changes): the full pendulum maps
    # 21.7 s (m × μ) and 26.5 s (m × l) on 10 + 10 controllers of 1000 trials; the cart-pole
    # map estimated ~100 s (its full grid took 8-11 s on 2 + 2 barely trained controllers);
    # plots ~4 s. --quick: 5.9 s.
    expected=(150.0, 6.0),
)
