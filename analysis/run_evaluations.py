#!/usr/bin/python3
"""Run what plot_fig7.py, plot_fig8.py or plot_fig9.py read: the evaluate runs of Figs. 7 and 9,
the one evaluate_grid command of Fig. 8.

    run_evaluations.py fig7|fig8|fig9 ARGUMENTS OF THE PLOT SCRIPT [--jobs J]

reproduce.py runs them itself; this is for folders of your own (e.g. a cartpole_swingup run by
hand, or Fig. 8 with another --seed). It takes the plot script's arguments (the same folders,
--evaluate or, for Fig. 8, --evaluate-grid, --png, and for Fig. 8 --masses, --tests, --seed,
--grid, for Fig. 9 --tests, --seed), makes the same command lines the plot script reads the
results of, and runs them from the current folder. Figs. 7 and 9: J evaluate runs at once
(default: all cores), the output of all in <stem>_runs.log next to the PNG. Fig. 8: one
evaluate_grid command with --threads J (default: all cores) into the grid folder (an earlier
grid there replaced), its output in that folder's name + .log (default <stem>_grid.log). Then
run the plot script with the same arguments.

Exit status: 0 success, 2 missing or malformed input, 1 a run failed.
"""

import argparse
import os
import sys

import plot_fig7
import plot_fig8
import plot_fig9
from rrl_analysis import cli, evaluations
from rrl_analysis.runner import Failure, run_batch, run_command

PROGRAM = "run_evaluations.py"
FIGURES = {"fig7": plot_fig7, "fig8": plot_fig8, "fig9": plot_fig9}


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] not in FIGURES:
        print(f"usage: {PROGRAM} fig7|fig8|fig9 ARGUMENTS OF THE PLOT SCRIPT [--jobs J]",
              file=sys.stderr)
        return 2
    module = FIGURES[argv[0]]
    parser = argparse.ArgumentParser(prog=f"{PROGRAM} {argv[0]}",
                                     description=f"Run what plot_{argv[0]}.py reads.")
    module.arguments(parser)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="evaluate processes at once, for fig8 evaluate_grid's --threads "
                             "(default: all cores)")
    args = parser.parse_args(argv[1:])

    def show(message):
        print(message, flush=True)

    def commands():
        """A function that runs them (raising Failure)."""
        if module is plot_fig8:
            _, _, command, grid, _ = plot_fig8.grid_command(args, threads=max(1, args.jobs))
            return lambda: run_command(command, os.path.normpath(grid) + ".log", show,
                                       cwd=os.getcwd())
        _, runs, png = module.runs(args)
        runs = runs if isinstance(runs, list) else [r for part in runs for r in part]
        for folder in evaluations.folders(runs):
            os.makedirs(folder, exist_ok=True)
        return lambda: run_batch([r.argv for r in runs], [r.result for r in runs],
                                 cli.stem(png) + "_runs.log", show, max(1, args.jobs),
                                 cwd=os.getcwd())

    def body():
        run = commands()
        try:
            run()
        except Failure as e:
            print(f"{PROGRAM}: error: {e}", file=sys.stderr)
            return 1
        return 0

    return cli.run_main(PROGRAM, body)


if __name__ == "__main__":
    sys.exit(main())
