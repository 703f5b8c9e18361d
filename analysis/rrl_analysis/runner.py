"""Running the experiments' commands: logs, progress lines, parallel batches, time estimates.

Every command runs from the repository root. Its output goes to a log file (a batch of
commands run at once: one log for the batch); the programs' progress lines are passed on to the
terminal and run.log. A failing command raises Failure with a one-line message naming the
command and its exit code.
"""

import os
import re
import shlex
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

from . import REPO
from .files import write_text

# A progress line of the learning programs (experiments/swing_up_main.h, Progress: trials) and
# of robustness_search map (include/rrl/cli/map_program.h: units).
PROGRESS_LINE = re.compile(r"^\S.*: \d+/\d+ (trials|units), \d+ s elapsed, ~\d+ s left$")
PROGRESS_INTERVAL = 10.0  # s between progress lines shown


class Failure(Exception):
    """Stops the run; its message is printed as the one-line error."""


def shown(path):
    """`path` as shown in commands: relative to the repository root when inside it."""
    path = os.path.abspath(path)
    rel = os.path.relpath(path, REPO)
    return path if rel == ".." or rel.startswith(".." + os.sep) else rel


def command_text(argv, stdout=None):
    """The command as a shell line; `stdout`: the file its standard output goes to (> FILE)."""
    text = " ".join(shlex.quote(a) for a in argv)
    return text + f" > {shlex.quote(stdout)}" if stdout else text


def format_seconds(s):
    if s < 60:
        return f"{s:.1f} s"
    m, s = divmod(int(round(s)), 60)
    return f"{m}m{s:02d}s"


def time_left(expected_done, expected_left, spent):
    """The measured run times of the experiments left, scaled by how fast this machine ran the
    finished ones (expected_done s measured, `spent` s here)."""
    return (spent / expected_done if expected_done else 1.0) * expected_left


def git_revision():
    """Short commit of the repository, '+ uncommitted changes' when the work tree differs."""
    try:
        rev = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"],
                             capture_output=True, text=True, timeout=20)
        if rev.returncode != 0 or not rev.stdout.strip():
            return "unknown (not a git checkout)"
        text = rev.stdout.strip()
        # --no-optional-locks: read only, never refreshes or writes the index.
        status = subprocess.run(["git", "--no-optional-locks", "-C", REPO, "status",
                                 "--porcelain", "--untracked-files=no"],
                                capture_output=True, text=True, timeout=20)
        if status.returncode == 0 and status.stdout.strip():
            text += " (+ uncommitted changes)"
        return text
    except (OSError, subprocess.SubprocessError):
        return "unknown (git not available)"


class Log:
    """Prints progress lines and keeps OUT/run.log (rewritten atomically on every line)."""

    def __init__(self, path):
        self.path = path
        self.lines = []
        self.start = time.monotonic()

    def elapsed(self):
        return time.monotonic() - self.start

    def __call__(self, message, stream=sys.stdout):
        line = f"[{format_seconds(self.elapsed()):>8}] {message}"
        print(line, file=stream, flush=True)
        self.lines.append(line)
        try:
            write_text(self.path, "\n".join(self.lines) + "\n")
        except OSError as e:
            raise Failure(f"cannot write {self.path}: {e}")


def _check_runnable(argv, cwd=REPO):
    exe = argv[0]
    if os.sep in exe and not os.path.isfile(os.path.join(cwd, exe)):
        raise Failure(f"command '{command_text(argv)}' cannot run: {exe} not found "
                      "(build first: cmake --build build -j2, or set RRL_BIN)")


def _output_text(argv, stdout, stderr, code, redirect=None):
    return (f"$ {command_text(argv, redirect)}\n--- stdout ---\n{stdout}"
            f"--- stderr ---\n{stderr}--- exit code {code} ---\n")


def _failure(argv, code, stdout, stderr, saved):
    how = (f"was killed by signal {-code}" if code < 0 else f"failed with exit code {code}")
    last = (stderr.strip() or stdout.strip()).splitlines()
    tail = f": {last[-1].strip()}" if last else ""
    return Failure(f"command '{command_text(argv)}' {how}{tail} ({saved})")


def _save_log(log_path, text, ok):
    """Write a command's log; '(output in ...)' or, after a failure, why it is not saved."""
    try:
        write_text(log_path, text)
        return f"output in {shown(log_path)}"
    except OSError as e:
        if ok:
            raise Failure(f"cannot write {shown(log_path)}: {e}")
        return f"output not saved: {e}"


def _stream(proc, log, t0):
    """Read the program's stderr, passing on its progress lines (at most one every
    PROGRESS_INTERVAL s), while a thread reads stdout so that neither pipe can fill up and
    block the program. Returns (stdout, stderr)."""
    stdout_parts = []
    reader = threading.Thread(target=lambda: stdout_parts.append(proc.stdout.read()))
    reader.start()
    stderr_lines, shown_at = [], t0
    try:
        for line in proc.stderr:
            stderr_lines.append(line)
            if PROGRESS_LINE.match(line) and time.monotonic() - shown_at >= PROGRESS_INTERVAL:
                shown_at = time.monotonic()
                log(f"    {line.strip()}")
        proc.wait()
    except BaseException:
        proc.kill()
        proc.wait()
        raise
    finally:
        reader.join()
    return "".join(stdout_parts), "".join(stderr_lines)


def run_command(argv, log_path, log, cwd=REPO):
    """Run one command from `cwd` (default: the repository root); its output goes to
    log_path."""
    _check_runnable(argv, cwd)
    log(f"  $ {command_text(argv)}")
    t0 = time.monotonic()
    try:
        proc = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, errors="replace")
    except OSError as e:
        raise Failure(f"command '{command_text(argv)}' cannot run: {e}")
    out, err = _stream(proc, log, t0)
    saved = _save_log(log_path, _output_text(argv, out, err, proc.returncode),
                      proc.returncode == 0)
    if proc.returncode != 0:
        raise _failure(argv, proc.returncode, out, err, saved)
    log(f"    ok in {format_seconds(time.monotonic() - t0)} (output in {shown(log_path)})")


def _run_quietly(argv, stdout_path, cwd):
    """Run one command of a batch; its standard output goes to stdout_path when given.
    Returns (argv, exit code, stdout, stderr)."""
    try:
        proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, errors="replace")
    except OSError as e:
        return argv, 127, "", f"cannot run: {e}\n"
    if proc.returncode == 0 and stdout_path:
        write_text(os.path.join(cwd, stdout_path), proc.stdout)
    return argv, proc.returncode, proc.stdout, proc.stderr


def run_batch(commands, stdouts, log_path, log, jobs=None, cwd=REPO):
    """Run independent commands at once from `cwd`, `jobs` at a time (default: one per core);
    the standard output of commands[i] goes to the file stdouts[i] (None: only to the log). One
    log for all, in command order; the first failing command (in that order) raises Failure."""
    for argv in commands[:1]:
        _check_runnable(argv, cwd)
    jobs = jobs or os.cpu_count() or 1
    program = os.path.basename(commands[0][0]) if commands else "nothing"
    log(f"  $ {len(commands)} × {program}, {min(jobs, len(commands))} at once "
        f"(the commands: {shown(log_path)})")
    t0 = time.monotonic()
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(_run_quietly, commands, stdouts, [cwd] * len(commands)))
    ok = all(code == 0 for _, code, _, _ in results)
    saved = _save_log(log_path, "".join(_output_text(a, out, err, code, to) for (a, code, out, err),
                                        to in zip(results, stdouts)), ok)
    for argv, code, out, err in results:
        if code != 0:
            raise _failure(argv, code, out, err, saved)
    log(f"    ok in {format_seconds(time.monotonic() - t0)} (output in {shown(log_path)})")


def log_names(argvs, script=False):
    """Log file name per command: <program>.log, made unique by the --out value or an index."""
    def base(argv):
        return os.path.splitext(os.path.basename(argv[1 if script else 0]))[0]

    def value(argv, flag):
        return argv[argv.index(flag) + 1] if flag in argv[:-1] else None

    names = [base(a) for a in argvs]
    out = []
    for i, (argv, name) in enumerate(zip(argvs, names)):
        if names.count(name) > 1:
            same = [a for a, n in zip(argvs, names) if n == name]
            tag = str(i)
            # the first of --out (basename), --scheme that tells the runs apart
            for flag, show in (("--out", lambda v: os.path.basename(os.path.normpath(v))),
                               ("--scheme", lambda v: v)):
                tags = [value(a, flag) for a in same]
                if None not in tags and len({show(t) for t in tags}) == len(tags):
                    tag = show(value(argv, flag))
                    break
            name = f"{name}-{tag}"
        out.append(name + ".log")
    return out
