#!/usr/bin/python3
"""Reproduce the experiments of Morimoto & Doya (2005), "Robust Reinforcement Learning".

    /usr/bin/python3 analysis/reproduce.py --out results [--quick] [--only NAME[,NAME...]]
        [--with NAME[,NAME...]] [--list]

Run from anywhere after the build (programs in build/bin/, or in the folder $RRL_BIN names).
For every experiment of EXPERIMENTS it runs the experiment's steps (the learning programs, the
evaluations the figures read: evaluate runs, Fig. 8's one evaluate_grid command; the plot
scripts) and finally writes OUT/report.md comparing the paper's numbers with ours. Progress
("[k/N]", elapsed time) goes to the terminal and to OUT/run.log. The first failing command
stops the run with a one-line error naming the command and its exit code (exit status 1).
Every file is written atomically.

The experiments are the modules of rrl_analysis/ (fig3, pendulum, table1, gamma_search,
cartpole, maps; opt-in: zoo), each holding its Experiment: adding one is writing such a module
and appending its EXPERIMENT below (analysis/README.md, "Adding an experiment"). maps reuses the
controllers of pendulum and cartpole: run alone (--only maps), it needs them in the same --out
folder and refuses to start without them. The opt-in experiments (OPT_IN) run only when named,
by --with (added to the selection) or --only; the default run is EXPERIMENTS.
"""

import argparse
import datetime
import os
import shlex
import sys
import time

from rrl_analysis import REPO, cartpole, fig3, gamma_search, maps, pendulum, table1, zoo
from rrl_analysis.files import InputError, write_text
from rrl_analysis.registry import Context
from rrl_analysis.report import md_table
from rrl_analysis.runner import (Failure, Log, command_text, format_seconds, git_revision,
                                 log_names, run_batch, run_command, shown, time_left)

# In this order: an experiment comes after those it `needs` (maps: pendulum and cartpole).
EXPERIMENTS = [fig3.EXPERIMENT, pendulum.EXPERIMENT, table1.EXPERIMENT, gamma_search.EXPERIMENT,
               cartpole.EXPERIMENT, maps.EXPERIMENT]
# Not run by default (beyond the paper and long): only when named by --with or --only; after
# EXPERIMENTS in a run.
OPT_IN = [zoo.EXPERIMENT]
ALL = EXPERIMENTS + OPT_IN


def check_needs(selected, ctx):
    """Before anything runs: an experiment that reads the results of experiments not run now
    (`needs`, e.g. --only maps) checks that they are in the results folder (InputError)."""
    names = {e.name for e in selected}
    for exp in selected:
        absent = [n for n in exp.needs if n not in names]
        if absent and exp.check:
            exp.check(ctx, absent)


def run_step(step, exp_dir, log):
    for folder in step.folders:
        os.makedirs(os.path.join(REPO, folder), exist_ok=True)
    if step.parallel:
        run_batch(step.commands, step.stdout or [None] * len(step.commands),
                  os.path.join(exp_dir, step.log + ".log"), log)
        return
    for argv, name in zip(step.commands, log_names(step.commands, step.script)):
        run_command(argv, os.path.join(exp_dir, name), log)


def run_all(selected, ctx, log):
    """Run the experiments; their run times in s."""
    durations = {}
    slot = 1 if ctx.quick else 0
    for k, exp in enumerate(selected, start=1):
        t0 = time.monotonic()
        left = time_left(sum(e.expected[slot] for e in selected[:k - 1]),
                         sum(e.expected[slot] for e in selected[k - 1:]), sum(durations.values()))
        log(f"[{k}/{len(selected)}] {exp.name}: {exp.title} (whole run: ~{format_seconds(left)} "
            "left)")
        exp_dir = os.path.join(ctx.out, exp.name)
        os.makedirs(exp_dir, exist_ok=True)  # a --result file's folder must exist
        for make in exp.steps:  # each step made when reached: it may read an earlier one's files
            run_step(make(ctx, exp_dir), exp_dir, log)
        durations[exp.name] = time.monotonic() - t0
        log(f"[{k}/{len(selected)}] {exp.name} done in {format_seconds(durations[exp.name])}")
    return durations


def section(exp, ctx, duration):
    """The report's section of one experiment."""
    exp_dir = os.path.join(ctx.out, exp.name)
    lines = [f"## {exp.title}", ""]
    for image in exp.images:
        if not os.path.isfile(os.path.join(exp_dir, image)):
            continue  # a figure this run did not make (the zoo's maps: none in its quick size)
        rel_path = os.path.relpath(os.path.join(exp_dir, image), ctx.out)
        lines += [f"![{exp.name}: {image}]({rel_path.replace(os.sep, '/')})", ""]
    lines += [md_table(exp.columns, exp.rows(ctx, exp_dir)), ""]
    if exp.notes:
        lines += exp.notes(ctx, exp_dir) + [""]
    lines += [f"Run time {format_seconds(duration)}. Regenerate this experiment alone (from the "
              "repository root):", "", "```sh"]
    for make in exp.steps:
        lines += make(ctx, exp_dir).lines()
    return lines + ["```", ""]


def write_report(ctx, selected, durations, invocation, started):
    lines = ["# Reproduction of Morimoto & Doya (2005), “Robust Reinforcement Learning”", "",
             f"- generated: {started.strftime('%Y-%m-%d %H:%M:%S %Z')}",
             f"- commit: {git_revision()}",
             f"- mode: {'quick (smoke version, fewer trials)' if ctx.quick else 'full'}",
             f"- regenerate everything: `cd {REPO} && {invocation}`", ""]
    for exp in selected:
        lines += section(exp, ctx, durations[exp.name])
    write_text(os.path.join(ctx.out, "report.md"), "\n".join(lines))


def names(texts):
    """The experiment names of comma-separated lists (None: none)."""
    return [n.strip() for t in texts or [] for n in t.split(",") if n.strip()]


def parse(argv):
    opt_in = ", ".join(f"{e.name} ({e.title})" for e in OPT_IN)
    parser = argparse.ArgumentParser(
        description="Reproduce the experiments of Morimoto & Doya (2005) and write a report.",
        epilog=f"Opt-in experiments, not run by default (add them with --with NAME): {opt_in}.")
    parser.add_argument("--out", metavar="DIR",
                        help="results folder (required; created; one subfolder per experiment)")
    parser.add_argument("--quick", action="store_true",
                        help="smoke version: fewer trials, minutes instead of hours")
    parser.add_argument("--only", metavar="NAMES",
                        help="comma-separated experiment names (see --list); default all but "
                             "the opt-in ones")
    parser.add_argument("--with", dest="with_", metavar="NAMES", action="append",
                        help="add these experiments to the selection (repeatable or "
                             "comma-separated), e.g. the opt-in ones: "
                             + ", ".join(e.name for e in OPT_IN))
    parser.add_argument("--list", action="store_true", help="list the experiments and exit")
    args = parser.parse_args(argv)
    if not args.list and not args.out:
        parser.error("the following arguments are required: --out")
    return args


def select(only, added=()):
    """The experiments named in --only (without it: EXPERIMENTS, not the opt-in ones) and those
    `added` (--with), in the order of ALL; None after an error message."""
    chosen = set(names([only]) if only else [e.name for e in EXPERIMENTS]) | set(names(added))
    unknown = sorted(chosen - {e.name for e in ALL})
    if unknown:
        print(f"reproduce.py: error: unknown experiment(s) {', '.join(unknown)} "
              f"(known: {', '.join(e.name for e in EXPERIMENTS)}; opt-in: "
              f"{', '.join(e.name for e in OPT_IN)})", file=sys.stderr)
        return None
    return [e for e in ALL if e.name in chosen]


def invocation(args, ctx):
    """The command line that regenerates everything (RRL_BIN included when set)."""
    env = f"RRL_BIN={shlex.quote(os.environ['RRL_BIN'])} " if os.environ.get("RRL_BIN") else ""
    return env + command_text(["/usr/bin/python3", "analysis/reproduce.py", "--out",
                               shown(ctx.out)] + (["--quick"] if args.quick else [])
                              + (["--only", args.only] if args.only else [])
                              + (["--with", ",".join(names(args.with_))]
                                 if names(args.with_) else []))


def main(argv=None):
    args = parse(argv)
    if args.list:
        for exp in ALL:
            print(f"{exp.name}\t{exp.title}" + ("\t(opt-in: --with)" if exp in OPT_IN else ""))
        return 0
    selected = select(args.only, args.with_)
    if selected is None:
        return 2
    ctx = Context(out=os.path.abspath(args.out), quick=args.quick)
    started = datetime.datetime.now().astimezone()
    try:
        os.makedirs(ctx.out, exist_ok=True)
    except OSError as e:
        print(f"reproduce.py: error: cannot create {args.out}: {e}", file=sys.stderr)
        return 1
    log = Log(os.path.join(ctx.out, "run.log"))
    try:
        log(f"reproduce.py: {len(selected)} experiment(s), {'quick' if ctx.quick else 'full'} "
            f"mode, results in {shown(ctx.out)}, programs in {shown(ctx.bin)}, commit "
            f"{git_revision()}, started {started.strftime('%Y-%m-%d %H:%M:%S %Z')}")
        check_needs(selected, ctx)
        durations = run_all(selected, ctx, log)
        write_report(ctx, selected, durations, invocation(args, ctx), started)
        log(f"report: {shown(os.path.join(ctx.out, 'report.md'))}; "
            f"all done in {format_seconds(log.elapsed())}")
    except (Failure, InputError) as e:
        message = f"reproduce.py: error: {e}"
        try:
            log(message, stream=sys.stderr)
        except Failure:
            print(message, file=sys.stderr)
        return 1
    except OSError as e:
        print(f"reproduce.py: error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("reproduce.py: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
