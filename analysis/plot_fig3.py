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

import argparse
import csv
import json
import math
import os
import sys
import tempfile

# Exact input matrix of the linear pendulum, appendix B (B.1): B1 = (0, 1/(m l^2)).
# rrl's plant defaults are m = l = 1 (appendix A), hence B1 = (0, 1).
EXACT_B1 = (0.0, 1.0)

ADC_COLUMNS = ["trial", "p11", "p12", "p22", "c", "ku1", "ku2", "kw1", "kw2"]
VG_COLUMNS = ADC_COLUMNS + ["a11", "a12", "a21", "a22", "b1", "b2"]


class InputError(Exception):
    """A missing or malformed input file (exit code 2)."""


def read_csv(path, required):
    """Return {column: list of floats} of a CSV with the `required` columns."""
    if not os.path.isfile(path):
        raise InputError(f"missing file {path}")
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"cannot read {path}: {e}")
    if not rows:
        raise InputError(f"{path} is empty")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(f"{path} lacks column(s) {', '.join(missing)}")
    index = {c: header.index(c) for c in required}
    data = {c: [] for c in required}
    for line_no, row in enumerate(rows[1:], start=2):
        if not row or all(not cell.strip() for cell in row):
            continue
        if len(row) != len(header):
            raise InputError(f"{path}:{line_no}: {len(row)} fields, header has {len(header)}")
        for c, i in index.items():
            try:
                data[c].append(float(row[i]))
            except ValueError:
                raise InputError(f"{path}:{line_no}: column {c}: not a number: {row[i]!r}")
    n = len(data["trial"])
    if n < 2:
        raise InputError(f"{path} has {n} data row(s), need at least 2")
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
    """Return the exact P, K_u, K_w and some run facts from summary.json."""
    if not os.path.isfile(path):
        raise InputError(f"missing file {path}")
    try:
        with open(path) as f:
            s = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise InputError(f"cannot parse {path}: {e}")
    if not isinstance(s, dict) or not isinstance(s.get("analytic"), dict):
        raise InputError(f"{path} has no object 'analytic'")
    a = s["analytic"]
    for key in ("P", "K_u", "K_w"):
        if key not in a:
            raise InputError(f"{path}: analytic.{key} is missing")
    exact = {
        "P": _numbers(a["P"], (2, 2), "analytic.P", path),
        "K_u": _numbers(a["K_u"], (2,), "analytic.K_u", path),
        "K_w": _numbers(a["K_w"], (2,), "analytic.K_w", path),
    }
    facts = {k: s.get(k) for k in ("gamma", "trials", "seed")}
    return exact, facts


def save_atomically(fig, png):
    """Save `fig` as PNG to a temporary file next to `png`, then rename it into place."""
    folder = os.path.dirname(os.path.abspath(png))
    fd, tmp = tempfile.mkstemp(prefix=".fig3-", suffix=".png.tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=130)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, png)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def draw(adc, vg, exact, facts, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.ticker import FixedLocator, NullFormatter, ScalarFormatter

    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    P = exact["P"]
    exact_p = {"p11": P[0][0], "p12": P[0][1], "p22": P[1][1]}
    p_labels = {"p11": "$p_{11}$", "p12": "$p_{12}$", "p22": "$p_{22}$"}
    lw_learned, lw_exact = 1.2, 1.6

    def curve(ax, data, key, label, color, exact_value):
        # The exact value is drawn on top of the (noisy) learned curve so that it stays visible.
        ax.plot(data["trial"], data[key], "-", color=color, lw=lw_learned, alpha=0.8, zorder=2,
                label=f"{label}  (exact {exact_value:.4g})")
        ax.axhline(exact_value, color=color, ls="-.", lw=lw_exact, zorder=3)

    def finish(ax, title, ylabel, data, **legend):
        ax.set_title(title, fontsize=10.5, loc="left")
        ax.set_xlabel("trial")
        ax.set_ylabel(ylabel)
        ax.set_xlim(data["trial"][0], data["trial"][-1])
        ax.grid(True, which="major", alpha=0.3)
        handles, labels = ax.get_legend_handles_labels()
        handles.append(Line2D([], [], color="0.3", ls="-.", lw=lw_exact))
        labels.append("exact (dash-dot)")
        options = dict(fontsize=8.5, loc="best", framealpha=0.92)
        options.update(legend)
        ax.legend(handles, labels, **options).set_zorder(5)

    def p_panel(ax, data, title):
        for i, key in enumerate(("p11", "p12", "p22")):
            curve(ax, data, key, p_labels[key], colors[i], exact_p[key])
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

    fig, axes = plt.subplots(2, 2, figsize=(12.5, 9.0))
    (ax_a, ax_b), (ax_c, ax_d) = axes

    p_panel(ax_a, adc, "(A) estimated value function, actor-disturber-critic")

    gain_specs = [("ku1", "$K_{u,1}$ (actor, $\\theta$)", exact["K_u"][0]),
                  ("ku2", "$K_{u,2}$ (actor, $\\dot\\theta$)", exact["K_u"][1]),
                  ("kw1", "$K_{w,1}$ (disturber, $\\theta$)", exact["K_w"][0]),
                  ("kw2", "$K_{w,2}$ (disturber, $\\dot\\theta$)", exact["K_w"][1])]
    for i, (key, label, value) in enumerate(gain_specs):
        curve(ax_b, adc, key, label, colors[3 + i], value)
    gains = [v for k, _, _ in gain_specs for v in adc[k] if math.isfinite(v)]
    gains += [v for _, _, v in gain_specs]
    lo, hi = min(gains), max(gains)
    pad = 0.08 * (hi - lo if hi > lo else 1.0)
    # Free band below the curves for the legend, whatever the learning curves do.
    ax_b.set_ylim(lo - pad - 0.42 * (hi - lo), hi + pad)
    finish(ax_b, "(B) the actor ($u=K_u x$) and the disturber ($w=K_w x$)",
           "policy gain (actor $K_u$, disturber $K_w$)", adc,
           loc="lower center", ncol=2, fontsize=8)

    p_panel(ax_c, vg, "(C) estimated value function, value-gradient robust policy")

    b_specs = [("b1", "$\\hat b_1$", EXACT_B1[0]), ("b2", "$\\hat b_2$", EXACT_B1[1])]
    for i, (key, label, value) in enumerate(b_specs):
        curve(ax_d, vg, key, label, colors[i], value)
    bs = [v for k, _, _ in b_specs for v in vg[k] if math.isfinite(v)] + list(EXACT_B1)
    lo, hi = min(bs), max(bs)
    pad = 0.08 * (hi - lo if hi > lo else 1.0)
    ax_d.set_ylim(lo - pad, hi + 2.5 * pad)
    finish(ax_d, "(D) estimated dynamics model $\\hat B_1=(\\hat b_1,\\hat b_2)^\\top$",
           "model input-gain parameter $\\hat b_i$", vg,
           loc="center right", bbox_to_anchor=(1.0, 0.45))
    # The model converges within a few hundred trials: zoom on the beginning in an inset.
    t = vg["trial"]
    t_end = t[0] + max(0.02 * (t[-1] - t[0]), min(30.0, t[-1] - t[0]))
    n = max(2, sum(1 for x in t if x <= t_end))
    inset = ax_d.inset_axes([0.08, 0.2, 0.4, 0.5])
    for i, (key, _, value) in enumerate(b_specs):
        inset.plot(t[:n], vg[key][:n], "-", color=colors[i], lw=lw_learned, marker=".", ms=3,
                   zorder=2)
        inset.axhline(value, color=colors[i], ls="-.", lw=lw_exact, zorder=3)
    inset.set_xlim(t[0], t[n - 1])
    inset.set_ylim(lo - pad, hi + pad)
    inset.set_title(f"first {t[n - 1] - t[0]:g} trials", fontsize=8)
    inset.tick_params(labelsize=7.5)
    inset.grid(True, alpha=0.3)

    parts = ["Fig. 3 reproduction: linear inverted pendulum"]
    if facts.get("gamma") is not None:
        parts.append(f"$\\gamma$ = {facts['gamma']:g}")
    if facts.get("trials") is not None:
        parts.append(f"{facts['trials']} trials")
    if facts.get("seed") is not None:
        parts.append(f"seed {facts['seed']}")
    fig.suptitle(", ".join(parts) + "   (solid: learned, dash-dot: exact H$^\\infty$ solution)",
                 fontsize=11.5)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    save_atomically(fig, png)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Draw Fig. 3 (linear H-infinity learning) "
                                     "from the output folder of build/bin/linear_hinf.")
    parser.add_argument("dir", metavar="DIR", help="folder with adc.csv, value_gradient.csv, "
                        "summary.json")
    parser.add_argument("--png", metavar="PATH", help="output PNG (default DIR/fig3.png)")
    args = parser.parse_args(argv)
    try:
        if not os.path.isdir(args.dir):
            raise InputError(f"no such folder {args.dir}")
        adc = read_csv(os.path.join(args.dir, "adc.csv"), ADC_COLUMNS)
        vg = read_csv(os.path.join(args.dir, "value_gradient.csv"), VG_COLUMNS)
        exact, facts = read_summary(os.path.join(args.dir, "summary.json"))
        png = args.png or os.path.join(args.dir, "fig3.png")
        if not os.path.isdir(os.path.dirname(os.path.abspath(png))):
            raise InputError(f"folder of --png {png} does not exist")
        draw(adc, vg, exact, facts, png)
    except InputError as e:
        print(f"plot_fig3.py: error: {e}", file=sys.stderr)
        return 2
    except Exception as e:  # anything else: still one line, no traceback
        print(f"plot_fig3.py: error: {type(e).__name__}: {e}", file=sys.stderr)
        return 1
    print(png)
    return 0


if __name__ == "__main__":
    sys.exit(main())
