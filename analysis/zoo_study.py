#!/usr/bin/python3
"""Robust against standard on the plants nobody tuned (issue 32): examples/zoo/.

    /usr/bin/python3 analysis/zoo_study.py --out DIR [--plants dc_motor,furuta,...]
        [--controllers 10] [--trials 1000] [--seed 1] [--threads 2] [--no-maps] [--table-only]
        [--robust-arg=ARG ...]

For every zoo plant P (`build/bin/zoo P ...`, examples/zoo/main.cc), from the repository root:
  learn      zoo P learn --scheme vg-robust|vg-standard --controllers N --trials T --seed S
             -> DIR/P/<scheme>/ (the library's defaults; the robust scheme's γ and w_max by the
             rules of include/rrl/problem/linear_game.h, as the recipe has them); every
             --robust-arg (in order) is appended to the robust scheme's command, never to the
             standard one's: another disturbance model, e.g. --robust-arg=--w-max
             --robust-arg=100 --robust-arg=--gamma --robust-arg=1 (the flags the study sets
             itself, OWNED below, are refused)
  limit      zoo P max-param|min-param --controller C --param X [--upper U] for every
             controller and each of the plant's limits (PLANTS of rrl_analysis/zoo.py: its
             named parameter, then the friction at the joint the disturbance pushes), from the
             nominal value, greedily from the task's test start -> DIR/P/<scheme>/limit-X-K.json
  map        zoo P map --group robust=... --group standard=... --x ... --y ...
             --max-evaluations 20 --global-evaluations 8 -> DIR/P/map/ (the boundary searches
             on a budget), then plot_maps.py -> DIR/P/map.png
Then it writes DIR/zoo_table.md (and prints it) and DIR/zoo_study.json: per plant and scheme
the greedy successes from the test start (learn's, learn/success.h), the learning t_up of the
last 100 trials, and each limit's mean ± standard deviation over the controllers that pass at
the nominal plant (the others counted); zoo_study.json records under the robust scheme
the extra flags its folder was learned with ("robust_args", read from its summary.json), and the
table names them in a line below it. A folder whose summary.json is a complete run of the same
size, seed and extra flags (its recorded command line) is kept (delete it to learn again).
--table-only makes the table from the files. The programs are those of build/bin/, or of the
folder $RRL_BIN names (as for reproduce.py).
Exit status: 0 success, 2 bad input, 1 a command failed.
"""

import argparse
import math
import os
import statistics
import sys

from rrl_analysis import REPO
from rrl_analysis.files import InputError, load_object, write_json, write_text
from rrl_analysis.registry import bin_folder
from rrl_analysis.report import md_table
from rrl_analysis.runner import Failure, Log, run_batch, run_command, shown
from rrl_analysis.zoo import COLUMNS, PLANTS, ROBUST, SCHEMES, flags_note, table_rows

PROGRAM = "zoo_study.py"
# The flags of `zoo P learn` that the study sets itself (how many values each takes): refused
# in --robust-arg, and left out when reading the extra flags off a recorded command line.
OWNED = {"--scheme": 1, "--controllers": 1, "--trials": 1, "--seed": 1, "--threads": 1,
         "--out": 1, "--replace": 0, "--resume": 0, "--quiet": 0}


def zoo():
    return shown(os.path.join(bin_folder(), "zoo"))


def load(path):
    """The JSON object of `path` (relative to the repository root), by files.load_object."""
    return load_object(os.path.join(REPO, path))


def owned_flag(arg):
    """The study-owned flag that `arg` is (also as --flag=value), else None."""
    name = arg.split("=", 1)[0]
    return name if name in OWNED else None


def recorded_extra(summary):
    """The arguments of the learn command that wrote `summary` beyond those the study sets,
    from its provenance's command line, in order; None when it records no learn command."""
    provenance = summary.get("provenance")
    line = provenance.get("command_line") if isinstance(provenance, dict) else None
    if not isinstance(line, list) or "learn" not in line:
        return None
    extra, skip = [], 0
    for arg in line[line.index("learn") + 1:]:
        if skip:
            skip -= 1
        elif owned_flag(arg):
            skip = 0 if "=" in arg else OWNED[owned_flag(arg)]
        else:
            extra.append(arg)
    return extra


def scheme_args(scheme, args):
    """The extra learn arguments of `scheme`: --robust-arg's for the robust one, else none."""
    return list(args.robust_arg) if scheme == ROBUST else []


def learned(folder, args, extra):
    """Whether `folder` holds a complete run of this size learned with the extra arguments
    `extra` (another list, or none recorded: learn again)."""
    try:
        s = load(os.path.join(folder, "summary.json"))
    except InputError:
        return False
    return (s.get("controllers") == args.controllers and s.get("trials") == args.trials
            and s.get("seed") == args.seed and not s.get("interrupted")
            and len(s.get("per_controller", [])) + len(s.get("diverged", [])) == args.controllers
            and recorded_extra(s) == extra)


def learn_command(plant, scheme, folder, args):
    return ([zoo(), plant, "learn", "--scheme", scheme, "--controllers", str(args.controllers),
             "--trials", str(args.trials), "--seed", str(args.seed), "--threads",
             str(args.threads), "--quiet", "--out", folder, "--replace"]
            + scheme_args(scheme, args))


def learn(log, plant, scheme, folder, args):
    if learned(folder, args, scheme_args(scheme, args)):
        log(f"  kept {shown(folder)} (a complete run of this size and these flags)")
        return
    run_command(learn_command(plant, scheme, folder, args), os.path.join(folder + ".log"), log)


def limit_file(folder, param, index):
    return os.path.join(folder, f"limit-{param}-{index}.json")


def limits(log, plant, folder):
    """max-param / min-param of every controller of `folder`, for each of the plant's limits,
    into limit-PARAM-K.json."""
    s = load(os.path.join(folder, "summary.json"))
    commands, outs = [], []
    for param, direction, upper in PLANTS[plant][0]:
        for c in s["per_controller"]:
            argv = [zoo(), plant, f"{direction}-param", "--controller",
                    os.path.join(folder, f"controller-{c['index']}.json"), "--param", param]
            commands.append(argv + (["--upper", repr(upper)] if upper is not None else []))
            outs.append(limit_file(folder, param, c["index"]))
    run_batch(commands, outs, os.path.join(folder, "limits.log"), log, jobs=2)


def limit_row(folder, summary, param, direction, upper):
    """One limit over the controllers of a learning run: mean ± sd of those that pass at the
    nominal plant, the others counted as failing."""
    values, failing = [], 0
    for c in summary["per_controller"]:
        path = limit_file(folder, param, c["index"])
        v = load(path).get("value") if os.path.exists(os.path.join(REPO, path)) else None
        if isinstance(v, (int, float)) and math.isfinite(v):
            values.append(v)
        else:
            failing += 1
    return {"param": param, "direction": direction, "upper": upper,
            "mean": statistics.mean(values) if values else None,
            "sd": statistics.stdev(values) if len(values) > 1 else None,
            "values": values, "failing_at_nominal": failing}


def plant_map(log, plant, out):
    _, x, y = PLANTS[plant]
    folder = os.path.join(out, plant)
    argv = [zoo(), plant, "map"]
    for name, scheme in (("robust", "vg-robust"), ("standard", "vg-standard")):
        argv += ["--group", f"{name}={os.path.join(folder, scheme)}"]
    argv += ["--x", x, "--y", y, "--max-evaluations", "20", "--global-evaluations", "8",
             "--quiet", "--out", os.path.join(folder, "map"), "--replace"]
    run_command(argv, os.path.join(folder, "map.log"), log)
    run_command(["/usr/bin/python3", os.path.join("analysis", "plot_maps.py"),
                 os.path.join(folder, "map")], os.path.join(folder, "plot_map.log"), log)


def scheme_row(plant, folder, scheme):
    """What one learning run and its limits say (the robust scheme's: with its extra flags)."""
    s = load(os.path.join(folder, "summary.json"))
    row = {"controllers": len(s["per_controller"]), "diverged": len(s["diverged"]),
           "trials": s.get("trials"), "seed": s.get("seed"),
           "greedy_successes": s["greedy_successes"],
           "mean_t_up_last_100": s["mean_t_up_last_100"],
           "gamma": s.get("gamma"), "w_max": s.get("w_max"),
           "limits": [limit_row(folder, s, *lim) for lim in PLANTS[plant][0]]}
    if scheme == ROBUST:
        row["robust_args"] = recorded_extra(s)
    return row


def table(rows):
    """zoo_table.md: the table (the cells as the report has them) and the robust flags."""
    note = flags_note(rows)
    return (md_table(COLUMNS, table_rows(rows, PROGRAM)) + "\n"
            + ("\n" + "\n".join(note) + "\n" if note else ""))


def parse(argv):
    parser = argparse.ArgumentParser(prog=PROGRAM, description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--plants", default=",".join(PLANTS))
    parser.add_argument("--controllers", type=int, default=10)
    parser.add_argument("--trials", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--no-maps", action="store_true")
    parser.add_argument("--table-only", action="store_true")
    parser.add_argument("--robust-arg", action="append", default=[], metavar="ARG",
                        help="one more argument of the robust scheme's `zoo P learn` "
                             "(repeatable, in order; write --robust-arg=--w-max: a value "
                             f"that starts with - needs the =); not {', '.join(OWNED)}")
    return parser.parse_args(argv)


def argument_error(args, plants):
    """The one-line error of bad arguments; None when they are good."""
    unknown = [p for p in plants if p not in PLANTS]
    if unknown or args.controllers < 2 or args.trials < 1:
        return (f"unknown plant {unknown} (known: {', '.join(PLANTS)}) or --controllers < 2 "
                "or --trials < 1")
    owned = [a for a in args.robust_arg if owned_flag(a)]
    if owned:
        return (f"--robust-arg {owned[0]}: the study sets {owned_flag(owned[0])} itself "
                f"(it owns {', '.join(OWNED)})")
    program = os.path.join(REPO, zoo())
    if not args.table_only and not os.access(program, os.X_OK):
        return (f"{zoo()} is missing: build it first (cmake --build build --target zoo; "
                "reproduce.sh builds only the paper's programs)")
    return None


def run_plant(log, plant, args):
    """Learn, search the limits and map one plant (unless --table-only); its table rows."""
    for scheme in SCHEMES:
        folder = os.path.join(args.out, plant, scheme)
        if not args.table_only:
            learn(log, plant, scheme, folder, args)
            limits(log, plant, folder)
    if not args.table_only and not args.no_maps:
        plant_map(log, plant, args.out)
    return {s: scheme_row(plant, os.path.join(args.out, plant, s), s) for s in SCHEMES}


def main(argv=None):
    args = parse(argv)
    plants = args.plants.split(",")
    error = argument_error(args, plants)
    if error:
        print(f"{PROGRAM}: error: {error}", file=sys.stderr)
        return 2
    os.makedirs(os.path.join(REPO, args.out), exist_ok=True)
    log = Log(os.path.join(REPO, args.out, "zoo_study.log")) if not args.table_only else print
    try:
        rows = {plant: run_plant(log, plant, args) for plant in plants}
    except Failure as e:
        print(f"{PROGRAM}: error: {e}", file=sys.stderr)
        return 1
    except (InputError, OSError, ValueError, KeyError) as e:
        print(f"{PROGRAM}: error: a run's files are missing or unreadable ({e}); run the study "
              f"without --table-only first", file=sys.stderr)
        return 2
    text = table(rows)
    write_text(os.path.join(REPO, args.out, "zoo_table.md"), text)
    write_json(os.path.join(REPO, args.out, "zoo_study.json"), rows)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
