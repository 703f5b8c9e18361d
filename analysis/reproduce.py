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
  plot      plot script in analysis/, run as `python3 analysis/<plot> EXP_DIR [plot_args]`
  plots     optional function(ctx, exp_dir) -> list of [script, arg, ...]: several plot scripts of
            analysis/ with their own arguments (replaces plot/plot_args when given)
  images    PNG files (relative to EXP_DIR) that the plot script writes, shown in the report
  columns   header of the paper-vs-ours table
  rows      function(exp_dir) -> list of rows (one cell per column) of that table
  notes     optional function(exp_dir) -> list of markdown lines shown below the table
The output of each command goes to EXP_DIR/<program>.log; a program that runs more than once in
an experiment gets EXP_DIR/<program>-<basename of its --out>.log, or, when the runs share their
--out, -<its --scheme>.log (else -<index>).
"""

import argparse
import datetime
import json
import math
import os
import re
import shlex
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from typing import Callable, List, Optional

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(REPO, "build", "bin")
ANALYSIS = os.path.join(REPO, "analysis")


# A learning program's progress line (experiments/swing_up_main.h, Progress).
PROGRESS_LINE = re.compile(r"^\S.*: \d+/\d+ trials, \d+ s elapsed, ~\d+ s left$")
PROGRESS_INTERVAL = 10.0  # s between progress lines shown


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
        proc = subprocess.Popen(argv, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, errors="replace")
    except OSError as e:
        raise Failure(f"command '{command_text(argv)}' cannot run: {e}")
    # stdout is read by a thread so that neither pipe can fill up and block the program; the
    # programs' progress lines on stderr ("NAME: done/total trials, E s elapsed, ~L s left") are
    # passed on to the terminal and run.log, at most one every PROGRESS_INTERVAL seconds.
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
    proc.stdout_text, proc.stderr_text = "".join(stdout_parts), "".join(stderr_lines)
    output = (f"$ {command_text(argv)}\n--- stdout ---\n{proc.stdout_text}"
              f"--- stderr ---\n{proc.stderr_text}--- exit code {proc.returncode} ---\n")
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
        last = (proc.stderr_text.strip() or proc.stdout_text.strip()).splitlines()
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
    plots: Optional[Callable[[Context, str], List[List[str]]]] = None
    # Run time measured on the 2-core development machine, (full, quick) in seconds: the basis
    # of the estimate of the time left that the run prints.
    expected: tuple = (60.0, 10.0)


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
    argv = [shown(os.path.join(BIN, "linear_hinf")), "--out", shown(exp_dir), "--replace"]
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


# --- Figs. 4-7: nonlinear pendulum swing-up (section 4.2) ------------------------------------

PENDULUM_SCHEMES = ("adc", "ac", "vg-robust", "vg-standard")
PENDULUM_NAMES = {"adc": "actor-disturber-critic", "ac": "actor-critic",
                  "vg-robust": "value-gradient robust", "vg-standard": "value-gradient standard"}
PENDULUM_PAPER_GAMMA = {"adc": "0.45", "ac": "∞", "vg-robust": "0.25", "vg-standard": "∞"}
# pendulum_swingup's defaults; flags equal to them are left out of the command lines.
PENDULUM_DEFAULTS = {"trials": 1000, "controllers": 10, "seed": 1}
PENDULUM_QUICK = {"trials": 200, "controllers": 2, "seed": 1}

# The paper's learning parameters of 4.2.1 (None: not given in the paper).
PENDULUM_PAPER_SETTINGS = {
    "eta": 10.0, "eta_u": 5.0, "eta_w": 5.0, "eta_model": None, "tau": 1.5, "kappa": 0.1,
    "tau_n": 0.2, "sigma_u": 2.0, "sigma_w": 1.5, "v0": -2.0, "v1": 0.0, "dt": None,
    "modulate_noise": True, "noise": "inside_output", "actor_output": "greedy_inverse",
    "charge_noise": True}
PENDULUM_SETTING_NOTES = {
    "noise": "paper: u = s_u(z + n) (3.11, D.5); ours: u = s_u(z) + n (learner.h, NoisePlacement)",
    "sigma_w": "robust schemes: the noise's credit γ² σ_w² stops learning at γ = 1 with 1.5 "
               "(PendulumSwingUp::default_settings, docs/PENDULUM.md)",
    "charge_noise": "value gradient: the critic is charged for the greedy actions, not their "
                    "noise (the same docs)",
    "tau_n": "printed as τ_u = 0.2 in 4.2.1 (NOTES.md)",
    "dt": "not printed; Δt = 0.01 s as in Doya (2000)",
    "eta_model": "not printed",
}


def pendulum_run_argv(scheme, exp_dir, trials, controllers, seed):
    argv = [shown(os.path.join(BIN, "pendulum_swingup")), "--scheme", scheme]
    for key, value in (("trials", trials), ("controllers", controllers), ("seed", seed)):
        if value != PENDULUM_DEFAULTS[key]:
            argv += [f"--{key}", str(value)]
    return argv + ["--out", shown(os.path.join(exp_dir, scheme)), "--replace"]


def pendulum_commands(ctx, exp_dir):
    n = PENDULUM_QUICK if ctx.quick else PENDULUM_DEFAULTS
    return [pendulum_run_argv(s, exp_dir, n["trials"], n["controllers"], n["seed"])
            for s in PENDULUM_SCHEMES]


def pendulum_plots(ctx, exp_dir):
    d = {s: shown(os.path.join(exp_dir, s)) for s in PENDULUM_SCHEMES}

    def png(name):
        return ["--png", shown(os.path.join(exp_dir, name))]

    return [["plot_fig4.py"] + [d[s] for s in PENDULUM_SCHEMES] + png("fig4.png"),
            ["plot_fig5.py", d["vg-robust"], d["vg-standard"]] + png("fig5.png"),
            ["plot_fig6.py", d["adc"]] + png("fig6.png"),
            ["plot_fig7.py", d["vg-robust"], d["vg-standard"], "--evaluate",
             shown(os.path.join(BIN, "evaluate"))] + png("fig7.png")]


def pendulum_summary(exp_dir, scheme):
    path = os.path.join(exp_dir, scheme, "summary.json")
    return load_json(path), shown(path)


def pendulum_regenerate(exp_dir, schemes, plot):
    """The exact commands (as inline code) that regenerate a row: the runs, then the plot."""
    cmds = []
    for scheme in schemes:
        s, where = pendulum_summary(exp_dir, scheme)
        cmds.append(pendulum_run_argv(scheme, exp_dir, get(s, "trials", where=where),
                                      get(s, "controllers", where=where),
                                      get(s, "seed", where=where)))
    for p in pendulum_plots(None, exp_dir):
        if p[0] == plot:
            cmds.append([sys.executable, shown(os.path.join(ANALYSIS, p[0]))] + p[1:])
    return "; then ".join(f"`{command_text(c)}`" for c in cmds)


def pendulum_seeds(exp_dir, scheme, only_first=False):
    s, where = pendulum_summary(exp_dir, scheme)
    seeds = [get(c, "seed", where=where) for c in get(s, "per_controller", where=where)]
    if only_first:
        return f"{scheme}: controller 0 (seed {seeds[0]})"
    text = (f"seeds {seeds[0]}-{seeds[-1]}" if seeds == list(range(seeds[0], seeds[0] + len(seeds)))
            else "seeds " + ", ".join(map(str, seeds)))
    return f"{scheme}: {len(seeds)} controllers ({text}), {get(s, 'trials', where=where)} trials"


def setting_text(x):
    return fmt(x) if isinstance(x, (int, float)) else str(x)


def trial_text(t, trials):
    return f"never within {trials} trials" if t is None else f"trial {t}"


def pendulum_rows(exp_dir):
    rows = []
    f4 = load_json(os.path.join(exp_dir, "fig4_stats.json"))
    where4 = shown(os.path.join(exp_dir, "fig4_stats.json"))
    st = {s: get(f4, "schemes", s, where=where4) for s in PENDULUM_SCHEMES}
    window = f4.get("window")
    paper_learns = {"adc": "learns the swing-up (Fig. 4A; no number printed)",
                    "ac": "learns, faster than ADC (Fig. 4B; no number printed)",
                    "vg-robust": "learns (Fig. 4C; no number printed)",
                    "vg-standard": "learns, faster than VG robust (Fig. 4D; no number printed)"}
    for s in PENDULUM_SCHEMES:
        x = st[s]
        per = x["per_controller_last_100"]
        rows.append([
            "4", f"{PENDULUM_NAMES[s]} (γ = {x['gamma']}): mean t_up over the last "
                 f"{x['last_n']} trials; first trial at which the mean curve "
                 f"({window}-trial moving average) exceeds 10 s",
            paper_learns[s],
            f"{x['mean_last_100']:.2f} s (controllers {min(per):.1f}-{max(per):.1f} s); "
            f"{trial_text(x['first_above_smoothed'], x['trials'])} (unsmoothed mean: "
            f"{trial_text(x['first_above_raw'], x['trials'])})",
            pendulum_seeds(exp_dir, s), pendulum_regenerate(exp_dir, [s], "plot_fig4.py")])
    for robust, standard in (("adc", "ac"), ("vg-robust", "vg-standard")):
        a, b = st[robust]["first_above_smoothed"], st[standard]["first_above_smoothed"]
        if a is None and b is None:
            verdict = "undecided: neither mean curve exceeds 10 s"
        elif b is None:
            verdict = "no: only the robust one exceeds 10 s"
        elif a is None or a > b:
            verdict = "yes"
        else:
            verdict = "no"
        rows.append([
            "4", f"robust slower than standard: {robust} vs {standard} (first trial > 10 s)",
            f"yes: {standard} learns faster than {robust}",
            f"{verdict}: {trial_text(a, st[robust]['trials'])} vs "
            f"{trial_text(b, st[standard]['trials'])}",
            f"{pendulum_seeds(exp_dir, robust)}; {pendulum_seeds(exp_dir, standard)}",
            pendulum_regenerate(exp_dir, [robust, standard], "plot_fig4.py")])

    f5 = load_json(os.path.join(exp_dir, "fig5_stats.json"))
    where5 = shown(os.path.join(exp_dir, "fig5_stats.json"))
    r, n = get(f5, "vg-robust", where=where5), get(f5, "vg-standard", where=where5)
    seeds5 = (f"{pendulum_seeds(exp_dir, 'vg-robust', True)}; "
              f"{pendulum_seeds(exp_dir, 'vg-standard', True)} (surface.csv)")
    regen5 = pendulum_regenerate(exp_dir, ["vg-robust", "vg-standard"], "plot_fig5.py")
    rows.append(["5", "V(0, 0) (upright) and V(π, 0) (bottom), robust vs standard",
                 "not printed (Fig. 5 shows the surfaces)",
                 f"robust {r['V_upright']:.3f} and {r['V_bottom']:.3f}; standard "
                 f"{n['V_upright']:.3f} and {n['V_bottom']:.3f}", seeds5, regen5])
    rows.append(["5", "ridge around upright: mean |∂V/∂θ| near (0, 0) "
                 "(|θ| ≤ π/4, |θ̇| ≤ π/2), robust vs standard",
                 "robust has the sharper ridge around (0, 0)",
                 f"robust {r['dVdtheta_upright']:.2f}, standard {n['dVdtheta_upright']:.2f}: "
                 f"{'sharper' if r['dVdtheta_upright'] > n['dVdtheta_upright'] else 'not sharper'}",
                 seeds5, regen5])
    rows.append(["5", "slope around the bottom: mean |∂V/∂θ| near (π, 0) "
                 "(|θ| ≥ 3π/4, |θ̇| ≤ π/2), robust vs standard",
                 "robust has the smoother slope around (π, 0)",
                 f"robust {r['dVdtheta_bottom']:.2f}, standard {n['dVdtheta_bottom']:.2f}: "
                 f"{'smoother' if r['dVdtheta_bottom'] < n['dVdtheta_bottom'] else 'not smoother'}",
                 seeds5, regen5])

    f6 = load_json(os.path.join(exp_dir, "fig6_stats.json"))
    share = f6.get("w_share_upright")
    up, bot, avg = f6["w_abs_upright"], f6["w_abs_bottom"], f6["w_abs_all"]
    ours6 = f"{up:.2f} / {bot:.2f} / {avg:.2f}"
    if bot > 0 and avg > 0:
        ours6 += f" (upright/bottom {up / bot:.1f}, upright/grid {up / avg:.1f})"
    if share is not None:
        ours6 += f"; {100 * share:.0f} % of Σ|w| in {100 * f6['area_share_upright']:.0f} % of the grid"
    ours6 += (f"; max |w| {f6['w_abs_max']:.1f}: "
              + ("largest near upright" if up > bot and up > avg else "not largest near upright"))
    rows.append(["6", "disturber: mean |w| near upright / near the bottom / over the whole grid",
                 "mainly disturbs around (0, 0)", ours6,
                 pendulum_seeds(exp_dir, "adc", True) + " (surface.csv)",
                 pendulum_regenerate(exp_dir, ["adc"], "plot_fig6.py")])

    f7 = load_json(os.path.join(exp_dir, "fig7_pairs.json"))
    where7 = shown(os.path.join(exp_dir, "fig7_pairs.json"))
    c = get(f7, "counts", where=where7)
    p0 = get(f7, "pairs", get(f7, "shown_pair", where=where7), where=where7)
    k0 = f7["shown_pair"]
    pairs = c["pairs"]
    seeds7 = (f"{pairs} pairs: controller-k of vg-robust with controller-k of vg-standard, "
              f"k = 0..{pairs - 1} (seeds {', '.join(map(str, f7['seeds']['vg-robust']))})")
    regen7 = pendulum_regenerate(exp_dir, ["vg-robust", "vg-standard"], "plot_fig7.py")

    def tup(cond, scheme):
        x = p0[cond][scheme]
        return f"{x['t_up']:.2f} s"

    rows.append(["7", "m = 1.0, μ = 0.01 (the training pendulum), θ(0) = 5π/6: pairs in which "
                 "both swing up (t_up > 5 s)", "both swing up (Fig. 7A, one pair)",
                 f"{c['A_both_succeed']} of {pairs} (robust {c['A_robust_success']}, standard "
                 f"{c['A_standard_success']}); pair {k0}: t_up robust {tup('A', 'vg-robust')}, "
                 f"standard {tup('A', 'vg-standard')}", seeds7, regen7])
    target = max(1, math.ceil(0.8 * pairs))
    rows.append(["7", "m = 3.0, μ = 0.5, θ(0) = 5π/6: pairs in which robust succeeds and "
                 "standard fails", "robust succeeds, standard fails (Fig. 7B, one pair)",
                 f"{c['B_robust_only']} of {pairs} (robust {c['B_robust_success']}, standard "
                 f"{c['B_standard_success']} successes; target ≥ {target}: "
                 f"{'met' if c['B_robust_only'] >= target else 'not met'}); pair {k0}: t_up "
                 f"robust {tup('B', 'vg-robust')}, standard {tup('B', 'vg-standard')}",
                 seeds7, regen7])
    return rows


def robust_late_text(c):
    n = c.get("B_robust_failed_but_up_at_end") or 0
    failures = c["pairs"] - c["B_robust_success"]
    if not n:
        return ""
    return (f" {n} of the {failures} robust failures {'is' if n == 1 else 'are'} up at the end "
            "of the 20 s trial: swung up, but too late for t_up > 5 s.")


def pendulum_notes(exp_dir):
    s, _ = pendulum_summary(exp_dir, "vg-robust")
    f4 = load_json(os.path.join(exp_dir, "fig4_stats.json"))["schemes"]
    f5 = load_json(os.path.join(exp_dir, "fig5_stats.json"))
    f7 = load_json(os.path.join(exp_dir, "fig7_pairs.json"))
    lines = ["Figure 4: curves are trailing moving averages over "
             f"{load_json(os.path.join(exp_dir, 'fig4_stats.json')).get('window')} trials; the "
             "band is the 25th-75th percentile over the controllers. Figures 5 and 6 show "
             "controller 0 of a run (surface.csv, a 61×61 grid); the statistics are over the "
             "grid points of the regions named in the table (θ wrapped to [-π, π]). Figure 7: "
             "greedy controllers (no noise, no disturber) run by `build/bin/evaluate`; traces "
             "and per-pair results in `fig7_traces/`, `fig7_pairs.csv`, `fig7_pairs.json`. "
             "ADC = actor-disturber-critic, AC = actor-critic, VG = value-gradient policy "
             f"(input gain: {s.get('input_gain')}).", ""]
    per_scheme = {k: pendulum_summary(exp_dir, k)[0].get("settings") or {}
                  for k in PENDULUM_SCHEMES}
    rows = []
    for key, paper in PENDULUM_PAPER_SETTINGS.items():
        values = {k: v[key] for k, v in per_scheme.items() if key in v}
        if not values:
            continue
        if len(set(map(json.dumps, values.values()))) == 1:
            ours_text = setting_text(next(iter(values.values())))
        else:  # differs between the schemes: name each
            ours_text = ", ".join(f"{k} {setting_text(v)}" for k, v in values.items())
        differs = paper is not None and any(v != paper for v in values.values())
        rows.append([key, "not given" if paper is None else setting_text(paper), ours_text,
                     ("**differs**; " if differs else "") + PENDULUM_SETTING_NOTES.get(key, "")])
    if rows:
        lines += ["Learning settings of the four schemes (from their summary.json):", "",
                  md_table(["setting", "paper (4.2.1)", "ours", ""], rows), ""]

    diffs = []
    trials = f4["adc"]["trials"]
    if trials < 1000:
        diffs.append(f"This is a quick run ({trials} trials, {f4['adc']['controllers']} "
                     "controllers per scheme), not the paper's 1000 trials: its numbers are not "
                     "comparable with the paper.")
    quick = trials < 1000
    weak = [] if quick else [x for x in PENDULUM_SCHEMES if f4[x]["mean_last_100"] < 15.0]
    for x in PENDULUM_SCHEMES:
        for d in f4[x].get("diverged", []):
            diffs.append(f"{PENDULUM_NAMES[x]}: the learner of seed {d['seed']} diverged (the "
                         f"state or the weights blew up) after {d['trials_learned']} trials; "
                         "it is left out of the curves and the means, which are over the "
                         f"other {f4[x]['controllers']} controllers.")
    for x in weak:
        per = f4[x]["per_controller_last_100"]
        good = sum(1 for v in per if v >= 15.0)
        diffs.append(f"{PENDULUM_NAMES[x]}: mean t_up over the last 100 trials is only "
                     f"{f4[x]['mean_last_100']:.1f} s; {good} of {len(per)} controllers hold "
                     f"the pendulum up ≥ 15 s of 20 s (range {min(per):.1f}-{max(per):.1f} s). "
                     "The paper shows the curves only, so how far below its level this is "
                     "cannot be said exactly.")
    c = f7["counts"]
    if c["B_robust_only"] < c["pairs"] and not quick:
        fails = [p["pair"] for p in f7["pairs"]
                 if not p["B"]["vg-robust"]["success"] or p["B"]["vg-standard"]["success"]]
        diffs.append(f"Fig. 7B: the robust controller succeeds and the standard one fails in "
                     f"{c['B_robust_only']} of {c['pairs']} pairs, not in all; the pairs that "
                     f"do not reproduce the paper's result: {', '.join(map(str, fails))}"
                     + (f" (including pair {f7['shown_pair']}, the one drawn in the top row)"
                        if f7["shown_pair"] in fails else "") + "."
                     + robust_late_text(c))
    f6 = load_json(os.path.join(exp_dir, "fig6_stats.json"))
    at = f6.get("w_abs_max_at")
    if at and abs(at[1]) >= 1.5 * math.pi:
        diffs.append(f"Fig. 6: the largest |w| of the disturber ({f6['w_abs_max']:.1f}) lies at "
                     f"(θ, θ̇) = ({at[0]:.2f}, {at[1]:.2f}), at the edge of the grid, faster than "
                     "the swing-ups of Fig. 7 go, where the NGnet is probably hardly "
                     "trained; such values inflate the mean |w| over the whole grid.")
    r = f5["vg-robust"]
    settings = per_scheme["vg-robust"]
    gamma, sigma_w, tau = s.get("gamma"), settings.get("sigma_w"), settings.get("tau")
    if r["V_max"] > 0 and settings.get("charge_noise", True) and all(isinstance(x, (int, float)) for x in (gamma, sigma_w, tau)):
        rate = gamma ** 2 * sigma_w ** 2
        diffs.append(f"The robust value function is positive near upright (V(0, 0) = "
                     f"{r['V_upright']:.3f}, maximum {r['V_max']:.3f}), although the min-max "
                     "value of the reward (cos θ - 1) - R u² + γ² w² cannot exceed 0 (w = 0 is "
                     "open to the disturber). The likely cause: the critic is trained with the "
                     "exploration noise on w, largest where V ≥ V1 (σ_w = "
                     f"{fmt(sigma_w)}, stationary standard deviation), and the reward pays "
                     f"γ² w²: γ² σ_w² = {fmt(gamma)}² · {fmt(sigma_w)}² = {rate:.3f} per "
                     f"second, i.e. τ γ² σ_w² = {tau * rate:.3f} in V. The standard learner has "
                     "no such term and its V(0, 0) is ≈ 0.")
    lines += ["**Where ours differs from the paper.** Everything not listed here agrees "
              "qualitatively with the paper's text (the paper prints no numbers for Figs. 4-7). "
              "The exploration noise is added to the action, not inside the output function "
              "(table above); the NGnet ranges (θ̇ ∈ [-2π, 2π], u ∈ [-10, 10] for the model) "
              "are ours, the paper gives only the numbers of bases."]
    lines += [""] + [f"- {d}" for d in diffs] if diffs else []
    return lines


# --- Table 1: robustness against the pendulum mass, per γ (section 4.2.3) ----------------------

TABLE1_GAMMAS = ("0.25", "0.5", "1.0", "inf")
TABLE1_LABELS = {"0.25": "0.25", "0.5": "0.5", "1.0": "1.0", "inf": "∞"}
TABLE1_QUICK = ["--controllers", "2", "--trials", "150"]   # full: the program's 10 × 1000


def robustness_search_argv():
    return [shown(os.path.join(BIN, "robustness_search"))]


def table1_commands(ctx, exp_dir):
    argv = robustness_search_argv() + ["--search", "table1"]
    if ctx.quick:
        argv += TABLE1_QUICK
    return [argv + ["--result", shown(os.path.join(exp_dir, "table1.json"))]]


def table1_stats(exp_dir):
    path = os.path.join(exp_dir, "table1_stats.json")
    return load_json(path), shown(path)


def seeds_range(seeds):
    if seeds and seeds == list(range(seeds[0], seeds[0] + len(seeds))):
        return f"{seeds[0]}..{seeds[-1]}" if len(seeds) > 1 else str(seeds[0])
    return ", ".join(map(str, seeds))


def table1_rows(exp_dir):
    st, where = table1_stats(exp_dir)
    rows = []
    for k in TABLE1_GAMMAS:
        g = get(st, "gammas", k, where=where)
        values = ", ".join(f"{m:.2f}" if m > 0 else "**0**" for m in g["max_m"])
        per = f"{values} (seeds {seeds_range(g['seeds'])} in this order)"
        if g["failed_nominal"]:
            per += (f"; **0** = swings up no mass tried in [1, 10] kg: {g['failed_nominal']} of "
                    f"{g['controllers']}")
            if g["mean_of_successful"] is not None:
                per += f"; mean of the others {g['mean_of_successful']:.2f} kg"
        if g.get("at_upper_end"):
            per += f"; {g['at_upper_end']} at the upper end of the search (10 kg: a lower bound)"
        ev = g["evaluations"]
        rows.append([f"{TABLE1_LABELS[k]} ({g['scheme']})",
                     "—" if g["paper"] is None else f"{g['paper']:g} kg",
                     f"{g['mean']:.2f} ± {g['std']:.2f} kg", per,
                     f"{g['evaluations_mean']:.1f} (range {min(ev)}-{max(ev)})"])
    return rows


def table1_notes(exp_dir):
    st, where = table1_stats(exp_dir)
    c = get(st, "checks", where=where)
    gam = st["gammas"]
    n, trials = st["controllers"], st["trials"]
    seeds = seeds_range(gam["0.25"]["seeds"])
    lines = [f"Protocol (4.2.3): per γ, {n} value-gradient controllers (γ = 0.25, 0.5, 1.0: "
             "robust policy; γ = ∞: standard policy) learn for "
             f"{trials} trials with m = 1 kg, μ = {fmt(st.get('mu'))}; then for each controller "
             "the largest m at which a greedy 20 s trial from θ(0) = 5π/6 (μ unchanged) has "
             "t_up > 5 s, searched in [1, 10] kg by DIRECT-L + bisection to "
             f"{fmt(st.get('xtol'))} kg (`include/rrl/search/boundary.h`). Means and sds are "
             "over all controllers, zeros included. max m = 0: none of the masses tried passed; "
             "robustness_search reports this as “not even the nominal pendulum”, but the "
             "search samples [1, 10] kg and does not necessarily test m = 1 kg itself. **This is one run, seeds "
             f"{seeds} for every γ** (the same seeds for all four γ); it was not repeated, so "
             "the spread between runs is unknown; the standard error of a mean is about "
             f"sd/√{n}.", ""]
    if trials < 1000 or n < 10:
        lines += [f"**Quick run** ({n} controllers × {trials} trials instead of 10 × 1000): "
                  "its numbers are not comparable with the paper.", ""]
    label_key = {v: k for k, v in TABLE1_LABELS.items()}

    def se(k):
        g = gam[k]
        return g["std"] / math.sqrt(g["controllers"]) if g["controllers"] > 0 else 0.0

    def pair(p):
        a, b = label_key[p["from"]], label_key[p["to"]]
        d, e = p["mean_from"] - p["mean_to"], math.hypot(se(a), se(b))
        size = f", by {abs(d):.2f} kg = {abs(d) / e:.1f} standard errors" if e > 0 else ""
        return (f"{p['from']} → {p['to']}: {p['mean_from']:.2f} → {p['mean_to']:.2f} "
                f"({'falls' if p['falls'] else 'rises' if d < 0 else 'equal'}{size})")

    pair_text = "; ".join(pair(p) for p in c["adjacent_pairs"])
    falling = [f"{p['from']}→{p['to']}" for p in c["adjacent_pairs"] if p["falls"]]
    rising = [f"{p['from']}→{p['to']}" for p in c["adjacent_pairs"] if not p["falls"]]
    verdict1 = ("met: every adjacent pair falls" if c["means_fall"] else
                "not met: " + (f"falls for {', '.join(falling)}; " if falling else "")
                + f"does not fall for {', '.join(rising)}")
    ratio = c["ratio_025_inf"]
    verdict2 = ("undefined: the γ = ∞ mean is 0" if ratio is None else
                f"{'met' if c['ratio_met'] else 'not met'}: ratio {ratio:.2f}")
    paper = {k: gam[k]["paper"] for k in TABLE1_GAMMAS}
    paper_pairs = all(paper[a] > paper[b] for a, b in zip(TABLE1_GAMMAS, TABLE1_GAMMAS[1:])
                      if paper[a] is not None and paper[b] is not None)
    checks = [["mean max m falls as γ grows (0.25 → 0.5 → 1.0 → ∞)",
               ("yes: " if paper_pairs else "no: ") + " > ".join(f"{paper[k]:g}" for k in
                                                                TABLE1_GAMMAS),
               pair_text, verdict1],
              ["mean at γ = 0.25 ≥ 1.5 × mean at γ = ∞",
               "—" if c["paper_ratio_025_inf"] is None else
               f"{paper['0.25']:g} / {paper['inf']:g} = {c['paper_ratio_025_inf']:.2f}",
               f"{gam['0.25']['mean']:.2f} / {gam['inf']['mean']:.2f}"
               + ("" if ratio is None else f" = {ratio:.2f}"), verdict2]]
    lines += ["Targets:", "", md_table(["check", "paper", "ours", "outcome"], checks), ""]

    diffs = []
    for k in TABLE1_GAMMAS:
        g = gam[k]
        if g["paper"] is None:
            continue
        se = g["std"] / math.sqrt(g["controllers"]) if g["controllers"] > 0 else 0.0
        d = g["mean"] - g["paper"]
        beyond = abs(d) > 2 * se
        diffs.append(f"γ = {TABLE1_LABELS[k]}: ours {g['mean']:.2f} kg vs paper {g['paper']:g} kg "
                     f"({'+' if d >= 0 else '−'}{abs(d):.2f} kg, {'+' if d >= 0 else '−'}"
                     f"{abs(100 * d / g['paper']):.0f} %; "
                     f"standard error of our mean {se:.2f} kg: "
                     + ("outside" if beyond else "within") + " 2 standard errors)"
                     + (f"; {g['failed_nominal']} of {g['controllers']} controllers swing up no "
                        "mass tried and count as 0"
                        if g["failed_nominal"] else "") + ".")
    lines += ["**Where ours differs from the paper.** The paper prints only the four means "
              "(no spread, no seeds, not how the maximum mass was searched) and says nothing "
              "about controllers that fail the nominal pendulum; a controller with no passing "
              "mass counts as 0 kg in our mean.", ""] + [f"- {d}" for d in diffs]
    if not c["means_fall"]:
        lines += [f"- The paper's ordering (smaller γ, heavier pendulum) is not reproduced for "
                  f"{', '.join(rising)}."]
        zeros = [k for k in TABLE1_GAMMAS if gam[k]["failed_nominal"]
                 and gam[k]["mean_of_successful"] is not None]
        if zeros:
            lines += ["- Without the controllers with max m = 0 the means would be "
                      + ", ".join(f"γ = {TABLE1_LABELS[k]}: {gam[k]['mean_of_successful']:.2f} kg "
                                  f"({gam[k]['controllers'] - gam[k]['failed_nominal']} of "
                                  f"{gam[k]['controllers']})" for k in zeros)
                      + " — compare with the other γ in the table; the paper does not say "
                      "whether it averaged over such controllers."]
    if ratio is not None and not c["ratio_met"]:
        lines += [f"- The robust advantage at γ = 0.25 is {ratio:.2f} × the standard policy's "
                  f"mean, below the target 1.5 × (paper: {c['paper_ratio_025_inf']:.2f} ×)."]
    return lines


# --- smallest γ that still acquires the swing-up (section 4.2.1) ------------------------------

GAMMA_SEARCH_SCHEMES = ("vg-robust", "adc")
GAMMA_SEARCH_PAPER = {"vg-robust": 0.25, "adc": 0.45}    # 4.2.1
GAMMA_SEARCH_FULL = {"global-evaluations": "6", "max-evaluations": "12"}
# The paper's sweep (1.0, 0.95, ..., 0.05) runs for the value gradient; for the actor-disturber-
# critic it would take 2m55s more (146 learner runs) and the whole reproduction past 15 minutes,
# so only NLopt runs here (docs/PENDULUM.md has the sweep's result).
GAMMA_SEARCH_METHOD = {"vg-robust": "both", "adc": "nlopt"}
GAMMA_SEARCH_QUICK = {"global-evaluations": "3", "max-evaluations": "4"}
# quick: fewer, shorter learners; and the sweep (1.0, 0.95, ...) stops at 0.8 (--gamma-lo, also
# the lower end of the NLopt range).
GAMMA_SEARCH_QUICK_EXTRA = ["--controllers", "2", "--required", "2", "--trials", "100",
                            "--gamma-lo", "0.8"]


def gamma_search_commands(ctx, exp_dir):
    budget = GAMMA_SEARCH_QUICK if ctx.quick else GAMMA_SEARCH_FULL
    cmds = []
    for scheme in GAMMA_SEARCH_SCHEMES:
        argv = robustness_search_argv() + ["--search", "min-gamma", "--scheme", scheme,
                                           "--method", GAMMA_SEARCH_METHOD[scheme]]
        for key in ("global-evaluations", "max-evaluations"):
            argv += [f"--{key}", budget[key]]
        argv += ["--xtol", "0.02"]
        if ctx.quick:
            argv += GAMMA_SEARCH_QUICK_EXTRA
        cmds.append(argv + ["--result", shown(os.path.join(exp_dir, f"min_gamma_{scheme}.json"))])
    return cmds


def gamma_search_stats(exp_dir):
    path = os.path.join(exp_dir, "gamma_search_stats.json")
    st = load_json(path)
    where = shown(path)
    return {s: get(st, "schemes", s, where=where) for s in GAMMA_SEARCH_SCHEMES}, where


def g3(x):
    """γ as written in the paper: 1.0, 0.95, 0.8; other values with three decimals."""
    if abs(x - round(x, 2)) < 1e-9:
        text = f"{x:.2f}".rstrip("0")
        return text + "0" if text.endswith(".") else text
    return f"{x:.3f}"


def tried_text(tried):
    return ", ".join(f"{g3(g)} {'✓' if p else '✗'}" for g, p in tried) or "none"


def sweep_answer(sw, scheme):
    if sw.get("not_run"):
        return (f"not run here (it takes minutes): `build/bin/robustness_search --search "
                f"min-gamma --scheme {scheme} --method both`")
    if not sw["found"]:
        first = sw["tried"][0][0] if sw["tried"] else 1.0
        return f"none: fails already at γ = {g3(first)}"
    if sw["stopped_at_floor"]:
        return (f"≤ {g3(sw['value'])}: acquires at every γ tried down to the floor "
                f"{g3(sw['lowest_tried'])} (--gamma-lo); the true answer may be smaller")
    fail = [g for g, p in sw["tried"] if not p]
    stop = sw.get("last_before_first_failure")
    text = f"{g3(sw['value'])} ({sw['evaluations']} γ tested down to {g3(sw['lowest_tried'])}"
    if fail and stop is not None and abs(stop - sw["value"]) > 1e-9:
        text += (f"; the first failure is at {g3(fail[0])}, so a sweep that stopped there "
                 f"would answer {g3(stop)}")
    return text + ")"


def nlopt_answer(nl):
    lo, hi = nl["bounds"]
    if not nl["found"]:
        return f"none: no γ tested in [{g3(lo)}, {g3(hi)}] acquires ({nl['evaluations']} tests)"
    text = f"{nl['value']:.3f} ({nl['evaluations']} tests in [{g3(lo)}, {g3(hi)}]"
    if nl["at_lower_bound"]:
        text += "; at the lower end of the range: the true answer may be smaller"
    return text + ")"


def gamma_search_rows(exp_dir):
    stats, _ = gamma_search_stats(exp_dir)
    rows = []
    for scheme in GAMMA_SEARCH_SCHEMES:
        st = stats[scheme]
        sw, nl = st["sweep"], st["nlopt"]
        d = st["difference"]
        if sw.get("not_run"):
            diff = "— (sweep not run)"
        elif d is None:
            diff = "— (not both found)"
        else:
            diff = f"{d:.3f}: {'met' if d <= 0.05 + 1e-9 else 'not met'}"
            if sw["stopped_at_floor"] or nl["at_lower_bound"]:
                diff += " (an answer is at the end of the range)"
        if sw.get("not_run"):
            runs = f"— vs {nl['learner_runs']} (sweep not run)"
        else:
            runs = (f"{sw['learner_runs']} vs {nl['learner_runs']}: "
                    + ("met (NLopt fewer)" if st["nlopt_fewer_runs"]
                       else "not met (NLopt not fewer)")
                    + (f"; the sweep stopped after {sw['evaluations']} γ"
                       if not sw["found"] or sw["evaluations"] <= 2 else ""))
        rows.append([f"{PENDULUM_NAMES[scheme]} ({scheme})",
                     f"γ = {g3(GAMMA_SEARCH_PAPER[scheme])}", sweep_answer(sw, scheme),
                     nlopt_answer(nl),
                     diff, runs])
    return rows


def gamma_search_notes(exp_dir):
    stats, _ = gamma_search_stats(exp_dir)
    any_st = stats[GAMMA_SEARCH_SCHEMES[0]]
    lines = ["“Acquires with γ”: at least `required` of `controllers` learners (seeds "
             f"{any_st['seed']}, {any_st['seed'] + 1}, …), each trained with γ for `trials` "
             "trials on the nominal pendulum (m = 1 kg, μ = 0.01), swing up greedily (no noise, "
             "no disturber) from θ(0) = 5π/6 with t_up > 5 s. The paper's procedure (4.2.1) is "
             "the sweep: γ = 1.0, 0.95, 0.90, … (“gradually reducing by 0.05, and found the "
             "smallest value with which the learning method acquired”); ours tests every γ of "
             "that grid down to --gamma-lo and answers the smallest that acquires. The NLopt search (DIRECT-L, then bisection of the "
             "bracket to xtol; `include/rrl/search/boundary.h`) looks for the smallest passing "
             "γ in a range without assuming that acquisition is monotone in γ. Both use the same "
             "seeds, so a γ tested by both gives the same learners. A test ends as soon as its "
             "verdict is certain, judging the learners in seed order (with 8 of 10 required: "
             "at the 8th success or the 3rd failure); the learner runs counted are the "
             "learners judged. The paper does not say how "
             "many learners it trained per γ nor what counted as acquiring.", ""]
    rows = []
    for scheme in GAMMA_SEARCH_SCHEMES:
        st = stats[scheme]
        nl = st["nlopt"]
        rows.append([scheme, f"{st['required']} of {st['controllers']}", st["trials"],
                     f"[{g3(nl['bounds'][0])}, {g3(nl['bounds'][1])}], xtol {fmt(nl['xtol'])}",
                     "not run" if st["sweep"].get("not_run") else tried_text(st["sweep"]["tried"]),
                     tried_text(nl["tried"])])
    lines += ["Settings and every γ tested (✓ acquires, ✗ does not; NLopt in the order tried):",
              "", md_table(["scheme", "required", "trials", "NLopt range", "sweep tested",
                            "NLopt tested"], rows), ""]
    quick = any(st["trials"] < 1000 or st["controllers"] < 10 for st in stats.values())
    if quick:
        lines += ["**Quick run** (fewer and shorter learners, sweep and NLopt stopped at γ = "
                  "0.8): its answers are not comparable with the paper's.", ""]
    diffs = []
    for scheme in GAMMA_SEARCH_SCHEMES:
        st = stats[scheme]
        sw, nl, paper = st["sweep"], st["nlopt"], GAMMA_SEARCH_PAPER[scheme]
        name = PENDULUM_NAMES[scheme]
        for method, r in (("sweep", sw), ("NLopt", nl)):
            if r.get("not_run"):
                continue
            if r["found"] and abs(r["value"] - paper) > 0.05 + 1e-9:
                diffs.append(f"{name}: the {method} answer {g3(r['value'])} is "
                             f"{'larger' if r['value'] > paper else 'smaller'} than the paper's "
                             f"γ = {g3(paper)} by {abs(r['value'] - paper):.3f}"
                             + (" (at the end of the searched range)"
                                if (method == "sweep" and sw["stopped_at_floor"])
                                or (method == "NLopt" and nl["at_lower_bound"]) else "") + ".")
            elif r["found"]:
                diffs.append(f"{name}: the {method} answer {g3(r['value'])} agrees with the "
                             f"paper's γ = {g3(paper)} within 0.05 (|Δ| = "
                             f"{abs(r['value'] - paper):.3f}).")
            else:
                diffs.append(f"{name}: {'the sweep' if method == 'sweep' else 'NLopt'} finds no γ that acquires the swing-up "
                             f"(paper: γ = {g3(paper)}).")
        bad = st["non_monotone_pairs"]
        if bad:
            fails = sorted({f for f, _ in bad}, reverse=True)
            passes = sorted({q for _, q in bad}, reverse=True)
            diffs.append(f"{name}: acquisition is not monotone in γ for these seeds: it fails "
                         f"at γ = {', '.join(map(g3, fails))} but acquires at the smaller "
                         f"γ = {', '.join(map(g3, passes))}.")
        if st["same_gamma_different_outcome"]:
            diffs.append(f"{name}: γ = "
                         + ", ".join(g3(g) for g in st["same_gamma_different_outcome"])
                         + " gave different outcomes in the sweep and in the NLopt search, "
                         "although the seeds are the same: the learners are not reproducible.")
    t1 = os.path.join(os.path.dirname(exp_dir), "table1", "table1_stats.json")
    vg = stats["vg-robust"]
    if os.path.isfile(t1) and not vg["sweep"]["found"] and not vg["sweep"].get("not_run"):
        try:
            with open(t1, encoding="utf-8") as f:
                t = json.load(f)
            g1 = t["gammas"]["1.0"]
            if (t["trials"] == vg["trials"] and t["seed"] == vg["seed"]
                    and t["controllers"] == vg["controllers"]):
                ok = g1["controllers"] - g1["failed_nominal"]
                lines += [f"Cross-check with Table 1 of this results folder (the same seeds and "
                          f"{vg['trials']} trials): {g1['failed_nominal']} of its "
                          f"{g1['controllers']} γ = 1.0 value-gradient robust controllers swing "
                          "up none of the masses tried in [1, 10] kg from 5π/6 (max m = 0)"
                          + (f"; if they also fail m = 1 kg (not tested there), at most {ok} "
                             f"pass, fewer than the {vg['required']} required: this fits the "
                             "sweep failing at γ = 1.0." if ok < vg["required"] else "."), ""]
        except (OSError, ValueError, KeyError, TypeError):
            pass
    lines += ["**Ours vs the paper.** The paper reports only the two answers "
              "(γ = 0.45 for the actor-disturber-critic, 0.25 for the value-gradient robust "
              "policy), found by hand with the sweep."]
    if diffs:
        lines += [""] + [f"- {d}" for d in diffs]
    else:
        lines += ["", "- Both answers of both schemes lie within 0.05 of the paper's γ."]
    lines += ["", "One run per scheme (seeds as above), not repeated: with other seeds the "
              "answers can move by a step or more."]
    return lines


# --- Figs. 8-9: cart-pole swing-up (section 4.3) ----------------------------------------------

CARTPOLE_SCHEMES = ("vg-robust", "vg-standard")
CARTPOLE_DEFAULTS = {"trials": 1000, "controllers": 10, "seed": 1}
CARTPOLE_QUICK = {"trials": 100, "controllers": 2, "seed": 1}
CARTPOLE_TESTS = {"full": 100, "quick": 10}  # test trials per controller and pole mass (Fig. 8)
# The paper's learning parameters of 4.3 (None: not given).
CARTPOLE_PAPER_SETTINGS = {"eta": 20.0, "tau": 1.0, "kappa": 0.3, "eta_model": 10.0,
                           "tau_n": 0.2, "sigma_u": 2.0, "sigma_w": 2.0, "v0": -1.0, "v1": 0.0,
                           "charge_noise": True}


def cartpole_run_argv(scheme, exp_dir, n):
    argv = [shown(os.path.join(BIN, "cartpole_swingup")), "--scheme", scheme]
    for key, value in n.items():
        if value != CARTPOLE_DEFAULTS[key]:
            argv += [f"--{key}", str(value)]
    return argv + ["--out", shown(os.path.join(exp_dir, scheme)), "--replace"]


def cartpole_commands(ctx, exp_dir):
    n = CARTPOLE_QUICK if ctx.quick else CARTPOLE_DEFAULTS
    return [cartpole_run_argv(s, exp_dir, n) for s in CARTPOLE_SCHEMES]


def cartpole_plots(ctx, exp_dir, tests=None):
    d = [shown(os.path.join(exp_dir, s)) for s in CARTPOLE_SCHEMES]
    if tests is None:
        tests = CARTPOLE_TESTS["quick" if ctx.quick else "full"]
    ev = ["--evaluate", shown(os.path.join(BIN, "evaluate"))]
    tests_arg = [] if tests == CARTPOLE_TESTS["full"] else ["--tests", str(tests)]
    return [["plot_fig8.py"] + d + ev + tests_arg + ["--png", shown(os.path.join(exp_dir, "fig8.png"))],
            ["plot_fig9.py"] + d + ev + ["--png", shown(os.path.join(exp_dir, "fig9.png"))]]


def cartpole_regenerate(exp_dir, plot):
    cmds = []
    for scheme in CARTPOLE_SCHEMES:
        path = os.path.join(exp_dir, scheme, "summary.json")
        su = load_json(path)
        cmds.append(cartpole_run_argv(scheme, exp_dir, {
            k: get(su, k, where=shown(path)) for k in ("trials", "controllers", "seed")}))
    tests = get(load_json(os.path.join(exp_dir, "fig8_rates.json")), "tests",
                where="fig8_rates.json")
    for p in cartpole_plots(None, exp_dir, tests):
        if p[0] == plot:
            cmds.append([sys.executable, shown(os.path.join(ANALYSIS, p[0]))] + p[1:])
    return "; then ".join(f"`{command_text(c)}`" for c in cmds)


def cartpole_rows(exp_dir):
    f8 = load_json(os.path.join(exp_dir, "fig8_rates.json"))
    where8 = shown(os.path.join(exp_dir, "fig8_rates.json"))
    st = get(f8, "schemes", where=where8)
    masses = get(f8, "masses", where=where8)
    r, n = st["vg-robust"], st["vg-standard"]
    seeds = (f"robust: {r['controllers']} controllers ({r['seeds']}); standard: "
             f"{n['controllers']} ({n['seeds']}); {f8['tests']} tests each from θ(0) ~ U(-π, π), "
             f"test seed {f8['seed']}, after {f8['trials']} trials")
    regen8 = cartpole_regenerate(exp_dir, "plot_fig8.py")
    rows = []
    for k, m in enumerate(masses):
        paper = {0.35: "robust about 80 %, standard about 30 %"}.get(round(m, 2),
                                                                       "drawn only (Fig. 8)")
        ahead = "robust ≥ standard" if r["mean"][k] >= n["mean"][k] else "**robust < standard**"
        rows.append(["8", f"success rate at m_p = {m:g} kg (mean over controllers; "
                     f"range)", paper,
                     f"robust {100 * r['mean'][k]:.1f} % "
                     f"({100 * min(x[k] for x in r['rates']):.0f}-"
                     f"{100 * max(x[k] for x in r['rates']):.0f}), standard "
                     f"{100 * n['mean'][k]:.1f} % ({100 * min(x[k] for x in n['rates']):.0f}-"
                     f"{100 * max(x[k] for x in n['rates']):.0f}): {ahead}", seeds, regen8])
    c = f8["checks"]
    target = []
    target.append("robust ≥ standard at every mass: "
                  + ("met" if c["robust_at_least_standard_everywhere"] else "not met"))
    if "robust_at_0.35" in c:
        target.append(f"robust ≥ 70 % at 0.35 kg: {100 * c['robust_at_0.35']:.1f} %, "
                      + ("met" if c["robust_at_least_70_percent_at_0.35"] else "not met"))
    rows.append(["8", "targets (issue 6)", "robust above standard; 80 % vs 30 % at 0.35 kg",
                 "; ".join(target), seeds, regen8])
    f9 = load_json(os.path.join(exp_dir, "fig9_pairs.json"))
    where9 = shown(os.path.join(exp_dir, "fig9_pairs.json"))
    c9 = get(f9, "counts", where=where9)
    k0 = get(f9, "shown_pair", where=where9)
    p0 = get(f9, "pairs", k0, where=where9)
    rows.append(["9", "m_p = 0.35 kg, μ_p = 0.005, m_c = 1.5 kg, θ(0) = π: pairs in which robust "
                 "succeeds and standard fails",
                 "robust swings up, standard fails (Fig. 9, one pair)",
                 f"{c9['robust_only']} of {c9['pairs']} (robust {c9['vg-robust_success']}, "
                 f"standard {c9['vg-standard_success']} successes); pair {k0} drawn: t_up robust "
                 f"{p0['vg-robust']['t_up']:.2f} s, standard {p0['vg-standard']['t_up']:.2f} s",
                 f"pairs controller-k of both folders, k = 0..{c9['pairs'] - 1}",
                 cartpole_regenerate(exp_dir, "plot_fig9.py")])
    bp = get(c9, "bottom_poles", where=where9)

    def growth(scheme):
        g = bp[scheme]["swing_growth"]
        return (f"{scheme.split('-')[1]} {bp[scheme]['swing_growth_mean']:.2f}/s "
                f"({min(g):.2f} to {max(g):.2f}; {bp[scheme]['pumping']} of {len(g)} pump)")

    rows.append(["9", "the same cart-pole at rest at θ = π: growth rate of the swing under the "
                 "greedy closed loop (real part of its poles, evaluate --linearize)", "not reported",
                 f"{growth('vg-robust')}, {growth('vg-standard')}",
                 f"pairs controller-k of both folders, k = 0..{c9['pairs'] - 1}",
                 cartpole_regenerate(exp_dir, "plot_fig9.py")])
    rs = get(c9, "random_starts", where=where9)

    def spread(x):
        return (f"{100 * x['mean']:.0f} % ({100 * min(x['rates']):.0f}-"
                f"{100 * max(x['rates']):.0f})")

    rows.append(["9", "the same cart-pole from random starts θ(0) ~ U(-π, π): success rate "
                 "(mean over controllers; range)", "not reported",
                 f"robust {spread(rs['vg-robust'])}, standard {spread(rs['vg-standard'])}",
                 f"all controllers of both folders; {rs['tests']} starts each, seed {rs['seed']}",
                 cartpole_regenerate(exp_dir, "plot_fig9.py")])
    return rows


def cartpole_notes(exp_dir):
    path = os.path.join(exp_dir, "vg-robust", "summary.json")
    s = load_json(path)
    settings = get(s, "settings", where=shown(path))
    lines = ["Learning settings of the robust learner (the standard one differs only in σ_w, "
             "which it does not use):", ""]
    rows = []
    for key, paper in CARTPOLE_PAPER_SETTINGS.items():
        ours = settings.get(key)
        rows.append([key, fmt(paper), fmt(ours), "**differs**" if ours != paper else ""])
    lines += [md_table(["setting", "paper", "ours", ""], rows), ""]
    lines += [
        "**Where ours differs from the paper, and why** (include/rrl/task/cart_pole_swing_up.h, "
        "`default_settings`; docs/CARTPOLE.md has the runs):",
        "",
        "- η = 100, not 20: with our basis widths (the grid spacing; the paper gives none) the "
        "4-D critic's mean |φ|² is 0.029 against the pendulum's 0.162, so a TD step moves V "
        "about 3× less than the pendulum's η = 10 does. With η = 20 the learners do not swing up "
        "within 1000 trials (the cart runs into the track ends); ctest "
        "`NGnet.CartPoleCriticHasLessFeatureEnergyThanThePendulums` checks the numbers.",
        "- σ_w = 0.5, not 2, and the reward charges the greedy actions, not their noise (both "
        "learners, as for the pendulum): with the noise on the action σ_w = 2 is twice w1^max, "
        "and its credit Ω(w) > 0 lifts V near upright above 0. Over σ_w = 0, 0.5, 1, 2 the "
        "robust controllers did best with 0.5.",
        "- The learning curves of the robust learner (vg-robust/learning_curves.csv) are t_up "
        "under its own worst-case disturber and exploration noise, so they stay low (a few "
        "seconds) although the greedy controller, tested without disturbance as in Fig. 8, swings "
        "up. The paper shows no cart-pole learning curve.",
        "- The paper's Fig. 8 is a plot; only its two values at 0.35 kg are printed, so the other "
        "masses are compared by shape only.",
        "- At the training mass the robust controllers swing up fewer starts than the standard "
        "ones. What fails is mostly the arrival at the top after a swing (from tilted rests of "
        "0.3-1.5 rad they arrive with the cart fast and lose the pole); at rest upright both "
        "kinds balance alike. 2000 learning trials narrow the gap (88 % against 97 % at 0.10 kg, "
        "docs/CARTPOLE.md) but do not close it. From 0.20 kg on the robust ones are far ahead.",
        "- Fig. 9 starts at rest exactly at the bottom, θ(0) = π, an equilibrium where V is flat "
        "(V ≈ -0.99, the reward -1 held for ever with τ = 1). The closed loop's poles there "
        "(row above) show how slowly the greedy controllers pump the swing; the robust ones "
        "also let the cart drift to the track end. On the changed cart-pole our controllers of "
        "both kinds fail from there (and mostly from nearby starts: from θ(0) = π - 0.2 one "
        "robust and no standard controller of 10 succeeds). From random starts the robust ones "
        "swing the Fig. 9 cart-pole up far more often than the standard ones (last row).",
    ]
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
        expected=(5.0, 2.0),  # measured: reproduce.py full 10m07s, --quick 18 s (commit e0cf2d6)
    ),
    Experiment(
        name="pendulum",
        title="Figs. 4-7 — nonlinear pendulum swing-up: learning curves, value functions, "
              "actor and disturber, robustness to a changed pendulum (section 4.2)",
        commands=pendulum_commands,
        plot="plot_fig4.py",
        plots=pendulum_plots,
        images=["fig4.png", "fig5.png", "fig6.png", "fig7.png"],
        columns=["fig.", "quantity", "paper", "ours", "controllers (seeds)",
                 "regenerate (from the repository root)"],
        rows=pendulum_rows,
        notes=pendulum_notes,
        expected=(46.0, 6.0),  # measured: reproduce.py full 10m07s, --quick 18 s (commit e0cf2d6)
    ),
    Experiment(
        name="table1",
        title="Table 1 — heaviest pendulum swung up from 5π/6 per robustness parameter γ "
              "(section 4.2.3)",
        commands=table1_commands,
        plot="plot_table1.py",
        images=["table1.png"],
        columns=["γ", "paper max m", "ours: mean ± sd", "per-controller max m [kg]",
                 "evaluations per search (mean)"],
        rows=table1_rows,
        notes=table1_notes,
        expected=(46.0, 3.0),  # measured: reproduce.py full 10m07s, --quick 18 s (commit e0cf2d6)
    ),
    Experiment(
        name="gamma_search",
        title="Smallest γ with which a robust scheme acquires the swing-up: the paper's sweep "
              "vs an NLopt search (section 4.2.1)",
        commands=gamma_search_commands,
        plot="plot_gamma_search.py",
        images=["gamma_search.png"],
        columns=["scheme", "paper (by hand: sweep from 1.0 in steps of 0.05)",
                 "ours: sweep answer", "ours: NLopt answer", "|difference| (target ≤ 0.05)",
                 "learner runs sweep vs NLopt (target: NLopt fewer)"],
        rows=gamma_search_rows,
        notes=gamma_search_notes,
        expected=(315.0, 3.0),  # measured at 47e9dfd: vg-robust both 4m14s, adc NLopt about 1 min
    ),
    Experiment(
        name="cartpole",
        title="Figs. 8-9 — cart-pole swing-up: success rate against pole mass, and a changed "
              "cart-pole (section 4.3)",
        commands=cartpole_commands,
        plot="plot_fig8.py",
        plots=cartpole_plots,
        images=["fig8.png", "fig9.png"],
        columns=["fig.", "quantity", "paper", "ours", "controllers (seeds)",
                 "regenerate (from the repository root)"],
        rows=cartpole_rows,
        notes=cartpole_notes,
        expected=(316.0, 6.0),  # measured: 5m16s at fd10cfe (clean clone)
    ),
]


# --------------------------------------------------------------------------------------------
# driver


def experiment_commands(exp, ctx):
    """(exp_dir, run command lines, plot command lines) of an experiment."""
    exp_dir = os.path.join(ctx.out, exp.name)
    runs = exp.commands(ctx, exp_dir)
    if exp.plots:
        plots = [[sys.executable, shown(os.path.join(ANALYSIS, p[0]))] + list(p[1:])
                 for p in exp.plots(ctx, exp_dir)]
    else:
        plots = [[sys.executable, shown(os.path.join(ANALYSIS, exp.plot)), shown(exp_dir)]
                 + exp.plot_args]
    return exp_dir, runs, plots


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


def write_report(ctx, selected, durations, invocation, started):
    lines = ["# Reproduction of Morimoto & Doya (2005), “Robust Reinforcement Learning”", "",
             f"- generated: {started.strftime('%Y-%m-%d %H:%M:%S %Z')}",
             f"- commit: {git_revision()}",
             f"- mode: {'quick (smoke version, fewer trials)' if ctx.quick else 'full'}",
             f"- regenerate everything: `cd {REPO} && {invocation}`", ""]
    for exp in selected:
        exp_dir, runs, plots = experiment_commands(exp, ctx)
        lines += [f"## {exp.title}", ""]
        for image in exp.images:
            rel_path = os.path.relpath(os.path.join(exp_dir, image), ctx.out)
            lines += [f"![{exp.name}: {image}]({rel_path.replace(os.sep, '/')})", ""]
        lines += [md_table(exp.columns, exp.rows(exp_dir)), ""]
        if exp.notes:
            lines += exp.notes(exp_dir) + [""]
        lines += [f"Run time {format_seconds(durations[exp.name])}. Regenerate this experiment "
                  "alone (from the repository root):", "", "```sh"]
        lines += [command_text(argv) for argv in runs + plots]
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
        slot = 1 if ctx.quick else 0
        for k, exp in enumerate(selected, start=1):
            t0 = time.monotonic()
            # the remaining experiments' measured run times, scaled by how fast this machine
            # ran the finished ones
            done_expected = sum(e.expected[slot] for e in selected[:k - 1])
            pace = sum(durations.values()) / done_expected if done_expected else 1.0
            left = pace * sum(e.expected[slot] for e in selected[k - 1:])
            log(f"[{k}/{len(selected)}] {exp.name}: {exp.title} (whole run: ~{format_seconds(left)} "
                "left)")
            exp_dir, runs, plots = experiment_commands(exp, ctx)
            os.makedirs(exp_dir, exist_ok=True)  # a --result file's folder must exist
            for argv, name in zip(runs, log_names(runs)):
                run_command(argv, os.path.join(exp_dir, name), log)
            for argv, name in zip(plots, log_names(plots, script=True)):
                run_command(argv, os.path.join(exp_dir, name), log)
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
