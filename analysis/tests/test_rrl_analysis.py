"""Unit tests of rrl_analysis (no programs run):

    /usr/bin/python3 -m unittest discover -s analysis/tests
"""

import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from rrl_analysis import (REPO, cartpole_runs, evaluations, files, maps, paper,  # noqa: E402
                          registry, report, runner, swingup)


class Settings(unittest.TestCase):
    def test_read_from_the_summaries(self):
        printed = {"eta": 10.0, "sigma_w": 1.5, "dt": None, "noise": "inside_output"}
        summaries = {
            "adc": {"settings": {"eta": 10.0, "sigma_w": 0.5, "dt": 0.01, "noise": "on_action"},
                    "printed_settings": printed},
            "ac": {"settings": {"eta": 10.0, "sigma_w": 1.5, "dt": 0.01, "noise": "on_action"},
                   "printed_settings": printed},
        }
        rows = {r[0]: r for r in report.settings_rows(summaries, "pendulum", REPO)}
        self.assertEqual(rows["eta"][1:], ["10", "10", ""])
        self.assertEqual(rows["sigma_w"][2], "adc 0.5, ac 1.5")
        self.assertEqual(rows["sigma_w"][3],
                         "**differs**; [DEVIATIONS.md#sigma_w](docs/DEVIATIONS.md#sigma_w)")
        self.assertEqual(rows["dt"][1], "not given")
        self.assertTrue(rows["dt"][3].startswith("[DEVIATIONS.md#dt]"))
        self.assertEqual(rows["noise"][1:3], ["inside_output", "on_action"])

    def test_a_summary_without_printed_settings_is_refused(self):
        summary = {"settings": {"eta": 100.0, "tau": 1.0}}
        with self.assertRaises(files.InputError):
            report.settings_rows({"vg-robust": summary}, "cartpole", REPO)
        summary["printed_settings"] = {"eta": 100.0, "tau": None}
        rows = report.settings_rows({"vg-robust": summary}, "cartpole", REPO)
        self.assertEqual([r[1] for r in rows], ["100", "not given"])
        self.assertEqual(rows[0][3], "")


class Files(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def test_atomic_writes_leave_no_temporary(self):
        files.write_json(self.path("x.json"), {"b": 1, "a": [1.5]})
        with open(self.path("x.json")) as f:
            self.assertEqual(f.read(), '{\n "a": [\n  1.5\n ],\n "b": 1\n}\n')
        with self.assertRaises(ValueError):
            files.write_json(self.path("x.json"), {"nan": float("nan")})
        self.assertEqual(os.listdir(self.dir.name), ["x.json"])

    def test_readers_fail_with_one_line(self):
        with open(self.path("bad.csv"), "w") as f:
            f.write("t,theta\n0,x\n")
        with self.assertRaisesRegex(files.InputError, r"bad.csv:2: not a number"):
            files.read_csv(self.path("bad.csv"), ["t"])
        with self.assertRaisesRegex(files.InputError, "missing file"):
            files.load_json(self.path("none.json"))

    def test_a_stale_result_is_refused(self):
        with open(self.path("controller-0.json"), "w") as f:
            f.write("{}")
        run = evaluations.make_run("evaluate", self.path("controller-0.json"), ["--tests", "5"],
                                   {"mp": 0.35}, self.path("r.json"), (0,), {"seed": 1},
                                   expect={"tests": 5})
        self.assertEqual(run.command(), f"evaluate --controller {self.path('controller-0.json')} "
                                        "--tests 5 --set mp=0.35")
        with self.assertRaisesRegex(files.InputError, "missing result"):
            evaluations.read(run, "make it")
        with open(self.path("r.json"), "w") as f:
            json.dump({"t_up": [1.0], "tests": 7, "parameters": {"mp": 0.35}}, f)
        with self.assertRaisesRegex(files.InputError, "tests 7, the command asks for 5"):
            evaluations.read(run, "make it")


class Fig8Grid(unittest.TestCase):
    """plot_fig8.py's reading of evaluate_grid's grid.json (made here as the program writes it:
    the controllers as given on its command line, relative to the folder it ran from)."""

    MASSES = list(paper.FIG8_MASSES)

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)
        self.folders = []
        for scheme, n in (("vg-robust", 2), ("vg-standard", 1)):
            folder = os.path.join(self.dir.name, scheme)
            os.mkdir(folder)
            per = [{"index": k, "seed": k + 1, "t_up": [0.0, 1.0], "failures": 0}
                   for k in range(n)]
            summary = {"task": cartpole_runs.TASK, "scheme": scheme, "trials": 2,
                       "controllers": n, "seed": 1, "per_controller": per,
                       "parameters": {"mp": 0.1}}
            with open(os.path.join(folder, "summary.json"), "w") as f:
                json.dump(summary, f)
            for k in range(n):
                with open(os.path.join(folder, f"controller-{k}.json"), "w") as f:
                    f.write("{}")
            self.folders.append(folder)
        self.pair = swingup.read_pair(*self.folders, cartpole_runs.TASK)
        self.grid = os.path.join(self.dir.name, "fig8_grid")

    def write_grid(self, masses=None, tests=10, seed=1, order=(0, 1, 2), extra=()):
        """grid.json of `evaluate_grid` run from the temporary folder with --out fig8_grid: the
        controllers `order` of the three, successes k + i (controller k, mass i) of `tests`."""
        masses = self.MASSES if masses is None else masses
        entries = [(scheme, c, os.path.relpath(path, self.dir.name))
                   for scheme, (_, files) in self.pair.items() for c, path in files]
        entries = [entries[k] for k in order]
        command = cartpole_runs.fig8_command("bin/evaluate_grid", {}, "fig8_grid", masses,
                                             tests, seed)
        command[2:2] = [file for _, _, file in entries] + list(extra)
        cells = [{"controller": k, "values": [m], "successes": k + i, "tests": tests,
                  "success_rate": (k + i) / tests, "failures": 0, "diverged": 0,
                  "mean_t_up": 1.0, "theta0": [0.0] * tests, "t_up": [1.0] * tests}
                 for k in range(len(entries)) for i, m in enumerate(masses)]
        grid = {"format": "rrl-evaluation-grid", "version": 1, "task": cartpole_runs.TASK,
                "controllers": [{"index": k, "file": file, "seed": c["seed"], "scheme": scheme,
                                 "parameters": {"mp": 0.1}}
                                for k, (scheme, c, file) in enumerate(entries)],
                "axes": [{"name": "mp", "values": masses}],
                "starts": {"tests": tests, "seed": seed},
                "duration": 20.0, "success_time": 5.0,
                "provenance": {"command_line": command}, "cells": cells}
        os.makedirs(self.grid, exist_ok=True)
        files.write_json(os.path.join(self.grid, "grid.json"), grid)

    def read(self, tests=10, seed=1, masses=None):
        masses = self.MASSES if masses is None else masses
        return cartpole_runs.read_fig8_grid(self.grid, self.pair, masses, tests, seed)

    def test_the_command_sets_the_masses_as_evaluate_does(self):
        argv = cartpole_runs.fig8_command("evaluate_grid", self.pair, "g", self.MASSES, 10, 1, 2)
        controllers = [path for _, (_, f) in self.pair.items() for _, path in f]
        self.assertEqual(argv, ["evaluate_grid", "--controller"] + controllers
                         + ["--grid", "mp=0.1,0.15,0.2,0.25,0.3,0.35", "--tests", "10",
                            "--seed", "1", "--out", "g", "--replace",
                            "--threads", "2"])
        for m, text in zip(self.MASSES, argv[argv.index("--grid") + 1][3:].split(",")):
            run = evaluations.make_run("evaluate", "c.json", [], {"mp": m}, "r.json", (), {})
            self.assertEqual(run.argv[-1], f"mp={text}")

    def test_a_matching_grid_gives_the_rates(self):
        self.write_grid()
        g = self.read()  # read from this process's folder, not the one the grid ran from
        stats, rows, checks = cartpole_runs.fig8_results(self.pair, g, self.MASSES, "the command")
        self.assertEqual(stats["vg-robust"]["rates"][1], [(1 + i) / 10 for i in range(6)])
        self.assertEqual(stats["vg-standard"]["rates"], [[(2 + i) / 10 for i in range(6)]])
        self.assertEqual(stats["vg-robust"]["commands"], ["the command"])
        self.assertEqual(rows[7], ["vg-robust", 2, "controller-1.json", 0.15, 2, 10, 0.2])
        self.assertEqual(rows[12], ["vg-standard", 1, "controller-0.json", 0.1, 2, 10, 0.2])
        self.assertFalse(checks["robust_at_least_standard_everywhere"])

    def test_plot_fig8_draws_the_grid(self):
        import plot_fig8
        self.write_grid(tests=10)
        png = os.path.join(self.dir.name, "fig8.png")
        self.assertEqual(plot_fig8.main(self.folders + ["--tests", "10", "--png", png]), 0)
        with open(os.path.join(self.dir.name, "fig8_rates.csv")) as f:
            lines = f.read().splitlines()
        self.assertEqual(lines[0], "scheme,controller_seed,controller,mp,successes,tests,"
                                   "success_rate")
        self.assertEqual(lines[1:3], ["vg-robust,1,controller-0.json,0.1,0,10,0.0",
                                      "vg-robust,1,controller-0.json,0.15,1,10,0.1"])
        self.assertEqual(len(lines), 1 + 3 * 6)
        record = files.load_object(os.path.join(self.dir.name, "fig8_rates.json"))
        self.assertEqual(record["masses"], self.MASSES)
        self.assertTrue(record["schemes"]["vg-robust"]["commands"][0].startswith(
            plot_fig8.cli.REPO))  # the default --evaluate-grid, build/bin/evaluate_grid
        self.assertEqual(plot_fig8.main(self.folders + ["--seed", "2", "--png", png]), 2)

    def test_a_stale_or_other_grid_is_refused(self):
        remedy = r"\): run reproduce.py --only cartpole, or analysis/run_evaluations.py fig8"
        with self.assertRaisesRegex(files.InputError, "missing .*grid.json .*run_evaluations"):
            self.read()
        cases = [({"seed": 2}, {}, "starts"), ({"tests": 20}, {}, "starts"),
                 ({"masses": [0.1, 0.35]}, {}, "axes"),
                 ({"order": (2, 0, 1)}, {}, "controller 0 is vg-standard"),
                 ({"order": (0, 1)}, {}, "2 controllers, the folders have 3"),
                 ({"extra": ["--set", "mu_p=0.01"]}, {}, "made with --set"),
                 ({}, {"seed": 7}, "starts"), ({}, {"masses": self.MASSES[:-1]}, "axes")]
        for made, asked, why in cases:
            with self.subTest(made=made, asked=asked):
                self.write_grid(**made)
                with self.assertRaisesRegex(files.InputError, why + ".*" + remedy):
                    self.read(**asked)
        self.write_grid()
        self.read()
        later = os.path.getmtime(os.path.join(self.grid, "grid.json")) + 10
        os.utime(os.path.join(self.folders[1], "controller-0.json"), (later, later))
        with self.assertRaisesRegex(files.InputError, "older than .*vg-standard.*" + remedy):
            self.read()


class Runner(unittest.TestCase):
    def test_log_names_tell_repeated_programs_apart(self):
        argvs = [["bin/p", "--scheme", "adc", "--out", "o/adc"],
                 ["bin/p", "--scheme", "ac", "--out", "o/ac"], ["bin/q"]]
        self.assertEqual(runner.log_names(argvs), ["p-adc.log", "p-ac.log", "q.log"])

    def test_shell_lines(self):
        self.assertEqual(runner.command_text(["a b", "c"], "o u t"), "'a b' c > 'o u t'")


class AngleGridStudy(unittest.TestCase):
    def test_bottom_rows_read_the_slope_and_the_poles(self):
        import angle_grid_study as study
        # Two cart-pole closed loops at the bottom: swing pair ±4j growing at 0.3 and -0.1,
        # cart modes 0.2 and -0.5; ∂V/∂θ (index 2) 0.5 and -0.1.
        loops = [{"value_gradient": [0.0, 0.0, 0.5, 0.0], "poles_real": [0.3, 0.3, 0.2, -1.0],
                  "poles_imag": [4.0, -4.0, 0.0, 0.0], "control": [0.5]},
                 {"value_gradient": [0.0, 0.0, -0.1, 0.0], "poles_real": [-0.1, -0.1, -0.5, -2.0],
                  "poles_imag": [4.2, -4.2, 0.0, 0.0], "control": [-1.5]}]
        rows = dict(study.bottom_rows({"vg-robust": loops, "vg-standard": loops[:1]}, 2, "c"))
        self.assertEqual(rows["c: ∂V/∂θ at rest at θ = π, vg-robust (mean (min to max))"],
                         "+0.200 (-0.100 to +0.500)")
        self.assertEqual(rows["c: swing growth [1/s] there, vg-robust (pumping: > 0)"],
                         "0.10 (-0.10 to 0.30); 1 of 2 pump")
        self.assertEqual(rows["c: fastest other mode [1/s], vg-robust (> 0: the cart drifts)"],
                         "-0.15 (-0.50 to 0.20)")
        self.assertEqual(rows["c: \\|∇V\\| there, vg-standard"], "0.500 (0.500 to 0.500)")
        u_row = "c: greedy u there [N or N·m], vg-robust (mean \\|u\\|; u's range)"
        self.assertEqual(rows[u_row], "1.00; -1.50 to +0.50")


class RobustnessMaps(unittest.TestCase):
    """plot_maps.py's reading of map.json and its statistics (a small map made here as
    robustness_search map writes it), and the maps experiment's commands."""

    X, Y = [0.5, 1.0, 2.0], [0.0, 0.25]

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)
        self.folder = os.path.join(self.dir.name, "pendulum_m_mu")
        os.mkdir(self.folder)

    @staticmethod
    def rate(g, x, y):
        """Group 0 (2 controllers) swings up to m = 1 everywhere and both at m = 2 without
        friction; group 1 (1 controller) only m = 0.5."""
        if g == 0:
            return 1.0 if x <= 1.0 else (1.0 if y == 0.0 else 0.5)
        return 1.0 if x <= 0.5 else 0.0

    def map_json(self, boundary=True):
        sizes = (2, 1)
        points = [{"group": g, "x": x, "y": y, "successes": int(self.rate(g, x, y) * sizes[g]),
                   "tests": sizes[g], "success_rate": self.rate(g, x, y), "mean_t_up": 5.0,
                   "sd_t_up": 0.0}
                  for g in (0, 1) for x in self.X for y in self.Y]
        curves = [{"group": 0, "y": 0.0, "mean": 1.9, "min": 1.8, "max": 2.0,
                   "failing_at_nominal": 0, "values": [2.0, 1.8]},
                  {"group": 0, "y": 0.25, "mean": 1.5, "min": 1.5, "max": 1.5,
                   "failing_at_nominal": 1, "values": [1.5, None]},
                  {"group": 1, "y": 0.0, "mean": 0.8, "min": 0.8, "max": 0.8,
                   "failing_at_nominal": 0, "values": [0.8]},
                  {"group": 1, "y": 0.25, "mean": None, "min": None, "max": None,
                   "failing_at_nominal": 1, "values": [None]}]
        params = {"g": 9.8, "l": 1.0, "m": 1.0, "mu": 0.01}
        return {"format": "rrl-robustness-map", "version": 1, "task": "pendulum_swing_up",
                "provenance": {"command_line": ["robustness_search", "map"]},
                "groups": [{"name": "robust", "folder": "r", "controllers": [0, 1]},
                           {"name": "standard", "folder": "s", "controllers": [2]}],
                "controllers": [{"index": k, "file": f"c{k}.json", "seed": k + 1,
                                 "scheme": "vg-robust" if k < 2 else "vg-standard",
                                 "parameters": params} for k in range(3)],
                "x": {"name": "m", "unit": "kg", "description": "pendulum mass",
                      "values": self.X, "nominal": 1.0},
                "y": {"name": "mu", "unit": "N*m*s/rad", "description": "viscous friction",
                      "values": self.Y, "nominal": 0.01},
                "starts": {"theta0": 2.6179938779914944},
                "duration": 20.0, "success_time": 5.0,
                "boundary": ({"theta0": 2.6179938779914944, "method": "nlopt-direct-l",
                              "xtol": 0.01, "max_evaluations": 60, "global_evaluations": 20}
                             if boundary else None),
                "points": points, "curves": curves if boundary else [], "cells": []}

    def write(self, data):
        files.write_json(os.path.join(self.folder, "map.json"), data)

    def test_stats_of_a_map(self):
        self.write(self.map_json())
        data = maps.read(self.folder)
        self.assertEqual(data["rate"].shape, (2, 3, 2))
        self.assertEqual(data["rate"][0, 2, 1], 0.5)
        st = maps.stats(data)
        r, s = st["groups"]
        self.assertAlmostEqual(r["fraction_points_at_least_50"], 1.0)   # 0.5 counts
        self.assertAlmostEqual(r["fraction_points_all"], 5 / 6)
        self.assertAlmostEqual(r["mean_success_rate"], 5.5 / 6)
        self.assertAlmostEqual(s["fraction_points_at_least_50"], 2 / 6)
        self.assertEqual(r["success_rate_at_nominal"], 1.0)
        self.assertEqual(st["nominal_point"], {"x": 1.0, "y": 0.0})  # μ 0.01: closest 0
        b = r["boundary_at_nominal_y"]
        self.assertEqual((b["y"], b["mean"], b["min"], b["max"], b["passing"]),
                         (0.0, 1.9, 1.8, 2.0, 2))
        self.assertEqual(b["at_upper_end"], 1)  # 2.0, the grid's top: a lower bound
        self.assertAlmostEqual(r["boundary_mean_over_y"], 1.7)
        self.assertEqual(s["boundary_y_without_passing"], 1)
        self.assertEqual(s["boundary_at_nominal_y"]["mean"], 0.8)
        d = st["difference"]
        self.assertAlmostEqual(d["fraction_points_first_ahead"], 4 / 6)
        self.assertAlmostEqual(d["fraction_points_second_ahead"], 0.0)
        self.assertAlmostEqual(d["mean"], 3.5 / 6)
        self.assertEqual(st["starts_text"], "from rest at θ(0) = 5π/6, one trial per controller "
                                            "and point")
        text = maps.sentence(st, "x")
        self.assertIn("robust succeeds (rate ≥ 50 %) on 100 % of the map's 6 points, standard "
                      "on 33 %;", text)
        self.assertIn("boundary m at μ = 0 N*m*s/rad (the grid's closest to the training 0.01)", text)
        self.assertIn("robust 1.90 kg (1.80-2.00; 1 at the top 2, a lower bound)", text)

    def test_points_in_any_order_and_no_boundary(self):
        data = self.map_json(boundary=False)
        data["points"].reverse()
        data["x"]["values"] = list(reversed(self.X))
        self.write(data)
        read = maps.read(self.folder)
        self.assertIsNone(read["curves"])
        self.assertEqual(read["x"]["values"], self.X)
        self.assertEqual(read["rate"][1].tolist(), [[1.0, 1.0], [0.0, 0.0], [0.0, 0.0]])
        st = maps.stats(read)
        self.assertIsNone(st["groups"][0]["boundary_at_nominal_y"])
        self.assertIn("no boundary searched", maps.sentence(st, "x"))

    def test_plot_maps_writes_the_png_and_the_stats(self):
        import plot_maps
        self.write(self.map_json())
        self.assertEqual(plot_maps.main([self.folder]), 0)
        png = os.path.join(self.dir.name, "pendulum_m_mu.png")  # next to the map's folder
        self.assertTrue(os.path.getsize(png) > 0)
        st = files.load_object(os.path.join(self.dir.name, "pendulum_m_mu_stats.json"))
        self.assertEqual(st["groups"][1]["name"], "standard")
        self.assertEqual(st["x"]["label"], "pendulum mass m [kg]")

    def test_a_broken_map_is_refused(self):
        import plot_maps
        cases = [(lambda d: d.update(format="rrl-evaluation-grid"), "not a robustness map"),
                 (lambda d: d.update(version=2), "version 2"),
                 (lambda d: d["points"].pop(), "points has 11 entries, .* make 12"),
                 (lambda d: d["points"][3].update(success_rate=1.5), r"not in \[0, 1\]"),
                 (lambda d: d["points"][3].update(x=0.7), "not on the grid"),
                 (lambda d: d["points"][1].update(y=0.0), "repeats the point"),
                 (lambda d: d["points"][0].update(group=5), "not a group's index"),
                 (lambda d: d["groups"][1].update(controllers=[7]), "names controller 7"),
                 (lambda d: d["curves"][0].update(values=[1.0]), "one value per controller"),
                 (lambda d: d["curves"][1].update(mean="x"), "curves.1.*mean|mean is not"),
                 (lambda d: d.pop("x"), "missing x"),
                 (lambda d: d["y"].update(values=[0.0, 0.0]), "repeats a value")]
        for change, why in cases:
            with self.subTest(why=why):
                data = self.map_json()
                change(data)
                self.write(data)
                with self.assertRaisesRegex(files.InputError, why):
                    maps.read(self.folder)
        with open(os.path.join(self.folder, "map.json"), "w") as f:
            f.write("{not json")
        with self.assertRaisesRegex(files.InputError, "cannot parse"):
            maps.read(self.folder)
        os.remove(os.path.join(self.folder, "map.json"))
        with self.assertRaisesRegex(files.InputError, "map.json not found"):
            maps.read(self.folder)
        self.assertEqual(plot_maps.main([self.folder]), 2)
        self.assertFalse(os.path.exists(os.path.join(self.dir.name, "pendulum_m_mu.png")))

    def test_the_experiment_maps_the_pendulum_and_cartpole_controllers(self):
        import reproduce
        names = [e.name for e in reproduce.EXPERIMENTS]
        for exp in reproduce.EXPERIMENTS:
            for need in exp.needs:
                self.assertLess(names.index(need), names.index(exp.name))
        ctx = registry.Context(out=self.dir.name, quick=True, bin="/bin")
        quick = maps.map_command(ctx, os.path.join(self.dir.name, "maps"), maps.MAPS[2])
        d = os.path.join(self.dir.name, "cartpole")
        self.assertEqual(quick, ["/bin/robustness_search", "map",
                                 "--group", f"robust={d}/vg-robust",
                                 "--group", f"standard={d}/vg-standard",
                                 "--x", "mp=0.1:0.3:3", "--y", "mc=0.5:1.5:3", "--tests", "2",
                                 "--seed", "1", "--max-evaluations", "4",
                                 "--global-evaluations", "2",
                                 "--out", f"{self.dir.name}/maps/cartpole_mp_mc", "--replace"])
        full = registry.Context(out=self.dir.name, quick=False, bin="/bin")
        self.assertEqual(maps.map_command(full, "m", maps.MAPS[0])[6:10],
                         ["--x", "m=0.5:8:25", "--y", "mu=0:0.5:21"])
        with self.assertRaisesRegex(files.InputError, "controllers of the cartpole experiment"
                                                      ".*--only pendulum,cartpole,maps"):
            maps.check_sources(ctx, ["cartpole"])
        maps.check_sources(ctx, [])  # nothing asked for, nothing checked


if __name__ == "__main__":
    unittest.main()
