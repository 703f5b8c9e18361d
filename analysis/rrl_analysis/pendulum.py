"""Figs. 4-7: the nonlinear pendulum swing-up (section 4.2): the registry entry (the learners,
Fig. 7's evaluate runs, the plots) and the report's rows and notes. The rows are read from the
JSON files the plot scripts write, so that the report and the figures show the same numbers."""

import math
import os

from . import paper, pendulum_fig7, swingup
from .files import get, load_object
from .registry import Experiment, Learners, scripts
from .report import bullets, fmt, md_table, settings_rows, then
from .runner import shown

SCHEMES = swingup.SCHEMES
NAMES = swingup.SCHEME_NAMES
# pendulum_swingup's defaults (flags equal to them are left out) and the quick run's counts
LEARNERS = Learners("pendulum_swingup", SCHEMES, {"trials": 1000, "controllers": 10, "seed": 1},
                    {"trials": 200, "controllers": 2, "seed": 1})


def folders(exp_dir):
    return {s: shown(os.path.join(exp_dir, s)) for s in SCHEMES}


def evaluate_fig7(ctx, exp_dir):
    d = folders(exp_dir)
    pair = swingup.read_pair(d["vg-robust"], d["vg-standard"])
    runs = pendulum_fig7.fig7_runs(ctx.program("evaluate"), pair,
                                   shown(os.path.join(exp_dir, "fig7")))
    return pendulum_fig7.step(runs)


def plot(ctx, exp_dir):
    d = folders(exp_dir)

    def png(name):
        return ["--png", shown(os.path.join(exp_dir, name))]

    return scripts(["plot_fig4.py"] + [d[s] for s in SCHEMES] + png("fig4.png"),
                   ["plot_fig5.py", d["vg-robust"], d["vg-standard"]] + png("fig5.png"),
                   ["plot_fig6.py", d["adc"]] + png("fig6.png"),
                   ["plot_fig7.py", d["vg-robust"], d["vg-standard"], "--evaluate",
                    ctx.program("evaluate")] + png("fig7.png"))


# --- the report ----------------------------------------------------------------------------


def summary(exp_dir, scheme):
    path = os.path.join(exp_dir, scheme, "summary.json")
    return load_object(path), shown(path)


def stats(exp_dir, name):
    """A JSON file of the plot scripts, and its path as shown."""
    path = os.path.join(exp_dir, name)
    return load_object(path), shown(path)


def regenerate(ctx, exp_dir, schemes, plot_script):
    """The exact commands that regenerate a row: the runs, Fig. 7's evaluate runs, the plot."""
    parts = [LEARNERS.made(ctx, exp_dir, scheme) for scheme in schemes]
    if plot_script == "plot_fig7.py":
        n = len(evaluate_fig7(ctx, exp_dir).commands)
        parts.append(f"the {n} runs of `{ctx.program('evaluate')}` for Fig. 7 (listed at the "
                     "end of this section)")
    parts += [a for a in plot(ctx, exp_dir).commands if os.path.basename(a[1]) == plot_script]
    return then(parts)


def seeds(exp_dir, scheme, only_first=False):
    s, where = summary(exp_dir, scheme)
    seeds_ = [get(c, "seed", where=where) for c in get(s, "per_controller", where=where)]
    if only_first:
        return f"{scheme}: controller 0 (seed {seeds_[0]})"
    text = (f"seeds {seeds_[0]}-{seeds_[-1]}"
            if seeds_ == list(range(seeds_[0], seeds_[0] + len(seeds_)))
            else "seeds " + ", ".join(map(str, seeds_)))
    return f"{scheme}: {len(seeds_)} controllers ({text}), {get(s, 'trials', where=where)} trials"


def trial_text(t, trials):
    return f"never within {trials} trials" if t is None else f"trial {t}"


def slower_verdict(a, b):
    """Is the robust scheme (first trial above 10 s: a) slower than the standard one (b)?"""
    if a is None and b is None:
        return "undecided: neither mean curve exceeds 10 s"
    if b is None:
        return "no: only the robust one exceeds 10 s"
    return "yes" if a is None or a > b else "no"


def fig4_rows(ctx, exp_dir):
    f4, where = stats(exp_dir, "fig4_stats.json")
    st = {s: get(f4, "schemes", s, where=where) for s in SCHEMES}
    rows = []
    for s in SCHEMES:
        x, per = st[s], st[s]["per_controller_last_100"]
        rows.append([
            "4", f"{NAMES[s]} (γ = {x['gamma']}): mean t_up over the last {x['last_n']} trials; "
                 f"first trial at which the mean curve ({f4.get('window')}-trial moving "
                 "average) exceeds 10 s",
            paper.FIG4_LEARNS[s],
            f"{x['mean_last_100']:.2f} s (controllers {min(per):.1f}-{max(per):.1f} s); "
            f"{trial_text(x['first_above_smoothed'], x['trials'])} (unsmoothed mean: "
            f"{trial_text(x['first_above_raw'], x['trials'])})",
            seeds(exp_dir, s), regenerate(ctx, exp_dir, [s], "plot_fig4.py")])
    for robust, standard in (("adc", "ac"), ("vg-robust", "vg-standard")):
        a, b = st[robust]["first_above_smoothed"], st[standard]["first_above_smoothed"]
        rows.append([
            "4", f"robust slower than standard: {robust} vs {standard} (first trial > 10 s)",
            f"yes: {standard} learns faster than {robust}",
            f"{slower_verdict(a, b)}: {trial_text(a, st[robust]['trials'])} vs "
            f"{trial_text(b, st[standard]['trials'])}",
            f"{seeds(exp_dir, robust)}; {seeds(exp_dir, standard)}",
            regenerate(ctx, exp_dir, [robust, standard], "plot_fig4.py")])
    return rows


def fig5_rows(ctx, exp_dir):
    f5, where = stats(exp_dir, "fig5_stats.json")
    r, n = get(f5, "vg-robust", where=where), get(f5, "vg-standard", where=where)
    seeds5 = (f"{seeds(exp_dir, 'vg-robust', True)}; "
              f"{seeds(exp_dir, 'vg-standard', True)} (surface.csv)")
    regen = regenerate(ctx, exp_dir, ["vg-robust", "vg-standard"], "plot_fig5.py")
    ridge, slope = r["dVdtheta_upright"], r["dVdtheta_bottom"]
    return [["5", "V(0, 0) (upright) and V(π, 0) (bottom), robust vs standard",
             paper.FIG5_VALUES,
             f"robust {r['V_upright']:.3f} and {r['V_bottom']:.3f}; standard "
             f"{n['V_upright']:.3f} and {n['V_bottom']:.3f}", seeds5, regen],
            ["5", "ridge around upright: mean |∂V/∂θ| near (0, 0) (|θ| ≤ π/4, |θ̇| ≤ π/2), "
             "robust vs standard", paper.FIG5_RIDGE,
             f"robust {ridge:.2f}, standard {n['dVdtheta_upright']:.2f}: "
             f"{'sharper' if ridge > n['dVdtheta_upright'] else 'not sharper'}", seeds5, regen],
            ["5", "slope around the bottom: mean |∂V/∂θ| near (π, 0) (|θ| ≥ 3π/4, |θ̇| ≤ π/2), "
             "robust vs standard", paper.FIG5_SLOPE,
             f"robust {slope:.2f}, standard {n['dVdtheta_bottom']:.2f}: "
             f"{'smoother' if slope < n['dVdtheta_bottom'] else 'not smoother'}", seeds5, regen]]


def fig6_rows(ctx, exp_dir):
    f6, _ = stats(exp_dir, "fig6_stats.json")
    share = f6.get("w_share_upright")
    up, bot, avg = f6["w_abs_upright"], f6["w_abs_bottom"], f6["w_abs_all"]
    ours = f"{up:.2f} / {bot:.2f} / {avg:.2f}"
    if bot > 0 and avg > 0:
        ours += f" (upright/bottom {up / bot:.1f}, upright/grid {up / avg:.1f})"
    if share is not None:
        ours += f"; {100 * share:.0f} % of Σ|w| in {100 * f6['area_share_upright']:.0f} % of the grid"
    ours += (f"; max |w| {f6['w_abs_max']:.1f}: "
             + ("largest near upright" if up > bot and up > avg else "not largest near upright"))
    return [["6", "disturber: mean |w| near upright / near the bottom / over the whole grid",
             paper.FIG6_DISTURBER, ours, seeds(exp_dir, "adc", True) + " (surface.csv)",
             regenerate(ctx, exp_dir, ["adc"], "plot_fig6.py")]]


def fig7_rows(ctx, exp_dir):
    f7, where = stats(exp_dir, "fig7_pairs.json")
    c = get(f7, "counts", where=where)
    k0 = get(f7, "shown_pair", where=where)
    p0 = get(f7, "pairs", k0, where=where)
    pairs = c["pairs"]
    seeds7 = (f"{pairs} pairs: controller-k of vg-robust with controller-k of vg-standard, "
              f"k = 0..{pairs - 1} (seeds {', '.join(map(str, f7['seeds']['vg-robust']))})")
    regen = regenerate(ctx, exp_dir, ["vg-robust", "vg-standard"], "plot_fig7.py")

    def tup(cond):
        return (f"t_up robust {p0[cond]['vg-robust']['t_up']:.2f} s, standard "
                f"{p0[cond]['vg-standard']['t_up']:.2f} s")

    target = max(1, math.ceil(0.8 * pairs))
    return [["7", "m = 1.0, μ = 0.01 (the training pendulum), θ(0) = 5π/6: pairs in which "
             "both swing up (t_up > 5 s)", paper.FIG7_A,
             f"{c['A_both_succeed']} of {pairs} (robust {c['A_robust_success']}, standard "
             f"{c['A_standard_success']}); pair {k0}: {tup('A')}", seeds7, regen],
            ["7", "m = 3.0, μ = 0.5, θ(0) = 5π/6: pairs in which robust succeeds and "
             "standard fails", paper.FIG7_B,
             f"{c['B_robust_only']} of {pairs} (robust {c['B_robust_success']}, standard "
             f"{c['B_standard_success']} successes; target ≥ {target}: "
             f"{'met' if c['B_robust_only'] >= target else 'not met'}); pair {k0}: {tup('B')}",
             seeds7, regen]]


def rows(ctx, exp_dir):
    return (fig4_rows(ctx, exp_dir) + fig5_rows(ctx, exp_dir) + fig6_rows(ctx, exp_dir)
            + fig7_rows(ctx, exp_dir))


def learning_diffs(f4):
    """Quick run, diverged learners and weak schemes (Fig. 4)."""
    diffs = []
    trials = f4["adc"]["trials"]
    quick = trials < 1000
    if quick:
        diffs.append(f"This is a quick run ({trials} trials, {f4['adc']['controllers']} "
                     "controllers per scheme), not the paper's 1000 trials: its numbers are not "
                     "comparable with the paper.")
    for x in SCHEMES:
        for d in f4[x].get("diverged", []):
            diffs.append(f"{NAMES[x]}: the learner of seed {d['seed']} diverged (the "
                         f"state or the weights blew up) after {d['trials_learned']} trials; "
                         "it is left out of the curves and the means, which are over the "
                         f"other {f4[x]['controllers']} controllers.")
    for x in [] if quick else [x for x in SCHEMES if f4[x]["mean_last_100"] < 15.0]:
        per = f4[x]["per_controller_last_100"]
        good = sum(1 for v in per if v >= 15.0)
        diffs.append(f"{NAMES[x]}: mean t_up over the last 100 trials is only "
                     f"{f4[x]['mean_last_100']:.1f} s; {good} of {len(per)} controllers hold "
                     f"the pendulum up ≥ 15 s of 20 s (range {min(per):.1f}-{max(per):.1f} s). "
                     "The paper shows the curves only, so how far below its level this is "
                     "cannot be said exactly.")
    return diffs


def robust_late_text(c):
    n = c.get("B_robust_failed_but_up_at_end") or 0
    failures = c["pairs"] - c["B_robust_success"]
    if not n:
        return ""
    return (f" {n} of the {failures} robust failures {'is' if n == 1 else 'are'} up at the end "
            "of the 20 s trial: swung up, but too late for t_up > 5 s.")


def fig7_diffs(f7):
    c = f7["counts"]
    if c["B_robust_only"] >= c["pairs"]:
        return []
    fails = [p["pair"] for p in f7["pairs"]
             if not p["B"]["vg-robust"]["success"] or p["B"]["vg-standard"]["success"]]
    return [f"Fig. 7B: the robust controller succeeds and the standard one fails in "
            f"{c['B_robust_only']} of {c['pairs']} pairs, not in all; the pairs that "
            f"do not reproduce the paper's result: {', '.join(map(str, fails))}"
            + (f" (including pair {f7['shown_pair']}, the one drawn in the top row)"
               if f7["shown_pair"] in fails else "") + "." + robust_late_text(c)]


def fig6_diffs(f6):
    at = f6.get("w_abs_max_at")
    if not (at and abs(at[1]) >= 1.5 * math.pi):
        return []
    return [f"Fig. 6: the largest |w| of the disturber ({f6['w_abs_max']:.1f}) lies at "
            f"(θ, θ̇) = ({at[0]:.2f}, {at[1]:.2f}), at the edge of the grid, faster than "
            "the swing-ups of Fig. 7 go, where the NGnet is probably hardly "
            "trained; such values inflate the mean |w| over the whole grid."]


def value_diffs(r, s):
    """The robust V above 0 near upright, explained by the noise's credit γ² σ_w² (Fig. 5)."""
    settings = s.get("settings") or {}
    gamma, sigma_w, tau = s.get("gamma"), settings.get("sigma_w"), settings.get("tau")
    if not (r["V_max"] > 0 and settings.get("charge_noise", True)
            and all(isinstance(x, (int, float)) for x in (gamma, sigma_w, tau))):
        return []
    rate = gamma ** 2 * sigma_w ** 2
    return [f"The robust value function is positive near upright (V(0, 0) = "
            f"{r['V_upright']:.3f}, maximum {r['V_max']:.3f}), although the min-max "
            "value of the reward (cos θ - 1) - R u² + γ² w² cannot exceed 0 (w = 0 is "
            "open to the disturber). The likely cause: the critic is trained with the "
            "exploration noise on w, largest where V ≥ V1 (σ_w = "
            f"{fmt(sigma_w)}, stationary standard deviation), and the reward pays "
            f"γ² w²: γ² σ_w² = {fmt(gamma)}² · {fmt(sigma_w)}² = {rate:.3f} per "
            f"second, i.e. τ γ² σ_w² = {tau * rate:.3f} in V. The standard learner has "
            "no such term and its V(0, 0) is ≈ 0."]


def notes(ctx, exp_dir):
    s, _ = summary(exp_dir, "vg-robust")
    f4 = stats(exp_dir, "fig4_stats.json")[0]
    f7 = stats(exp_dir, "fig7_pairs.json")[0]
    lines = ["Figure 4: curves are trailing moving averages over "
             f"{f4.get('window')} trials; the band is the 25th-75th percentile over the "
             "controllers. Figures 5 and 6 show controller 0 of a run (surface.csv, a 61×61 "
             "grid); the statistics are over the grid points of the regions named in the table "
             "(θ wrapped to [-π, π]). Figure 7: greedy controllers (no noise, no disturber) run "
             "by `build/bin/evaluate`; traces and per-pair results in `fig7_traces/`, "
             "`fig7_pairs.csv`, `fig7_pairs.json`. ADC = actor-disturber-critic, AC = "
             "actor-critic, VG = value-gradient policy "
             f"(input gain: {s.get('input_gain')}).", ""]
    table = settings_rows({k: summary(exp_dir, k)[0] for k in SCHEMES}, "pendulum", ctx.out,
                          also_link=("tau_n",))
    if table:
        lines += ["Learning settings of the four schemes (from their summary.json):", "",
                  md_table(["setting", "paper (4.2.1)", "ours", ""], table), ""]
    quick = f4["schemes"]["adc"]["trials"] < 1000
    diffs = (learning_diffs(f4["schemes"]) + ([] if quick else fig7_diffs(f7))
             + fig6_diffs(stats(exp_dir, "fig6_stats.json")[0])
             + value_diffs(stats(exp_dir, "fig5_stats.json")[0]["vg-robust"], s))
    lines += ["**Where ours differs from the paper.** Everything not listed here agrees "
              "qualitatively with the paper's text (the paper prints no numbers for Figs. 4-7). "
              "The exploration noise is added to the action, not inside the output function "
              "(table above); the NGnet ranges (θ̇ ∈ [-2π, 2π], u ∈ [-10, 10] for the model) "
              "are ours, the paper gives only the numbers of bases."]
    return lines + ([""] + bullets(diffs) if diffs else [])


EXPERIMENT = Experiment(
    name="pendulum", steps=[LEARNERS.step, evaluate_fig7, plot], rows=rows, notes=notes,
    images=["fig4.png", "fig5.png", "fig6.png", "fig7.png"],
    title="Figs. 4-7 — nonlinear pendulum swing-up: learning curves, value functions, "
          "actor and disturber, robustness to a changed pendulum (section 4.2)",
    columns=["fig.", "quantity", "paper", "ours", "controllers (seeds)",
             "regenerate (from the repository root)"],
    expected=(46.0, 6.0),  # measured: reproduce.py full 10m07s, --quick 18 s (commit e0cf2d6)
)
