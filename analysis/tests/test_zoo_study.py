"""Unit tests of the zoo study (analysis/zoo_study.py, rrl_analysis/zoo.py; no programs run):

    /usr/bin/python3 -m unittest discover -s analysis/tests
"""

import contextlib
import io
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from rrl_analysis import files, registry, zoo  # noqa: E402


class ZooStudy(unittest.TestCase):
    """zoo_study.py's --robust-arg (refused flags, kept folders, commands) and the opt-in zoo
    experiment of reproduce.py (its selection, its rows from zoo_study.json)."""

    FLAGS = ["--w-max", "100", "--gamma", "1"]

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.addCleanup(self.dir.cleanup)

    def test_a_study_owned_flag_is_refused(self):
        import zoo_study
        out = os.path.join(self.dir.name, "out")
        for flags in (["--robust-arg=--seed", "--robust-arg=3"], ["--robust-arg=--threads=4"],
                      ["--robust-arg=--w-max", "--robust-arg=2", "--robust-arg=--replace"]):
            with self.subTest(flags=flags), contextlib.redirect_stderr(io.StringIO()) as err:
                self.assertEqual(zoo_study.main(["--out", out] + flags), 2)
                self.assertRegex(err.getvalue(), r"^zoo_study.py: error: --robust-arg --\w+[^\n]*"
                                                 r"itself[^\n]*\n$")  # one line
                self.assertFalse(os.path.exists(out))  # refused before anything ran

    def test_a_missing_program_is_refused_before_anything_runs(self):
        import zoo_study
        out = os.path.join(self.dir.name, "out")
        old = os.environ.get("RRL_BIN")
        os.environ["RRL_BIN"] = self.dir.name  # a folder without `zoo`
        try:
            with contextlib.redirect_stderr(io.StringIO()) as err:
                self.assertEqual(zoo_study.main(["--out", out]), 2)
        finally:
            if old is None:
                os.environ.pop("RRL_BIN")
            else:
                os.environ["RRL_BIN"] = old
        self.assertRegex(err.getvalue(), r"^zoo_study.py: error: \S*zoo is missing: build it "
                                         r"first[^\n]*\n$")
        self.assertFalse(os.path.exists(out))

    def test_a_folder_learned_with_other_robust_flags_is_not_kept(self):
        import zoo_study
        args = zoo_study.parse(["--out", "o", "--controllers", "2", "--trials", "30"]
                               + [f"--robust-arg={a}" for a in self.FLAGS])
        folder = os.path.join(self.dir.name, "vg-robust")
        robust = zoo_study.learn_command("dc_motor", "vg-robust", folder, args)
        standard = zoo_study.learn_command("dc_motor", "vg-standard", folder, args)
        self.assertEqual(robust[-5:], ["--replace"] + self.FLAGS)
        self.assertEqual(standard[-1], "--replace")  # the standard scheme never gets them
        os.mkdir(folder)
        for line, extra, kept in ((robust, self.FLAGS, True), (robust, [], False),
                                  (robust, ["--w-max", "50", "--gamma", "1"], False),
                                  (standard, [], True), (standard, self.FLAGS, False),
                                  (None, [], False)):  # None: no command line recorded
            summary = {"controllers": 2, "trials": 30, "seed": 1, "interrupted": False,
                       "per_controller": [{"index": 0}, {"index": 1}], "diverged": []}
            if line:
                summary["provenance"] = {"command_line": line[1:]}  # recorded without "zoo"
            files.write_json(os.path.join(folder, "summary.json"), summary)
            with self.subTest(line=line and line[-4:], extra=extra):
                self.assertEqual(zoo_study.learned(folder, args, extra), kept)

    def test_zoo_is_opt_in(self):
        import reproduce
        default = [e.name for e in reproduce.select(None)]
        self.assertEqual(default, [e.name for e in reproduce.EXPERIMENTS])
        self.assertNotIn("zoo", default)
        self.assertEqual([e.name for e in reproduce.select(None, ["zoo"])], default + ["zoo"])
        self.assertEqual([e.name for e in reproduce.select("maps", ["zoo,fig3"])],
                         ["fig3", "maps", "zoo"])
        self.assertEqual([e.name for e in reproduce.select("zoo")], ["zoo"])
        args = reproduce.parse(["--out", "o", "--with", "zoo", "--with", "maps"])
        self.assertEqual(reproduce.names(args.with_), ["zoo", "maps"])
        with contextlib.redirect_stderr(io.StringIO()):
            self.assertIsNone(reproduce.select(None, ["nope"]))
        quick = registry.Context(out=self.dir.name, quick=True, bin="/bin")
        z = os.path.join(self.dir.name, "zoo")
        self.assertEqual(zoo.study(quick, z).commands[0][2:], [
            "--out", z, "--plants", "dc_motor,compliant_pendulum", "--controllers", "2",
            "--trials", "100", "--no-maps"])

    def test_zoo_rows_are_the_study_table(self):
        import zoo_study

        def row(gamma, successes, t_up, mean, sd, failing):
            limit = {"param": "m", "direction": "max", "mean": mean, "sd": sd,
                     "failing_at_nominal": failing}
            friction = dict(limit, param="mu", mean=0.08, sd=0.03)
            return {"controllers": 2, "greedy_successes": successes, "gamma": gamma,
                    "mean_t_up_last_100": t_up, "limits": [limit, friction],
                    "robust_args": self.FLAGS}
        data = {"dc_motor": {"vg-robust": row(1.0, 2, 9.876, 1.64, 0.771, 0),
                             "vg-standard": row("inf", 1, 11.5, 1.7, None, 1)},
                "compliant_pendulum": {"vg-robust": row(0.99, 0, 0.04, None, None, 2),
                                       "vg-standard": row("inf", 2, 17.8, 6.91, 2.71, 0)}}
        files.write_json(os.path.join(self.dir.name, "zoo_study.json"), data)  # keys sorted
        ctx = registry.Context(out=os.path.dirname(self.dir.name), quick=True, bin="/bin")
        rows = zoo.rows(ctx, self.dir.name)
        self.assertEqual(rows[0], ["dc_motor", "max m", "vg-robust", "1", "2/2", "9.88",
                                   "1.64 ± 0.77", "0"])
        self.assertEqual(rows[1], ["dc_motor", "max mu", "vg-robust", "1", "2/2", "9.88",
                                   "0.08 ± 0.03", "0"])  # a row per limit
        self.assertEqual(rows[2][3:7], ["∞", "1/2", "11.50", "1.7 ± –"])
        self.assertEqual(rows[4][:3] + rows[4][6:], ["compliant_pendulum", "max m",
                                                     "vg-robust", "– ± –", "2"])
        self.assertEqual(len(rows), 8)
        text = zoo_study.table(data)  # zoo_table.md: the same cells, then the flags
        self.assertIn("| " + " | ".join(rows[0]) + " |", text)
        flags = ("robust flags (appended to `zoo P learn --scheme vg-robust`): "
                 "`--w-max 100 --gamma 1`")
        self.assertEqual(text.splitlines()[-1], flags)
        notes = "\n".join(zoo.notes(ctx, self.dir.name))
        self.assertIn("- " + flags, notes)
        self.assertIn("quick run: 2 controllers × 100 trials", notes)
        data["dc_motor"]["vg-robust"].pop("mean_t_up_last_100")
        files.write_json(os.path.join(self.dir.name, "zoo_study.json"), data)
        with self.assertRaisesRegex(files.InputError, "missing mean_t_up_last_100"):
            zoo.rows(ctx, self.dir.name)


if __name__ == "__main__":
    unittest.main()
