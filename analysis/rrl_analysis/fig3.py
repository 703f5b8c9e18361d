"""Fig. 3: linear H∞ control learned online (section 4.1): the registry entry and the report."""

import os

from . import paper, tasks
from .files import get, load_object
from .registry import Experiment, Step, scripts
from .report import fmt, md_table, pct, rel, settings_rows
from .runner import shown


def learn(ctx, exp_dir):
    argv = [ctx.program("linear_hinf"), "--out", shown(exp_dir), "--replace"]
    if ctx.quick:
        argv += ["--trials", "3000"]
    return Step([argv])


def plot(ctx, exp_dir):
    return scripts(["plot_fig3.py", shown(exp_dir)])


def read(exp_dir):
    path = os.path.join(exp_dir, "summary.json")
    summary = load_object(path)
    return summary, lambda *keys: get(summary, *keys, where=shown(path))


def _compared(name, paper_text, exact, a, v):
    """A row of an exact value and its learned estimates (ADC, VG: None when not learned)."""
    errs = [f"{n} {pct(rel(x, exact))}" for n, x in (("ADC", a), ("VG", v)) if x is not None]
    return [name, paper_text, fmt(exact), fmt(a), fmt(v), ", ".join(errs) or "—"]


def _model_rows(g, A, B1):
    rows = []
    for i, name in enumerate(("b1", "b2")):
        v = g("value_gradient", "B1_hat", i)
        err = abs(v - B1[i]) / max(abs(b) for b in B1)
        rows.append([f"model B̂1: {name}", paper.FIG3_B, fmt(B1[i]) + " (B.1)", "—", fmt(v),
                     f"VG {pct(err)} (of ‖B1‖∞)"])
    for i, j in ((0, 0), (0, 1), (1, 0), (1, 1)):
        exact, v = A[i][j], g("value_gradient", "A_hat", i, j)
        e = f"abs. error {fmt(abs(v - exact), 3)}"
        if abs(exact) >= 0.1:
            e += f" ({pct(rel(v, exact))})"
        rows.append([f"model Â: a{i + 1}{j + 1} (not in Fig. 3)", "not shown",
                     fmt(exact) + " (B.1)", "—", fmt(v), f"VG {e}"])
    return rows


def _norm_rows(g):
    gamma = g("gamma")

    def norm(x):
        return "unstable (no finite norm)" if x is None else fmt(x)

    hn = g("analytic", "hinf_norm_shifted")
    ha, hv = g("adc", "hinf_norm_shifted"), g("value_gradient", "hinf_norm_shifted")
    return [["γ* (smallest γ with a stabilising solution)",
             f"not reported; the paper uses γ = {fmt(gamma)}", fmt(g("analytic", "gamma_star")),
             "—", "—", "—"],
            ["game Riccati residual", "—", fmt(g("analytic", "residual")), "—", "—", "—"],
            [f"closed-loop H∞ norm, shifted (must be ≤ γ = {fmt(gamma)})", "not reported",
             norm(hn), norm(ha), norm(hv),
             ", ".join(f"{n} {pct(rel(x, hn))}" for n, x in (("ADC", ha), ("VG", hv))
                       if x is not None and hn is not None) or "—"],
            ["value offset c (rrl's addition, V = -x'Px + c)", paper.FIG3_OFFSET,
             "—", fmt(g("adc", "c")), fmt(g("value_gradient", "c")), "—"]]


def rows(ctx, exp_dir):
    summary, g = read(exp_dir)
    out = []
    for (i, j, name) in ((0, 0, "p11"), (0, 1, "p12"), (1, 1, "p22")):
        out.append(_compared(f"P: {name}", paper.FIG3_P, g("analytic", "P", i, j),
                             g("adc", "P", i, j), g("value_gradient", "P", i, j)))
    for key, what in (("K_u", "actor gain K_u"), ("K_w", "disturber gain K_w")):
        for i, state in enumerate(("θ", "θ̇")):
            out.append(_compared(f"{what}, {state}", paper.FIG3_K, g("analytic", key, i),
                                 g("adc", key, i), g("value_gradient", key, i)))
    A, B1 = tasks.linear_pendulum(**summary.get("parameters", {}))
    out += _model_rows(g, A, B1)
    for key in ("P", "K_u", "K_w"):
        out.append([f"max. rel. error over the entries of {key}", "—", "—",
                    pct(g("relative_errors", "adc", key)),
                    pct(g("relative_errors", "value_gradient", key)), "—"])
    return out + _norm_rows(g)


def notes(ctx, exp_dir):
    s, _ = read(exp_dir)
    lines = [f"Seed {s.get('seed')}, {s.get('trials')} trials per learner. Learned values are "
             f"averages of the iterates over the last {s.get('averaged_over_last_trials')} "
             "trials (the last-trial values are under `final` in `summary.json`). ADC = "
             "actor-disturber-critic (4.1.1); VG = value-gradient robust policy (4.1.2), whose "
             "gains follow from the learned P and B̂1 by (3.25), (3.26). Convention: "
             "V(x) = -x'Px + c, u = K_u x, w = K_w x.",
             ""]
    table = settings_rows({"linear_hinf": s}, "fig3", ctx.out)
    if table:
        lines += ["Learning settings:", "", md_table(["setting", "paper", "ours", ""], table), "",
                  "Deviations are deliberate (include/rrl/recipes/linear_case.h): with the paper's "
                  "τ_n = 0.02 s the correlated exploration noise biases the critic, and the offset "
                  "c absorbs the discounted cost of the exploration noise; run `linear_hinf "
                  "--tau-n 0.02 --no-offset` for the literal settings."]
    return lines


EXPERIMENT = Experiment(
    name="fig3", steps=[learn, plot], rows=rows, notes=notes,
    images=["fig3.png"],
    title="Fig. 3 — linear inverted pendulum: learned vs analytic H∞ controller (section 4.1)",
    columns=["quantity", "paper", "analytic (ours)", "learned ADC", "learned VG", "rel. error"],
    expected=(5.0, 2.0),  # measured: reproduce.py full 10m07s, --quick 18 s (commit e0cf2d6)
)
