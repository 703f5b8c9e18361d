#!/usr/bin/python3
"""Draw Fig. 3 of Morimoto & Doya (2005) from the output of build/bin/linear_hinf.

    plot_fig3.py DIR [--png PATH]

Reads DIR/adc.csv, DIR/value_gradient.csv and DIR/summary.json and writes one PNG
(default DIR/fig3.png) with the four panels of the paper's Fig. 3:

  (A) value-function parameters p11, p12, p22 of the actor-disturber-critic,
  (B) the actor's (K_u) and the disturber's (K_w) gains of the actor-disturber-critic,
  (C) value-function parameters of the value-gradient robust policy,
  (D) the learned input matrix B1_hat = (b1, b2) of the value-gradient learner's model.

Learned parameters are solid lines, the exact values dash-dotted in the same colour.
Convention of rrl: V(x) = -x'Px + c, u = K_u x, w = K_w x.

Exit codes: 0 success, 2 missing or malformed input (one-line message, no traceback),
1 any other failure (e.g. the PNG cannot be written).
"""

import math
import os
import sys

from rrl_analysis import cli, tasks
from rrl_analysis.files import InputError, load_object, read_columns, save_figure

ADC_COLUMNS = ["trial", "p11", "p12", "p22", "c", "ku1", "ku2", "kw1", "kw2"]
VG_COLUMNS = ADC_COLUMNS + ["a11", "a12", "a21", "a22", "b1", "b2"]
P_LABELS = {"p11": "$p_{11}$", "p12": "$p_{12}$", "p22": "$p_{22}$"}
LW_LEARNED, LW_EXACT = 1.2, 1.6


def read_curves(path, columns):
    """{column: list of floats} of a learner's CSV (at least 2 rows, trials non-decreasing)."""
    data = {c: v.tolist() for c, v in read_columns(path, columns, min_rows=2).items()}
    trials = data["trial"]
    if not all(math.isfinite(t) for t in trials) or any(b < a for a, b in zip(trials, trials[1:])):
        raise InputError(f"{path}: column trial is not finite and non-decreasing")
    return data


def _numbers(value, shape, what, path):
    """Check that `value` is a list (of lists) of numbers of the given shape; return it."""
    def is_num(x):
        return isinstance(x, (int, float)) and not isinstance(x, bool)

    if len(shape) == 1:
        ok = isinstance(value, list) and len(value) == shape[0] and all(map(is_num, value))
    else:
        ok = (isinstance(value, list) and len(value) == shape[0]
              and all(isinstance(r, list) and len(r) == shape[1] and all(map(is_num, r))
                      for r in value))
    if not ok:
        raise InputError(f"{path}: {what} is not a {'x'.join(map(str, shape))} array of numbers")
    return value


def read_summary(path):
    """The exact P, K_u, K_w and B1 and some run facts from summary.json."""
    s = load_object(path)
    if not isinstance(s.get("analytic"), dict):
        raise InputError(f"{path} has no object 'analytic'")
    a = s["analytic"]
    for key in ("P", "K_u", "K_w"):
        if key not in a:
            raise InputError(f"{path}: analytic.{key} is missing")
    exact = {
        "P": _numbers(a["P"], (2, 2), "analytic.P", path),
        "K_u": _numbers(a["K_u"], (2,), "analytic.K_u", path),
        "K_w": _numbers(a["K_w"], (2,), "analytic.K_w", path),
        "B1": tasks.linear_pendulum(**s.get("parameters", {}))[1],
    }
    facts = {k: s.get(k) for k in ("gamma", "trials", "seed")}
    return exact, facts


def curve(ax, data, key, label, color, exact_value):
    # The exact value is drawn on top of the (noisy) learned curve so that it stays visible.
    ax.plot(data["trial"], data[key], "-", color=color, lw=LW_LEARNED, alpha=0.8, zorder=2,
            label=f"{label}  (exact {exact_value:.4g})")
    ax.axhline(exact_value, color=color, ls="-.", lw=LW_EXACT, zorder=3)


def finish(ax, title, ylabel, data, **legend):
    from matplotlib.lines import Line2D
    ax.set_title(title, fontsize=10.5, loc="left")
    ax.set_xlabel("trial")
    ax.set_ylabel(ylabel)
    ax.set_xlim(data["trial"][0], data["trial"][-1])
    ax.grid(True, which="major", alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    handles.append(Line2D([], [], color="0.3", ls="-.", lw=LW_EXACT))
    labels.append("exact (dash-dot)")
    options = dict(fontsize=8.5, loc="best", framealpha=0.92)
    options.update(legend)
    ax.legend(handles, labels, **options).set_zorder(5)


def p_panel(ax, data, title, P, colors):
    """(A), (C): the value-function parameters on a symmetric log scale."""
    from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter
    exact_p = {"p11": P[0][0], "p12": P[0][1], "p22": P[1][1]}
    for i, key in enumerate(("p11", "p12", "p22")):
        curve(ax, data, key, P_LABELS[key], colors[i], exact_p[key])
    # The entries span ~1 to ~100: a symmetric log scale keeps p22 (~9.5) readable and
    # still allows negative values should a learner pass through them.
    values = [v for k in ("p11", "p12", "p22") for v in data[k] if math.isfinite(v)]
    values += list(exact_p.values())
    top = max(200.0, 1.5 * max(values))
    bottom = min(0.0, 1.5 * min(values))
    ax.set_yscale("symlog", linthresh=1.0, linscale=0.5)
    ax.set_ylim(bottom, top)
    ticks = [t for t in (-100, -10, -1, 0, 1, 2, 5, 10, 20, 50, 100, 200) if bottom <= t <= top]
    ax.yaxis.set_major_locator(FixedLocator(ticks))
    ax.yaxis.set_major_formatter(ScalarFormatter())
    ax.yaxis.set_minor_formatter(NullFormatter())
    finish(ax, title, "value-function parameter $p_{ij}$\n($V=-x^\\top Px+c$, symlog scale)", data,
           loc="lower right")


def gain_panel(ax, adc, exact, colors):
    """(B): the actor's and the disturber's gains."""
    gain_specs = [("ku1", "$K_{u,1}$ (actor, $\\theta$)", exact["K_u"][0]),
                  ("ku2", "$K_{u,2}$ (actor, $\\dot\\theta$)", exact["K_u"][1]),
                  ("kw1", "$K_{w,1}$ (disturber, $\\theta$)", exact["K_w"][0]),
                  ("kw2", "$K_{w,2}$ (disturber, $\\dot\\theta$)", exact["K_w"][1])]
    for i, (key, label, value) in enumerate(gain_specs):
        curve(ax, adc, key, label, colors[3 + i], value)
    gains = [v for k, _, _ in gain_specs for v in adc[k] if math.isfinite(v)]
    gains += [v for _, _, v in gain_specs]
    lo, hi = min(gains), max(gains)
    pad = 0.08 * (hi - lo if hi > lo else 1.0)
    # Free band below the curves for the legend, whatever the learning curves do.
    ax.set_ylim(lo - pad - 0.42 * (hi - lo), hi + pad)
    finish(ax, "(B) the actor ($u=K_u x$) and the disturber ($w=K_w x$)",
           "policy gain (actor $K_u$, disturber $K_w$)", adc,
           loc="lower center", ncol=2, fontsize=8)


def model_panel(ax, vg, B1, colors):
    """(D): the learned input matrix, with an inset of the first trials."""
    b_specs = [("b1", "$\\hat b_1$", B1[0]), ("b2", "$\\hat b_2$", B1[1])]
    for i, (key, label, value) in enumerate(b_specs):
        curve(ax, vg, key, label, colors[i], value)
    bs = [v for k, _, _ in b_specs for v in vg[k] if math.isfinite(v)] + list(B1)
    lo, hi = min(bs), max(bs)
    pad = 0.08 * (hi - lo if hi > lo else 1.0)
    ax.set_ylim(lo - pad, hi + 2.5 * pad)
    finish(ax, "(D) estimated dynamics model $\\hat B_1=(\\hat b_1,\\hat b_2)^\\top$",
           "model input-gain parameter $\\hat b_i$", vg,
           loc="center right", bbox_to_anchor=(1.0, 0.45))
    # The model converges within a few hundred trials: zoom on the beginning in an inset.
    t = vg["trial"]
    t_end = t[0] + max(0.02 * (t[-1] - t[0]), min(30.0, t[-1] - t[0]))
    n = max(2, sum(1 for x in t if x <= t_end))
    inset = ax.inset_axes([0.08, 0.2, 0.4, 0.5])
    for i, (key, _, value) in enumerate(b_specs):
        inset.plot(t[:n], vg[key][:n], "-", color=colors[i], lw=LW_LEARNED, marker=".", ms=3,
                   zorder=2)
        inset.axhline(value, color=colors[i], ls="-.", lw=LW_EXACT, zorder=3)
    inset.set_xlim(t[0], t[n - 1])
    inset.set_ylim(lo - pad, hi + pad)
    inset.set_title(f"first {t[n - 1] - t[0]:g} trials", fontsize=8)
    inset.tick_params(labelsize=7.5)
    inset.grid(True, alpha=0.3)


def draw(adc, vg, exact, facts):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, axes = plt.subplots(2, 2, figsize=(12.5, 9.0))
    (ax_a, ax_b), (ax_c, ax_d) = axes
    p_panel(ax_a, adc, "(A) estimated value function, actor-disturber-critic", exact["P"], colors)
    gain_panel(ax_b, adc, exact, colors)
    p_panel(ax_c, vg, "(C) estimated value function, value-gradient robust policy", exact["P"],
            colors)
    model_panel(ax_d, vg, exact["B1"], colors)
    parts = ["Fig. 3 reproduction: linear inverted pendulum"]
    if facts.get("gamma") is not None:
        parts.append(f"$\\gamma$ = {facts['gamma']:g}")
    if facts.get("trials") is not None:
        parts.append(f"{facts['trials']} trials")
    if facts.get("seed") is not None:
        parts.append(f"seed {facts['seed']}")
    fig.suptitle(", ".join(parts) + "   (solid: learned, dash-dot: exact H$^\\infty$ solution)",
                 fontsize=11.5)
    return fig


@cli.script(__file__, __doc__,
            [("dir", dict(metavar="DIR",
                          help="folder with adc.csv, value_gradient.csv, summary.json"))],
            png="DIR/fig3.png")
def main(args):
    if not os.path.isdir(args.dir):
        raise InputError(f"no such folder {args.dir}")
    adc = read_curves(os.path.join(args.dir, "adc.csv"), ADC_COLUMNS)
    vg = read_curves(os.path.join(args.dir, "value_gradient.csv"), VG_COLUMNS)
    exact, facts = read_summary(os.path.join(args.dir, "summary.json"))
    png = cli.output_png(args.png, os.path.join(args.dir, "fig3.png"))
    save_figure(draw(adc, vg, exact, facts), png, dpi=130, tight=(0, 0, 1, 0.97))
    return png


if __name__ == "__main__":
    sys.exit(main())
