#!/usr/bin/python3
"""Draw Fig. 5 of Morimoto & Doya (2005): the value functions of the value-gradient learners.

    plot_fig5.py ROBUST_DIR STANDARD_DIR [--png PATH]

ROBUST_DIR and STANDARD_DIR are pendulum_swingup output folders of the schemes vg-robust and
vg-standard. Their surface.csv (controller 0 after the last trial, a grid over θ ∈ [-π, π],
θ̇ ∈ [-2π, 2π]) gives V(θ, θ̇), drawn as heat maps with contour lines on one shared colour
scale: (A) robust, (B) standard. The regions of the statistics (near upright, near the bottom)
are outlined. Default PNG: fig5.png in the folder above ROBUST_DIR. Also writes the statistics
of the report (V at (0, 0) and (π, 0), mean |∂V/∂θ| near upright and near the bottom) as
<PNG without .png>_stats.json.

Exit status: 0 success, 2 missing or malformed input (one-line message), 1 other failures.
"""

import math
import sys

import numpy as np

from rrl_analysis import cli, swingup as sw
from rrl_analysis.files import save_figure, write_json



def outline_regions(ax, color="white"):
    """Dashed rectangles around the 'upright' and 'bottom' regions of the statistics."""
    from matplotlib.patches import Rectangle
    t, s = sw.UPRIGHT_THETA, sw.SLOW_THETA_DOT
    b = sw.BOTTOM_THETA
    style = dict(fill=False, ec=color, ls="--", lw=1.1)
    ax.add_patch(Rectangle((-t, -s), 2 * t, 2 * s, **style))
    ax.add_patch(Rectangle((b, -s), math.pi - b, 2 * s, **style))
    ax.add_patch(Rectangle((-math.pi, -s), math.pi - b, 2 * s, **style))


def set_state_axes(ax):
    ax.set_xlabel(r"$\theta$ [rad]  (0: upright, $\pm\pi$: bottom)")
    ax.set_ylabel(r"$\dot\theta$ [rad/s]")
    ax.set_xticks([-math.pi, -math.pi / 2, 0, math.pi / 2, math.pi])
    ax.set_xticklabels(["-π", "-π/2", "0", "π/2", "π"])
    ax.set_yticks([-2 * math.pi, -math.pi, 0, math.pi, 2 * math.pi])
    ax.set_yticklabels(["-2π", "-π", "0", "π", "2π"])


def state_map(fig, ax, surface, z, title, text, mesh, contour, marked, colorbar):
    """A heat map of z(θ, θ̇) with contour lines, the regions of the statistics, the upright
    state marked, a text box and a colour bar (also Fig. 6)."""
    m = ax.pcolormesh(surface["theta"], surface["theta_dot"], z, shading="gouraud", **mesh)
    ax.contour(surface["theta"], surface["theta_dot"], z, **contour)
    outline_regions(ax, color=marked[0])
    ax.plot([0], [0], marked[1], ms=10, mew=1.5)
    set_state_axes(ax)
    ax.set_title(title, fontsize=10.5, loc="left")
    ax.text(0.02, 0.02, text, transform=ax.transAxes, fontsize=8.5, va="bottom",
            bbox=dict(boxstyle="round", fc="white", ec="0.7", alpha=0.85))
    fig.colorbar(m, ax=ax, pad=0.02, **colorbar)


def draw(runs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    vmin = min(r["surface"]["V"].min() for r in runs)
    vmax = max(r["surface"]["V"].max() for r in runs)
    levels = np.linspace(vmin, vmax, 13)
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.6))
    for ax, r, letter in zip(axes, runs, "AB"):
        sf, st = r["surface"], r["stats"]
        name = "robust RL" if r["summary"]["scheme"] == "vg-robust" else "standard RL"
        state_map(fig, ax, sf, sf["V"],
                  f"({letter}) value-gradient {name}, γ = {sw.gamma_text(r['summary'])}: "
                  r"$V(\theta, \dot\theta)$",
                  f"V(0,0) = {st['V_upright']:.3f},  V(π,0) = {st['V_bottom']:.3f}\n"
                  r"mean $|\partial V/\partial\theta|$: " f"upright {st['dVdtheta_upright']:.2f}, "
                  f"bottom {st['dVdtheta_bottom']:.2f}",
                  dict(cmap="viridis", vmin=vmin, vmax=vmax),
                  dict(levels=levels, colors="k", linewidths=0.5, alpha=0.6), ("white", "w+"),
                  dict(label="V (shared scale)"))
    seeds = runs[0]["summary"]["per_controller"][0]["seed"]
    fig.suptitle("Fig. 5 reproduction: value functions after "
                 f"{runs[0]['summary']['trials']} trials (controller 0, seed {seeds:g}); "
                 r"dashed boxes: regions of the $|\partial V/\partial\theta|$ statistics", fontsize=11)
    return fig


@cli.script(__file__, __doc__,
            [("robust", dict(metavar="ROBUST_DIR", help="pendulum_swingup folder, vg-robust")),
             ("standard", dict(metavar="STANDARD_DIR",
                               help="pendulum_swingup folder, vg-standard"))],
            png="fig5.png in the folder above ROBUST_DIR")
def main(args):
    runs = []
    for d, want in ((args.robust, "vg-robust"), (args.standard, "vg-standard")):
        s = sw.read_summary(d, want)
        sf = sw.read_surface(d)
        runs.append({"dir": d, "summary": s, "surface": sf, "stats": sw.value_stats(sf)})
    png = cli.output_png(args.png, cli.above(args.robust, "fig5.png"))
    save_figure(draw(runs), png, tight=(0, 0, 1, 0.95))
    out = {"regions": sw.region_text()}
    for r in runs:
        out[r["summary"]["scheme"]] = dict(r["stats"], **sw.surface_facts(r["summary"], r["dir"]))
    write_json(cli.stem(png) + "_stats.json", out)
    return png


if __name__ == "__main__":
    sys.exit(main())
