"""The evaluate runs that Figs. 7 and 9 read: their command lines, the step that runs them and
the reading of their results (Fig. 8's one evaluate_grid command: cartpole_runs.py).

A run is `evaluate --controller FILE ... > RESULT`: its standard output, one JSON object, goes
to a result file (and, with --trace, its trajectory to a CSV). The experiment modules make the
runs (the same function for reproduce.py's step and for the plot script that reads them), the
registry runs them, the plot scripts only read the files.
"""

import os
from dataclasses import dataclass, field
from typing import Optional

from .files import InputError, load_object
from .registry import Step


@dataclass
class Run:
    argv: list                 # the command line
    result: str                # the file that receives its standard output
    key: tuple                 # what it is, e.g. (pair, condition, scheme)
    controller: dict           # the run's per_controller entry of summary.json
    trace: Optional[str] = None
    params: dict = field(default_factory=dict)  # plant parameters it sets (--set)
    expect: dict = field(default_factory=dict)  # other result fields its command line fixes

    def command(self):
        """The command as recorded with the results."""
        return " ".join(self.argv)


def make_run(evaluate, controller, options, params, result, key, entry, trace=None,
             expect=None):
    """The run `evaluate --controller FILE OPTIONS --set NAME=VALUE... [--trace FILE] > RESULT`."""
    argv = [evaluate, "--controller", controller] + list(options)
    for name, value in params.items():
        argv += ["--set", f"{name}={value!r}"]
    argv += ["--trace", trace] if trace else []
    return Run(argv, result, key, entry, trace, dict(params), dict(expect or {}))


def folders(runs):
    """The folders the runs write into (to be made first)."""
    return sorted({os.path.dirname(p) for r in runs for p in (r.result, r.trace) if p})


def step(runs, log):
    """The runs as one parallel step (their folders made first), logged to <log>.log."""
    return Step([r.argv for r in runs], stdout=[r.result for r in runs], folders=folders(runs),
                parallel=True, log=log)


def _stale(run, r):
    """Why the result `r` is not that of `run`'s command (None: it is)."""
    for key, value in run.expect.items():
        if r.get(key) != value:
            return f"{key} {r.get(key)!r}, the command asks for {value!r}"
    for name, value in run.params.items():
        if (r.get("parameters") or {}).get(name) != value:
            return f"parameter {name} {(r.get('parameters') or {}).get(name)!r}, not {value!r}"
    controller = run.argv[run.argv.index("--controller") + 1]
    if os.path.getmtime(run.result) < os.path.getmtime(controller):
        return f"older than {controller}"
    return None


def read(run, remedy):
    """The JSON result of `run`, checked to be the result of its command line; InputError naming
    `remedy` (how to make it) when it is missing, malformed or stale."""
    if not os.path.isfile(run.result):
        raise InputError(f"missing result {run.result} of `{run.command()}`: {remedy}")
    r = load_object(run.result)
    if "t_up" not in r:
        raise InputError(f"{run.result}: no t_up (not a result of evaluate)")
    why = _stale(run, r)
    if why:
        raise InputError(f"{run.result} is not the result of `{run.command()}` ({why}): "
                         f"{remedy}")
    return r
