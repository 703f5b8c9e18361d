"""Figs. 8-9: the cart-pole swing-up (section 4.3): the registry entry (the learners, the
evaluate_grid command of Fig. 8, the evaluate runs of Fig. 9, the plots) and the report's rows
and notes."""

import os

from . import cartpole_runs, evaluations, paper, swingup
from .files import get, load_object
from .registry import Experiment, Learners, Step, scripts
from .report import md_table, settings_rows, then
from .runner import shown

SCHEMES = swingup.PAIR_SCHEMES
# cartpole_swingup's defaults (flags equal to them are left out) and the quick run's counts
LEARNERS = Learners("cartpole_swingup", SCHEMES, {"trials": 1000, "controllers": 10, "seed": 1},
                    {"trials": 100, "controllers": 2, "seed": 1})
TESTS = {"full": 100, "quick": 10}  # test trials per controller and pole mass (Fig. 8)
FIG8_SEED = 1                        # seed of the test starts (plot_fig8.py's default)
FIG8_GRID = "fig8_grid"              # evaluate_grid's output, next to fig8.png (plot_fig8.py's)
FIG9_TESTS, FIG9_SEED = 50, 1        # random starts on the Fig. 9 cart-pole (plot_fig9.py's)


def _pair(exp_dir):
    d = [shown(os.path.join(exp_dir, s)) for s in SCHEMES]
    return d, swingup.read_pair(d[0], d[1], cartpole_runs.TASK)


def fig8_tests(ctx):
    return TESTS["quick" if ctx.quick else "full"]


def evaluate_fig8(ctx, exp_dir, tests=None):
    """Fig. 8: one evaluate_grid command over all controllers and masses into EXP_DIR/fig8_grid
    (an earlier grid replaced); its output in evaluate_grid.log."""
    _, pair = _pair(exp_dir)
    return Step([cartpole_runs.fig8_command(
        ctx.program("evaluate_grid"), pair, shown(os.path.join(exp_dir, FIG8_GRID)),
        list(paper.FIG8_MASSES), tests or fig8_tests(ctx), FIG8_SEED)])


def evaluate_fig9(ctx, exp_dir):
    _, pair = _pair(exp_dir)
    traces, random = cartpole_runs.fig9_runs(ctx.program("evaluate"), pair,
                                             shown(os.path.join(exp_dir, "fig9")), FIG9_TESTS,
                                             FIG9_SEED)
    return evaluations.step(traces + random, "evaluate-fig9")


def plot(ctx, exp_dir, tests=None):
    d = [shown(os.path.join(exp_dir, s)) for s in SCHEMES]
    tests = tests or fig8_tests(ctx)
    tests_arg = [] if tests == TESTS["full"] else ["--tests", str(tests)]
    return scripts(["plot_fig8.py"] + d + ["--evaluate-grid", ctx.program("evaluate_grid")]
                   + tests_arg + ["--png", shown(os.path.join(exp_dir, "fig8.png"))],
                   ["plot_fig9.py"] + d + ["--evaluate", ctx.program("evaluate")]
                   + ["--png", shown(os.path.join(exp_dir, "fig9.png"))])


# --- the report ----------------------------------------------------------------------------


def regenerate(ctx, exp_dir, figure):
    """The runs, the figure's evaluations (Fig. 8's evaluate_grid command, Fig. 9's evaluate
    runs) and its plot, as they made this folder."""
    parts = [LEARNERS.made(ctx, exp_dir, scheme) for scheme in SCHEMES]
    tests = get(load_object(os.path.join(exp_dir, "fig8_rates.json")), "tests",
                where="fig8_rates.json")
    if figure == "fig8":
        parts += evaluate_fig8(ctx, exp_dir, tests).commands
    else:
        runs = evaluate_fig9(ctx, exp_dir)
        parts.append(f"the {len(runs.commands)} runs of `{ctx.program('evaluate')}` for "
                     "Fig. 9 (listed at the end of this section)")
    parts += [a for a in plot(ctx, exp_dir, tests).commands
              if os.path.basename(a[1]) == f"plot_{figure}.py"]
    return then(parts)


def fig8_rows(ctx, exp_dir):
    f8 = load_object(os.path.join(exp_dir, "fig8_rates.json"))
    where = shown(os.path.join(exp_dir, "fig8_rates.json"))
    st = get(f8, "schemes", where=where)
    r, n = st["vg-robust"], st["vg-standard"]
    seeds = (f"robust: {r['controllers']} controllers ({r['seeds']}); standard: "
             f"{n['controllers']} ({n['seeds']}); {f8['tests']} tests each from θ(0) ~ U(-π, π), "
             f"test seed {f8['seed']}, after {f8['trials']} trials")
    regen = regenerate(ctx, exp_dir, "fig8")

    def spread(x, k):
        return (f"{100 * x['mean'][k]:.1f} % ({100 * min(y[k] for y in x['rates']):.0f}-"
                f"{100 * max(y[k] for y in x['rates']):.0f})")

    rows = []
    for k, m in enumerate(get(f8, "masses", where=where)):
        ahead = "robust ≥ standard" if r["mean"][k] >= n["mean"][k] else "**robust < standard**"
        rows.append(["8", f"success rate at m_p = {m:g} kg (mean over controllers; range)",
                     paper.FIG8_PRINTED.get(round(m, 2), paper.FIG8_OTHER),
                     f"robust {spread(r, k)}, standard {spread(n, k)}: {ahead}", seeds, regen])
    c = f8["checks"]
    target = ["robust ≥ standard at every mass: "
              + ("met" if c["robust_at_least_standard_everywhere"] else "not met")]
    if "robust_at_0.35" in c:
        target.append(f"robust ≥ 70 % at 0.35 kg: {100 * c['robust_at_0.35']:.1f} %, "
                      + ("met" if c["robust_at_least_70_percent_at_0.35"] else "not met"))
    rows.append(["8", "targets (issue 6)", paper.FIG8_TARGETS, "; ".join(target), seeds, regen])
    return rows


def fig9_rows(ctx, exp_dir):
    f9 = load_object(os.path.join(exp_dir, "fig9_pairs.json"))
    where = shown(os.path.join(exp_dir, "fig9_pairs.json"))
    c9 = get(f9, "counts", where=where)
    k0 = get(f9, "shown_pair", where=where)
    p0 = get(f9, "pairs", k0, where=where)
    bp = get(c9, "bottom_poles", where=where)
    rs = get(c9, "random_starts", where=where)
    pairs = f"pairs controller-k of both folders, k = 0..{c9['pairs'] - 1}"
    regen = regenerate(ctx, exp_dir, "fig9")

    def growth(scheme):
        g = bp[scheme]["swing_growth"]
        return (f"{scheme.split('-')[1]} {bp[scheme]['swing_growth_mean']:.2f}/s "
                f"({min(g):.2f} to {max(g):.2f}; {bp[scheme]['pumping']} of {len(g)} pump)")

    def spread(x):
        return f"{100 * x['mean']:.0f} % ({100 * min(x['rates']):.0f}-{100 * max(x['rates']):.0f})"

    return [["9", "m_p = 0.35 kg, μ_p = 0.005, m_c = 1.5 kg, θ(0) = π: pairs in which robust "
             "succeeds and standard fails", paper.FIG9_PAIR,
             f"{c9['robust_only']} of {c9['pairs']} (robust {c9['vg-robust_success']}, "
             f"standard {c9['vg-standard_success']} successes); pair {k0} drawn: t_up robust "
             f"{p0['vg-robust']['t_up']:.2f} s, standard {p0['vg-standard']['t_up']:.2f} s",
             pairs, regen],
            ["9", "the same cart-pole at rest at θ = π: growth rate of the swing under the "
             "greedy closed loop (real part of its poles, evaluate --linearize)", "not reported",
             f"{growth('vg-robust')}, {growth('vg-standard')}", pairs, regen],
            ["9", "the same cart-pole from random starts θ(0) ~ U(-π, π): success rate "
             "(mean over controllers; range)", "not reported",
             f"robust {spread(rs['vg-robust'])}, standard {spread(rs['vg-standard'])}",
             f"all controllers of both folders; {rs['tests']} starts each, seed {rs['seed']}",
             regen]]


def rows(ctx, exp_dir):
    return fig8_rows(ctx, exp_dir) + fig9_rows(ctx, exp_dir)


WHY = [
    "η = 100, not 20: with our basis widths (the grid spacing; the paper gives none) the "
    "4-D critic's mean |φ|² is 0.029 against the pendulum's 0.162, so a TD step moves V "
    "about 3× less than the pendulum's η = 10 does. With η = 20 the learners do not swing up "
    "within 1000 trials (the cart runs into the track ends); ctest "
    "`NGnet.CartPoleCriticHasLessFeatureEnergyThanThePendulums` checks the numbers.",
    "σ_w = 0.5, not 2, and the reward charges the greedy actions, not their noise (both "
    "learners, as for the pendulum): with the noise on the action σ_w = 2 is twice w1^max, "
    "and its credit Ω(w) > 0 lifts V near upright above 0. Over σ_w = 0, 0.5, 1, 2 the "
    "robust controllers did best with 0.5.",
    "The learning curves of the robust learner (vg-robust/learning_curves.csv) are t_up "
    "under its own worst-case disturber and exploration noise, so they stay low (a few "
    "seconds) although the greedy controller, tested without disturbance as in Fig. 8, swings "
    "up. The paper shows no cart-pole learning curve.",
    "The paper's Fig. 8 is a plot; only its two values at 0.35 kg are printed, so the other "
    "masses are compared by shape only.",
    "At the training mass the robust controllers swing up fewer starts than the standard "
    "ones. What fails is mostly the arrival at the top after a swing (from tilted rests of "
    "0.3-1.5 rad they arrive with the cart fast and lose the pole); at rest upright both "
    "kinds balance alike. 2000 learning trials narrow the gap (88 % against 97 % at 0.10 kg, "
    "docs/CARTPOLE.md) but do not close it. From 0.20 kg on the robust ones are far ahead.",
    "Fig. 9 starts at rest exactly at the bottom, θ(0) = π, an equilibrium where V is flat "
    "(V ≈ -0.99, the reward -1 held for ever with τ = 1). The closed loop's poles there "
    "(row above) show how slowly the greedy controllers pump the swing; the robust ones "
    "also let the cart drift to the track end. On the changed cart-pole our controllers of "
    "both kinds fail from there (and mostly from nearby starts: from θ(0) = π - 0.2 one "
    "robust and no standard controller of 10 succeeds). From random starts the robust ones "
    "swing the Fig. 9 cart-pole up far more often than the standard ones (last row).",
]


def notes(ctx, exp_dir):
    s = load_object(os.path.join(exp_dir, "vg-robust", "summary.json"))
    table = settings_rows({"vg-robust": s}, "cartpole", ctx.out)
    return (["Learning settings of the robust learner (the standard one differs only in σ_w, "
             "which it does not use):", "", md_table(["setting", "paper", "ours", ""], table), "",
             "**Where ours differs from the paper, and why** "
             "(include/rrl/recipes/cart_pole_swing_up.h, `default_settings`; docs/DEVIATIONS.md "
             "and docs/CARTPOLE.md have the runs):", ""]
            + [f"- {d}" for d in WHY])


EXPERIMENT = Experiment(
    name="cartpole", steps=[LEARNERS.step, evaluate_fig8, evaluate_fig9, plot], rows=rows, notes=notes,
    images=["fig8.png", "fig9.png"],
    title="Figs. 8-9 — cart-pole swing-up: success rate against pole mass, and a changed "
          "cart-pole (section 4.3)",
    columns=["fig.", "quantity", "paper", "ours", "controllers (seeds)",
             "regenerate (from the repository root)"],
    expected=(316.0, 6.0),  # measured: 5m16s at fd10cfe (clean clone)
)
