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

import argparse
import math
import os
import sys

import numpy as np

import pendulum_common as pc

PROGRAM = "plot_fig5.py"


def outline_regions(ax, color="white"):
    """Dashed rectangles around the 'upright' and 'bottom' regions of the statistics."""
    from matplotlib.patches import Rectangle
    t, s = pc.UPRIGHT_THETA, pc.SLOW_THETA_DOT
    b = pc.BOTTOM_THETA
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


def draw(runs, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    vmin = min(r["surface"]["V"].min() for r in runs)
    vmax = max(r["surface"]["V"].max() for r in runs)
    levels = np.linspace(vmin, vmax, 13)
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.6))
    for ax, r, letter in zip(axes, runs, "AB"):
        sf, st = r["surface"], r["stats"]
        mesh = ax.pcolormesh(sf["theta"], sf["theta_dot"], sf["V"], cmap="viridis",
                             vmin=vmin, vmax=vmax, shading="gouraud")
        ax.contour(sf["theta"], sf["theta_dot"], sf["V"], levels=levels, colors="k",
                   linewidths=0.5, alpha=0.6)
        outline_regions(ax)
        ax.plot([0], [0], "w+", ms=10, mew=1.5)
        set_state_axes(ax)
        name = "robust RL" if r["summary"]["scheme"] == "vg-robust" else "standard RL"
        ax.set_title(f"({letter}) value-gradient {name}, γ = {pc.gamma_text(r['summary'])}: "
                     r"$V(\theta, \dot\theta)$", fontsize=10.5, loc="left")
        ax.text(0.02, 0.02,
                f"V(0,0) = {st['V_upright']:.3f},  V(π,0) = {st['V_bottom']:.3f}\n"
                r"mean $|\partial V/\partial\theta|$: " f"upright {st['dVdtheta_upright']:.2f}, "
                f"bottom {st['dVdtheta_bottom']:.2f}",
                transform=ax.transAxes, fontsize=8.5, va="bottom",
                bbox=dict(boxstyle="round", fc="white", ec="0.7", alpha=0.85))
        fig.colorbar(mesh, ax=ax, label="V (shared scale)", pad=0.02)
    seeds = runs[0]["summary"]["per_controller"][0]["seed"]
    fig.suptitle("Fig. 5 reproduction: value functions after "
                 f"{runs[0]['summary']['trials']} trials (controller 0, seed {seeds:g}); "
                 r"dashed boxes: regions of the $|\partial V/\partial\theta|$ statistics", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    pc.save_png(fig, png)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Draw Fig. 5 (value functions of the robust and "
                                     "the standard value-gradient learner).")
    parser.add_argument("robust", metavar="ROBUST_DIR", help="pendulum_swingup folder, vg-robust")
    parser.add_argument("standard", metavar="STANDARD_DIR",
                        help="pendulum_swingup folder, vg-standard")
    parser.add_argument("--png", metavar="PATH",
                        help="output PNG (default: fig5.png in the folder above ROBUST_DIR)")
    args = parser.parse_args(argv)

    def body():
        runs = []
        for d, want in ((args.robust, "vg-robust"), (args.standard, "vg-standard")):
            s = pc.read_summary(d)
            if s["scheme"] != want:
                raise pc.InputError(f"{d} holds scheme {s['scheme']}, expected {want}")
            sf = pc.read_surface(d)
            runs.append({"dir": d, "summary": s, "surface": sf, "stats": pc.value_stats(sf)})
        png = args.png or os.path.join(os.path.dirname(os.path.abspath(args.robust)), "fig5.png")
        pc.check_png_folder(png)
        draw(runs, png)
        out = {"regions": pc.region_text()}
        for r in runs:
            out[r["summary"]["scheme"]] = dict(
                r["stats"], folder=os.path.abspath(r["dir"]), gamma=pc.gamma_text(r["summary"]),
                controller=0, seed=r["summary"]["per_controller"][0]["seed"],
                trials=r["summary"]["trials"])
        pc.write_json(os.path.splitext(png)[0] + "_stats.json", out)
        print(png)
        return 0

    return pc.run_main(PROGRAM, body)


if __name__ == "__main__":
    sys.exit(main())
