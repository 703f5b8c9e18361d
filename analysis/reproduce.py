#!/usr/bin/python3
"""Reproduce the experiments of Morimoto & Doya (2005), "Robust Reinforcement Learning".

    /usr/bin/python3 analysis/reproduce.py --out results [--quick] [--only NAME[,NAME...]] [--list]

Run from anywhere after the build (binaries in build/bin/). For every experiment of EXPERIMENTS
it runs the experiment's command line(s), then its plot script, and finally writes
OUT/report.md comparing the paper's numbers with ours. Progress ("[k/N]", elapsed time) goes to
the terminal and to OUT/run.log. The first failing command stops the run with a one-line error
naming the command and its exit code (exit status 1). Every file this script writes is written
atomically (temporary file in the same folder, then os.replace).

Adding an experiment (Figs. 4-9, Table 1, gamma search) = appending an Experiment to EXPERIMENTS:
  name      folder under OUT and the key for --only
  title     heading in the report
  commands  function(ctx, exp_dir) -> list of argv lists, binaries from build/bin/
  plot      plot script in analysis/, run as `python3 analysis/<plot> EXP_DIR`
  images    PNG files (relative to EXP_DIR) that the plot script writes, shown in the report
  columns   header of the paper-vs-ours table
  rows      function(exp_dir) -> list of rows (one cell per column) of that table
  notes     optional function(exp_dir) -> list of markdown lines shown below the table
"""

import argparse
import datetime
import json
import os
import shlex
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from typing import Callable, List, Optional

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(REPO, "build", "bin")
ANALYSIS = os.path.join(REPO, "analysis")


class Failure(Exception):
    """Stops the run; its message is printed as the one-line error."""


# --------------------------------------------------------------------------------------------
# helpers


def write_atomically(path, text):
    """Write `text` to `path` through a temporary file in the same folder and os.replace."""
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp",
                               dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def shown(path):
    """`path` as shown in commands: relative to the repository root when inside it."""
    path = os.path.abspath(path)
    rel = os.path.relpath(path, REPO)
    return path if rel == ".." or rel.startswith(".." + os.sep) else rel


def command_text(argv):
    return " ".join(shlex.quote(a) for a in argv)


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
            write_atomically(self.path, "\n".join(self.lines) + "\n")
        except OSError as e:
            raise Failure(f"cannot write {self.path}: {e}")


def format_seconds(s):
    if s < 60:
        return f"{s:.1f} s"
    m, s = divmod(int(round(s)), 60)
    return f"{m}m{s:02d}s"


def run_command(argv, log_path, log):
    """Run one command from the repository root; its output goes to log_path."""
    exe = argv[0]
    if os.sep in exe and not os.path.isfile(os.path.join(REPO, exe)):
        raise Failure(f"command '{command_text(argv)}' cannot run: {exe} not found "
                      "(build first: cmake --build build -j2)")
    log(f"  $ {command_text(argv)}")
    t0 = time.monotonic()
    try:
        proc = subprocess.run(argv, cwd=REPO, capture_output=True, text=True, errors="replace")
    except OSError as e:
        raise Failure(f"command '{command_text(argv)}' cannot run: {e}")
    output = (f"$ {command_text(argv)}\n--- stdout ---\n{proc.stdout}"
              f"--- stderr ---\n{proc.stderr}--- exit code {proc.returncode} ---\n")
    try:
        write_atomically(log_path, output)
        saved = f"output in {shown(log_path)}"
    except OSError as e:
        if proc.returncode == 0:
            raise Failure(f"cannot write {shown(log_path)}: {e}")
        saved = f"output not saved: {e}"
    if proc.returncode != 0:
        how = (f"was killed by signal {-proc.returncode}" if proc.returncode < 0
               else f"failed with exit code {proc.returncode}")
        last = (proc.stderr.strip() or proc.stdout.strip()).splitlines()
        tail = f": {last[-1].strip()}" if last else ""
        raise Failure(f"command '{command_text(argv)}' {how}{tail} ({saved})")
    log(f"    ok in {format_seconds(time.monotonic() - t0)} (output in {shown(log_path)})")


def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise Failure(f"cannot read {shown(path)}: {e}")


def get(obj, *keys, where="summary.json"):
    """obj[k1][k2]...; a missing key is a Failure naming its path."""
    for k in keys:
        try:
            obj = obj[k]
        except (KeyError, IndexError, TypeError):
            raise Failure(f"{where}: missing {'.'.join(map(str, keys))}")
    return obj


def fmt(x, digits=5):
    if x is None:
        return "—"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    if x != 0 and (abs(x) < 1e-3 or abs(x) >= 1e5):
        return f"{x:.2e}"
    return f"{x:.{digits}g}"


def pct(x):
    return "—" if x is None else f"{100 * x:.2f} %"


def rel(learned, exact):
    if learned is None or exact is None or exact == 0:
        return None
    return abs(learned - exact) / abs(exact)


def md_table(columns, rows):
    def cell(c):
        return str(c).replace("|", "\\|").replace("\n", " ")
    out = ["| " + " | ".join(map(cell, columns)) + " |",
           "|" + "|".join("---" for _ in columns) + "|"]
    out += ["| " + " | ".join(cell(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


# --------------------------------------------------------------------------------------------
# the experiments


@dataclass
class Context:
    out: str      # results folder, absolute
    quick: bool


@dataclass
class Experiment:
    name: str
    title: str
    commands: Callable[[Context, str], List[List[str]]]
    plot: str
    images: List[str]
    columns: List[str]
    rows: Callable[[str], List[list]]
    notes: Optional[Callable[[str], List[str]]] = None
    plot_args: List[str] = field(default_factory=list)


# --- Fig. 3: linear H-infinity control learned online (section 4.1) ---------------------------

# Exact linear pendulum of appendix B (B.1) with rrl's plant defaults m = l = 1, g = 9.8,
# mu = 0.01: A = [[0, 1], [g/l, -mu/(m l^2)]], B1 = (0, 1/(m l^2)).
FIG3_EXACT_A = [[0.0, 1.0], [9.8, -0.01]]
FIG3_EXACT_B1 = [0.0, 1.0]

# The paper's learning parameters of section 4.1 (None: not given in the paper).
FIG3_PAPER_SETTINGS = {"eta": 1.0, "eta_u": 0.1, "eta_w": 0.1, "eta_model": None, "tau": 1.0,
                       "kappa": 0.1, "tau_n": 0.02, "sigma_u": 3.0, "sigma_w": 2.0, "dt": 0.01,
                       "critic_offset": False}


def fig3_commands(ctx, exp_dir):
    argv = [shown(os.path.join(BIN, "linear_hinf")), "--out", shown(exp_dir)]
    if ctx.quick:
        argv += ["--trials", "3000"]
    return [argv]


def fig3_rows(exp_dir):
    path = os.path.join(exp_dir, "summary.json")
    s = load_json(path)
    where = shown(path)

    def g(*keys):
        return get(s, *keys, where=where)

    an, adc, vg = g("analytic"), g("adc"), g("value_gradient")
    P_paper_a = "converged close to the analytic solution (Fig. 3A/C; no numbers printed)"
    K_paper = "converged close to (3.25), (3.26) (Fig. 3B; no numbers printed)"
    B_paper = "converged to the exact model (A.2) (Fig. 3D; no numbers printed)"
    rows = []

    def both(name, paper, exact, a, v):
        errs = []
        if a is not None:
            errs.append(f"ADC {pct(rel(a, exact))}")
        if v is not None:
            errs.append(f"VG {pct(rel(v, exact))}")
        rows.append([name, paper, fmt(exact), fmt(a), fmt(v), ", ".join(errs) or "—"])

    for (i, j, name) in ((0, 0, "p11"), (0, 1, "p12"), (1, 1, "p22")):
        both(f"P: {name}", P_paper_a, g("analytic", "P", i, j), get(adc, "P", i, j, where=where),
             get(vg, "P", i, j, where=where))
    for key, what in (("K_u", "actor gain K_u"), ("K_w", "disturber gain K_w")):
        for i, state in enumerate(("θ", "θ̇")):
            both(f"{what}, {state}", K_paper, g("analytic", key, i),
                 get(adc, key, i, where=where), get(vg, key, i, where=where))
    for i, name in enumerate(("b1", "b2")):
        exact = FIG3_EXACT_B1[i]
        v = get(vg, "B1_hat", i, where=where)
        err = abs(v - exact) / max(abs(b) for b in FIG3_EXACT_B1)
        rows.append([f"model B̂1: {name}", B_paper, fmt(exact) + " (B.1)", "—", fmt(v),
                     f"VG {pct(err)} (of ‖B1‖∞)"])
    for i, j in ((0, 0), (0, 1), (1, 0), (1, 1)):
        exact = FIG3_EXACT_A[i][j]
        v = get(vg, "A_hat", i, j, where=where)
        e = f"abs. error {fmt(abs(v - exact), 3)}"
        if abs(exact) >= 0.1:
            e += f" ({pct(rel(v, exact))})"
        rows.append([f"model Â: a{i + 1}{j + 1} (not in Fig. 3)", "not shown",
                     fmt(exact) + " (B.1)", "—", fmt(v), f"VG {e}"])
    errs = g("relative_errors")
    for key in ("P", "K_u", "K_w"):
        rows.append([f"max. rel. error over the entries of {key}", "—", "—",
                     pct(get(errs, "adc", key, where=where)),
                     pct(get(errs, "value_gradient", key, where=where)), "—"])
    gamma = g("gamma")
    rows.append(["γ* (smallest γ with a stabilising solution)",
                 f"not reported; the paper uses γ = {fmt(gamma)}", fmt(g("analytic", "gamma_star")),
                 "—", "—", "—"])
    rows.append(["game Riccati residual", "—", fmt(g("analytic", "residual")), "—", "—", "—"])

    def norm(x):
        return "unstable (no finite norm)" if x is None else fmt(x)

    hn = g("analytic", "hinf_norm_shifted")
    ha, hv = get(adc, "hinf_norm_shifted", where=where), get(vg, "hinf_norm_shifted", where=where)
    rows.append([f"closed-loop H∞ norm, shifted (must be ≤ γ = {fmt(gamma)})", "not reported",
                 norm(hn), norm(ha), norm(hv),
                 ", ".join(f"{n} {pct(rel(x, hn))}" for n, x in (("ADC", ha), ("VG", hv))
                           if x is not None and hn is not None) or "—"])
    rows.append(["value offset c (rrl's addition, V = -x'Px + c)", "none: V = -x'Px (4.2)",
                 "—", fmt(get(adc, "c", where=where)), fmt(get(vg, "c", where=where)), "—"])
    return rows


def fig3_notes(exp_dir):
    s = load_json(os.path.join(exp_dir, "summary.json"))
    trials, seed = s.get("trials"), s.get("seed")
    avg = s.get("averaged_over_last_trials")
    lines = [f"Seed {seed}, {trials} trials per learner. Learned values are averages of the "
             f"iterates over the last {avg} trials (the last-trial values are under `final` in "
             "`summary.json`). ADC = actor-disturber-critic (4.1.1); VG = value-gradient robust "
             "policy (4.1.2), whose gains follow from the learned P and B̂1 by (3.25), (3.26). "
             "Convention: V(x) = -x'Px + c, u = K_u x, w = K_w x.",
             ""]
    settings = s.get("settings") or {}
    rows = []
    for key, paper in FIG3_PAPER_SETTINGS.items():
        if key not in settings:
            continue
        ours = settings[key]
        differs = paper is not None and ours != paper
        rows.append([key, "not given" if paper is None else fmt(paper), fmt(ours),
                     "**differs**" if differs else ""])
    if rows:
        lines += ["Learning settings:", "", md_table(["setting", "paper", "ours", ""], rows), "",
                  "Deviations are deliberate (include/rrl/learn/linear_case.h): with the paper's "
                  "τ_n = 0.02 s the correlated exploration noise biases the critic, and the offset "
                  "c absorbs the discounted cost of the exploration noise; run `linear_hinf "
                  "--tau-n 0.02 --no-offset` for the literal settings."]
    return lines


EXPERIMENTS = [
    Experiment(
        name="fig3",
        title="Fig. 3 — linear inverted pendulum: learned vs analytic H∞ controller (section 4.1)",
        commands=fig3_commands,
        plot="plot_fig3.py",
        images=["fig3.png"],
        columns=["quantity", "paper", "analytic (ours)", "learned ADC", "learned VG",
                 "rel. error"],
        rows=fig3_rows,
        notes=fig3_notes,
    ),
]


# --------------------------------------------------------------------------------------------
# driver


def experiment_commands(exp, ctx):
    exp_dir = os.path.join(ctx.out, exp.name)
    runs = exp.commands(ctx, exp_dir)
    plot = [sys.executable, shown(os.path.join(ANALYSIS, exp.plot)), shown(exp_dir)] + exp.plot_args
    return exp_dir, runs, plot


def write_report(ctx, selected, durations, invocation, started):
    lines = ["# Reproduction of Morimoto & Doya (2005), “Robust Reinforcement Learning”", "",
             f"- generated: {started.strftime('%Y-%m-%d %H:%M:%S %Z')}",
             f"- commit: {git_revision()}",
             f"- mode: {'quick (smoke version, fewer trials)' if ctx.quick else 'full'}",
             f"- regenerate everything: `cd {REPO} && {invocation}`", ""]
    for exp in selected:
        exp_dir, runs, plot = experiment_commands(exp, ctx)
        lines += [f"## {exp.title}", ""]
        for image in exp.images:
            rel_path = os.path.relpath(os.path.join(exp_dir, image), ctx.out)
            lines += [f"![{exp.name}]({rel_path.replace(os.sep, '/')})", ""]
        lines += [md_table(exp.columns, exp.rows(exp_dir)), ""]
        if exp.notes:
            lines += exp.notes(exp_dir) + [""]
        lines += [f"Run time {format_seconds(durations[exp.name])}. Regenerate this experiment "
                  "alone (from the repository root):", "", "```sh"]
        lines += [command_text(argv) for argv in runs + [plot]]
        lines += ["```", ""]
    write_atomically(os.path.join(ctx.out, "report.md"), "\n".join(lines))


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Reproduce the experiments of Morimoto & Doya (2005) and write a report.")
    parser.add_argument("--out", metavar="DIR",
                        help="results folder (required; created; one subfolder per experiment)")
    parser.add_argument("--quick", action="store_true",
                        help="smoke version: fewer trials, minutes instead of hours")
    parser.add_argument("--only", metavar="NAMES",
                        help="comma-separated experiment names (see --list); default all")
    parser.add_argument("--list", action="store_true", help="list the experiments and exit")
    args = parser.parse_args(argv)

    if args.list:
        for exp in EXPERIMENTS:
            print(f"{exp.name}\t{exp.title}")
        return 0
    if not args.out:
        parser.error("the following arguments are required: --out")
    selected = EXPERIMENTS
    if args.only:
        names = [n.strip() for n in args.only.split(",") if n.strip()]
        unknown = [n for n in names if n not in {e.name for e in EXPERIMENTS}]
        if unknown:
            print(f"reproduce.py: error: unknown experiment(s) {', '.join(unknown)} "
                  f"(known: {', '.join(e.name for e in EXPERIMENTS)})", file=sys.stderr)
            return 2
        selected = [e for e in EXPERIMENTS if e.name in names]

    ctx = Context(out=os.path.abspath(args.out), quick=args.quick)
    invocation = command_text(["/usr/bin/python3", "analysis/reproduce.py", "--out",
                               shown(ctx.out)] + (["--quick"] if args.quick else [])
                              + (["--only", args.only] if args.only else []))
    started = datetime.datetime.now().astimezone()
    try:
        os.makedirs(ctx.out, exist_ok=True)
    except OSError as e:
        print(f"reproduce.py: error: cannot create {args.out}: {e}", file=sys.stderr)
        return 1
    log = Log(os.path.join(ctx.out, "run.log"))
    try:
        log(f"reproduce.py: {len(selected)} experiment(s), {'quick' if ctx.quick else 'full'} "
            f"mode, results in {shown(ctx.out)}, commit {git_revision()}, "
            f"started {started.strftime('%Y-%m-%d %H:%M:%S %Z')}")
        durations = {}
        for k, exp in enumerate(selected, start=1):
            t0 = time.monotonic()
            log(f"[{k}/{len(selected)}] {exp.name}: {exp.title}")
            exp_dir, runs, plot = experiment_commands(exp, ctx)
            for argv in runs:
                name = os.path.basename(argv[0])
                run_command(argv, os.path.join(exp_dir, f"{name}.log"), log)
            run_command(plot, os.path.join(exp_dir, f"{os.path.splitext(exp.plot)[0]}.log"), log)
            durations[exp.name] = time.monotonic() - t0
            log(f"[{k}/{len(selected)}] {exp.name} done in {format_seconds(durations[exp.name])}")
        write_report(ctx, selected, durations, invocation, started)
        log(f"report: {shown(os.path.join(ctx.out, 'report.md'))}; "
            f"all done in {format_seconds(log.elapsed())}")
    except Failure as e:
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
