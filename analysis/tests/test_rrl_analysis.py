"""Unit tests of rrl_analysis (no programs run):

    /usr/bin/python3 -m unittest discover -s analysis/tests
"""

import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from rrl_analysis import REPO, evaluations, files, report, runner  # noqa: E402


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


if __name__ == "__main__":
    unittest.main()
