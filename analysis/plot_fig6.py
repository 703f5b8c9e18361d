#!/usr/bin/python3
"""Draw Fig. 6 of Morimoto & Doya (2005): actor and disturber of the actor-disturber-critic.

    plot_fig6.py ADC_DIR [--png PATH]

ADC_DIR is a pendulum_swingup output folder of the scheme adc. Its surface.csv (controller 0
after the last trial, a grid over θ ∈ [-π, π], θ̇ ∈ [-2π, 2π]) gives the actor's control
u(θ, θ̇) and the disturber's disturbance w(θ, θ̇) (no exploration noise), drawn as heat maps on
symmetric diverging colour scales: (A) actor, (B) disturber. The scales end at the 99th
percentile of |u| and |w| (the colour bars are extended beyond). The regions of the statistics
(near upright, near the bottom) are outlined. Default PNG: fig6.png in the folder above
ADC_DIR. Also writes the statistics of the report (mean |u|, |w| near upright, near the bottom
and overall) as <PNG without .png>_stats.json.

Exit status: 0 success, 2 missing or malformed input (one-line message), 1 other failures.
"""

import argparse
import os
import sys

import numpy as np

import pendulum_common as pc
from plot_fig5 import outline_regions, set_state_axes

PROGRAM = "plot_fig6.py"


def draw(summary, surface, stats, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(13, 5.6))
    specs = (("u", "(A) actor: control $u(\\theta, \\dot\\theta)$", "u [N·m]"),
             ("w", "(B) disturber: disturbance $w(\\theta, \\dot\\theta)$", "w"))
    for ax, (key, title, unit) in zip(axes, specs):
        z = surface[key]
        lim = float(np.percentile(np.abs(z), 99)) or 1.0
        mesh = ax.pcolormesh(surface["theta"], surface["theta_dot"], z, cmap="RdBu_r",
                             vmin=-lim, vmax=lim, shading="gouraud")
        ax.contour(surface["theta"], surface["theta_dot"], z, levels=[0.0], colors="k",
                   linewidths=0.6, alpha=0.5)
        outline_regions(ax, color="0.25")
        ax.plot([0], [0], "k+", ms=10, mew=1.5)
        set_state_axes(ax)
        ax.set_title(title, fontsize=10.5, loc="left")
        ax.text(0.02, 0.02,
                f"mean |{key}|: upright {stats[f'{key}_abs_upright']:.2f}, "
                f"bottom {stats[f'{key}_abs_bottom']:.2f}, all {stats[f'{key}_abs_all']:.2f}\n"
                f"max |{key}| = {stats[f'{key}_abs_max']:.1f}",
                transform=ax.transAxes, fontsize=8.5, va="bottom",
                bbox=dict(boxstyle="round", fc="white", ec="0.7", alpha=0.85))
        fig.colorbar(mesh, ax=ax, label=f"{unit}  (scale ±99th percentile of |{key}|)",
                     extend="both", pad=0.02)
    seed = summary["per_controller"][0]["seed"]
    fig.suptitle("Fig. 6 reproduction: actor-disturber-critic, γ = "
                 f"{pc.gamma_text(summary)}, after {summary['trials']} trials (controller 0, "
                 f"seed {seed:g}); black line: 0; dashed boxes: regions of the statistics",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    pc.save_png(fig, png)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Draw Fig. 6 (actor and disturber of the "
                                     "actor-disturber-critic).")
    parser.add_argument("adc", metavar="ADC_DIR", help="pendulum_swingup output folder, adc")
    parser.add_argument("--png", metavar="PATH",
                        help="output PNG (default: fig6.png in the folder above ADC_DIR)")
    args = parser.parse_args(argv)

    def body():
        s = pc.read_summary(args.adc)
        if s["scheme"] != "adc":
            raise pc.InputError(f"{args.adc} holds scheme {s['scheme']}, expected adc")
        sf = pc.read_surface(args.adc)
        stats = pc.policy_stats(sf)
        png = args.png or os.path.join(os.path.dirname(os.path.abspath(args.adc)), "fig6.png")
        pc.check_png_folder(png)
        draw(s, sf, stats, png)
        pc.write_json(os.path.splitext(png)[0] + "_stats.json",
                      dict(stats, regions=pc.region_text(), folder=os.path.abspath(args.adc),
                           gamma=pc.gamma_text(s), controller=0,
                           seed=s["per_controller"][0]["seed"], trials=s["trials"]))
        print(png)
        return 0

    return pc.run_main(PROGRAM, body)


if __name__ == "__main__":
    sys.exit(main())
