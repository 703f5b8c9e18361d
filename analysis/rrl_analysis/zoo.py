"""Beyond the paper: the zoo's plants nobody tuned (issue 32, docs/ZOO.md). The plants that
analysis/zoo_study.py studies and the cells of its table (shared by the study's zoo_table.md and
the report, so that both show the same text), and the opt-in registry entry (reproduce.py
--with zoo) that runs the study into OUT/zoo, its report rows read from zoo_study.json.

The entry's one step is the study as a command: the study decides itself which folders it can
keep, and learns, searches the limits and maps in the order its files need."""

import os

from .files import InputError, finite_number, get, load_object
from .registry import Experiment, scripts
from .report import bullets
from .runner import command_text, shown

# plant: (its limits, map x, map y). A limit is (parameter, direction, the search's upper end
# or None for max-param's default of 10 times the nominal): first the parameter the plant's
# header names (its mass or stiffness), then, where the model has one, the viscous friction at
# the joint the disturbance pushes, a torque of the kind the disturber stands for
# (docs/ZOO.md#what-the-robust-scheme-buys). The map's x is searched upward from the nominal
# value, so its range must reach above it.
PLANTS = {
    "dc_motor": ((("m", "max", None), ("mu", "max", 1.0)), "m=0.5:4:8", "L=0.05:0.5:6"),
    "furuta": ((("m_p", "max", None), ("D_p", "max", None)), "m_p=0.012:0.096:8",
               "L_p=0.08:0.2:6"),
    "compliant_pendulum": ((("k", "min", None), ("mu", "max", 2.0)), "m=0.5:3:6", "k=5:40:5"),
    "ball_beam": ((("M", "max", None),), "M=0.05:0.5:8", "J=0.005:0.05:6"),
}
ROBUST = "vg-robust"   # the scheme that --robust-arg's flags go to
SCHEMES = (ROBUST, "vg-standard")
COLUMNS = ["plant", "parameter", "scheme", "γ", "greedy successes", "learning t_up [s]",
           "limit (mean ± sd)", "failing at nominal"]
# The experiment's quick size: a smoke test of the study's commands, not of the schemes.
QUICK_PLANTS = ("dc_motor", "compliant_pendulum")
QUICK_CONTROLLERS, QUICK_TRIALS = 2, 100
STUDY_FILE = "zoo_study.json"


def fmt(v, digits=3):
    """A number of the table: – for none, ∞ for the standard scheme's γ ("inf")."""
    if v is None:
        return "–"
    if isinstance(v, str):
        return "∞" if v == "inf" else v
    return f"{v:.{digits}g}"


def cells(plant, scheme, r, where):
    """The rows of COLUMNS for one plant and scheme of zoo_study.json: one per limit."""
    if plant not in PLANTS:
        raise InputError(f"{where}: unknown plant {plant!r} (known: {', '.join(PLANTS)})")

    def g(obj, key):
        return get(obj, key, where=where)

    t_up = finite_number(g(r, "mean_t_up_last_100"), f"{plant}.{scheme}.mean_t_up_last_100",
                         where)
    learned = [fmt(g(r, "gamma")), f"{g(r, 'greedy_successes')}/{g(r, 'controllers')}",
               f"{t_up:.2f}"]
    limits = g(r, "limits")
    if not isinstance(limits, list) or not limits:
        raise InputError(f"{where}: {plant}.{scheme}.limits is not a list of limits")
    return [[plant, f"{g(lim, 'direction')} {g(lim, 'param')}", scheme] + learned +
            [f"{fmt(g(lim, 'mean'))} ± {fmt(g(lim, 'sd'), 2)}", str(g(lim, "failing_at_nominal"))]
            for lim in limits]


def in_order(names, order):
    """`names` in the order of `order`, names not in it last (zoo_study.json's keys are sorted:
    the table keeps the order of PLANTS and SCHEMES)."""
    return sorted(names, key=lambda n: order.index(n) if n in order else len(order))


def table_rows(rows, where):
    """The table's rows of {plant: {scheme: row}} (zoo_study.json)."""
    if not isinstance(rows, dict):
        raise InputError(f"{where}: not an object of plants")
    out = []
    for plant in in_order(rows, list(PLANTS)):
        by_scheme = rows[plant]
        if not isinstance(by_scheme, dict):
            raise InputError(f"{where}: {plant} is not an object of schemes")
        for s in in_order(by_scheme, SCHEMES):
            out += cells(plant, s, by_scheme[s], where)
    return out


def flags_text(flags):
    if flags is None:
        return "unknown (not recorded)"
    return f"`{command_text(flags)}`" if flags else "none"


def flags_note(rows):
    """The line naming the extra flags the robust scheme learned with ("robust_args"), per
    plant when the plants differ; no line when no plant has any."""
    flags = {p: (rows[p].get(ROBUST) or {}).get("robust_args")
             for p in in_order(rows, list(PLANTS))}
    if all(f == [] for f in flags.values()):
        return []
    texts = {p: flags_text(f) for p, f in flags.items()}
    head = f"robust flags (appended to `zoo P learn --scheme {ROBUST}`): "
    if len(set(texts.values())) == 1:
        return [head + next(iter(texts.values()))]
    return [head + "; ".join(f"{p} {t}" for p, t in texts.items())]


# --- the registry entry ----------------------------------------------------------------------


def study(ctx, exp_dir):
    """zoo_study.py into the experiment's folder (its defaults: all plants, 10 controllers ×
    1000 trials, the maps); quick: QUICK_PLANTS, QUICK_CONTROLLERS × QUICK_TRIALS, no maps.
    The runner's log of the command, zoo_study.log, replaces the study's own progress log of
    that name when the command ends: the same lines, with the table and stderr."""
    argv = ["zoo_study.py", "--out", shown(exp_dir)]
    if ctx.quick:
        argv += ["--plants", ",".join(QUICK_PLANTS), "--controllers", str(QUICK_CONTROLLERS),
                 "--trials", str(QUICK_TRIALS), "--no-maps"]
    return scripts(argv)


def read_study(exp_dir):
    path = os.path.join(exp_dir, STUDY_FILE)
    return load_object(path), shown(path)


def rows(ctx, exp_dir):
    data, where = read_study(exp_dir)
    return table_rows(data, where)


def notes(ctx, exp_dir):
    data, where = read_study(exp_dir)
    lines = ["What the table shows: per plant of examples/zoo/ (docs/ZOO.md) the controllers of "
             "each scheme learned by `zoo P learn` with the library's defaults (the robust "
             "scheme's γ and w_max by the rules of include/rrl/problem/linear_game.h, unless a "
             "line \"robust flags\" below names flags that set them); greedy successes: the "
             "controllers that swing up greedily from the task's test start (learn's greedy "
             "test); learning t_up: the mean over the last 100 trials; limit: how far a "
             "parameter (a row each: the plant's named one, then, where the model has one, the "
             "friction at the joint the disturbance pushes) can go from its nominal value, up "
             "(max) or down (min), with the "
             "controller still succeeding (`zoo P max-param|min-param`), mean ± sd over the "
             "controllers that succeed at the nominal plant; failing at nominal: those that do "
             f"not. The numbers are those of `{os.path.basename(exp_dir)}/{STUDY_FILE}`.", ""]
    items = flags_note(data)
    if ctx.quick:
        items.append(f"This is a quick run: {QUICK_CONTROLLERS} controllers × {QUICK_TRIALS} "
                     f"trials per scheme, the plants {' and '.join(QUICK_PLANTS)} only, no "
                     "maps; its numbers say nothing about the schemes.")
        left = [p for p in PLANTS if os.path.exists(os.path.join(exp_dir, p, "map.png"))]
        if left:
            items.append(f"The maps shown ({', '.join(left)}) are left from an earlier run "
                         "into this folder: the quick size makes none.")
    items.append("zoo_study.py keeps a scheme's folder that holds a complete run of the same "
                 "size, seed and flags (this run time then leaves out that learning); delete "
                 "the folder to learn again.")
    return lines + bullets(items)


EXPERIMENT = Experiment(
    name="zoo", steps=[study], rows=rows, notes=notes,
    images=[f"{p}/map.png" for p in PLANTS],  # those that exist: none in the quick size
    title="Beyond the paper: plants nobody tuned",
    columns=COLUMNS,
    # Full: the study took about 20 min on 2 cores (docs/ZOO.md; its maps of the DC motor and
    # the compliant pendulum 18 s and 35 s more, the other two maps not measured). Quick: 24.2 s measured (2 cores, shared with
    # other work; b0a15b1 + uncommitted changes).
    expected=(1200.0, 25.0),
)
