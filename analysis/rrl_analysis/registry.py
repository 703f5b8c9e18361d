"""What an experiment is for reproduce.py: Context, Step and Experiment.

An experiment is a list of steps, each made when it is reached (a later step may need the
files of an earlier one: the evaluate runs of Fig. 7 need the controllers the learners wrote):
the learning programs, batches of evaluate runs whose results the plots read, and the plot
scripts. Plot scripts only read files and draw; every program run is a command of a step.
"""

import os
import sys
from dataclasses import dataclass, field
from typing import Callable, List, Optional

from . import ANALYSIS, REPO
from .files import get, load_object
from .runner import command_text, shown


def bin_folder():
    """The programs' folder: $RRL_BIN when set (e.g. a build elsewhere), else build/bin/."""
    return os.path.abspath(os.environ.get("RRL_BIN") or os.path.join(REPO, "build", "bin"))


@dataclass
class Context:
    out: str      # results folder, absolute
    quick: bool
    bin: str = field(default_factory=bin_folder)

    def program(self, name):
        """A program of the bin folder as shown in commands."""
        return shown(os.path.join(self.bin, name))


@dataclass
class Step:
    """Commands run in order, or, with `parallel`, at once (independent runs, one log)."""
    commands: List[List[str]]
    stdout: Optional[List[Optional[str]]] = None  # per command: the file its stdout goes to
    folders: List[str] = field(default_factory=list)  # created before the commands
    parallel: bool = False
    log: str = ""          # parallel: the log's name (without .log)
    script: bool = False   # Python scripts of analysis/: logs named after the script

    def lines(self):
        """The step as shell lines (for the report)."""
        out = [command_text(["mkdir", "-p"] + self.folders)] if self.folders else []
        stdout = self.stdout or [None] * len(self.commands)
        return out + [command_text(a, s) for a, s in zip(self.commands, stdout)]


def script(name, *args):
    """A plot script of analysis/ run by this Python."""
    return [sys.executable, shown(os.path.join(ANALYSIS, name))] + list(args)


def scripts(*argvs):
    """A step of plot scripts: each [script name, arg, ...]."""
    return Step([script(*a) for a in argvs], script=True)


@dataclass
class Experiment:
    name: str     # folder under OUT and the key for --only
    title: str    # heading in the report
    # step makers, in order: function(ctx, exp_dir) -> Step
    steps: List[Callable[[Context, str], Step]]
    images: List[str]   # PNG files (relative to the experiment's folder) shown in the report
    columns: List[str]  # header of the paper-vs-ours table
    rows: Callable[[Context, str], List[list]]       # function(ctx, exp_dir) -> table rows
    notes: Optional[Callable[[Context, str], List[str]]] = None  # markdown below the table
    # The experiments whose results it reads (listed before it in EXPERIMENTS), and
    # check(ctx, names): called before anything runs with those of them that are not run now;
    # it raises InputError when their results are not in the results folder.
    needs: tuple = ()
    check: Optional[Callable[[Context, List[str]], None]] = None
    # Run time measured on the 2-core development machine, (full, quick) in seconds: the basis
    # of the estimate of the time left that the run prints.
    expected: tuple = (60.0, 10.0)


@dataclass
class Learners:
    """The swing-up learners of an experiment: `program --scheme S [--trials N]
    [--controllers K] [--seed S] --out EXP_DIR/S --replace`, counts equal to the program's
    `defaults` left out."""
    program: str
    schemes: tuple
    defaults: dict
    quick: dict

    def argv(self, ctx, exp_dir, scheme, counts):
        argv = [ctx.program(self.program), "--scheme", scheme]
        for key, value in counts.items():
            if value != self.defaults[key]:
                argv += [f"--{key}", str(value)]
        return argv + ["--out", shown(os.path.join(exp_dir, scheme)), "--replace"]

    def step(self, ctx, exp_dir):
        counts = self.quick if ctx.quick else self.defaults
        return Step([self.argv(ctx, exp_dir, s, counts) for s in self.schemes])

    def made(self, ctx, exp_dir, scheme):
        """The command that made EXP_DIR/scheme, its counts read from its summary.json."""
        path = os.path.join(exp_dir, scheme, "summary.json")
        summary = load_object(path)
        return self.argv(ctx, exp_dir, scheme, {k: get(summary, k, where=shown(path))
                                                for k in ("trials", "controllers", "seed")})
