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

import sys

import numpy as np

from rrl_analysis import cli, swingup as sw
from rrl_analysis.files import save_figure, write_json
from plot_fig5 import state_map



def draw(summary, surface, stats):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(13, 5.6))
    specs = (("u", "(A) actor: control $u(\\theta, \\dot\\theta)$", "u [N·m]"),
             ("w", "(B) disturber: disturbance $w(\\theta, \\dot\\theta)$", "w"))
    for ax, (key, title, unit) in zip(axes, specs):
        z = surface[key]
        lim = float(np.percentile(np.abs(z), 99)) or 1.0
        state_map(fig, ax, surface, z, title,
                  f"mean |{key}|: upright {stats[f'{key}_abs_upright']:.2f}, "
                  f"bottom {stats[f'{key}_abs_bottom']:.2f}, all {stats[f'{key}_abs_all']:.2f}\n"
                  f"max |{key}| = {stats[f'{key}_abs_max']:.1f}",
                  dict(cmap="RdBu_r", vmin=-lim, vmax=lim),
                  dict(levels=[0.0], colors="k", linewidths=0.6, alpha=0.5), ("0.25", "k+"),
                  dict(label=f"{unit}  (scale ±99th percentile of |{key}|)", extend="both"))
    seed = summary["per_controller"][0]["seed"]
    fig.suptitle("Fig. 6 reproduction: actor-disturber-critic, γ = "
                 f"{sw.gamma_text(summary)}, after {summary['trials']} trials (controller 0, "
                 f"seed {seed:g}); black line: 0; dashed boxes: regions of the statistics",
                 fontsize=11)
    return fig


@cli.script(__file__, __doc__,
            [("adc", dict(metavar="ADC_DIR", help="pendulum_swingup output folder, adc"))],
            png="fig6.png in the folder above ADC_DIR")
def main(args):
    s = sw.read_summary(args.adc, "adc")
    sf = sw.read_surface(args.adc)
    stats = sw.policy_stats(sf)
    png = cli.output_png(args.png, cli.above(args.adc, "fig6.png"))
    save_figure(draw(s, sf, stats), png, tight=(0, 0, 1, 0.95))
    write_json(cli.stem(png) + "_stats.json",
               dict(stats, regions=sw.region_text(), **sw.surface_facts(s, args.adc)))
    return png


if __name__ == "__main__":
    sys.exit(main())
