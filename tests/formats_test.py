#!/usr/bin/python3
"""The programs' file formats (docs/FORMATS.md) hold for real outputs.

    formats_test.py BIN_DIR SCHEMA_DIR           run the programs with tiny settings into a
                                                 temporary folder and check what they wrote
    formats_test.py --validate SCHEMA_DIR FILE...  validate JSON files by their "format"

The run checks that every JSON output (summary.json, controller files, .rrl-run.json, evaluate's
and the searches' results, on stdout and in --result files) validates against the schema of its
"format"; that each carries the provenance of this build (the fields of the program's --version
line) with the command line it ran, and every output of a learning run its settings; that every
number in every CSV file is written at round-trip precision (printf's %.17g of the double it
reads back as); that every CSV file has a record (its folder's .rrl-run.json naming it, or the
evaluate result naming the trace); and that a controller file without provenance (one written
before it existed) still loads. Deliberately broken documents and a CSV at 10 digits must be
rejected, so that a check that cannot fail is caught. Exit 0 when all hold, 1 listing the
problems, 2 on bad usage.
"""
import copy
import csv
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

try:
    import jsonschema
except ImportError:
    print("formats_test: error: python3-jsonschema is missing (apt-get install python3-jsonschema)",
          file=sys.stderr)
    sys.exit(1)

# The schema of each "format" (schemas/*.schema.json).
# Documents without provenance by design: a unit file is the same bytes whichever run, shard or
# process made it (docs/FORMATS.md#unit-files); its folder's record has the provenance.
UNPROVENANCED = {"rrl-unit"}
SCHEMAS = {
    "rrl-controller": "controller.schema.json",
    "rrl-run": "run-record.schema.json",
    "rrl-swing-up-summary": "swing-up-summary.schema.json",
    "rrl-linear-summary": "linear-summary.schema.json",
    "rrl-evaluation": "evaluation.schema.json",
    "rrl-max-param": "max-param.schema.json",
    "rrl-min-param": "min-param.schema.json",
    "rrl-min-gamma": "min-gamma.schema.json",
    "rrl-table1": "table1.schema.json",
    "rrl-evaluation-grid": "evaluation-grid.schema.json",
    "rrl-unit": "unit.schema.json",
    "rrl-robustness-map": "robustness-map.schema.json",
}
PROVENANCE_KEYS = ["rrl_version", "commit", "compiler", "standard_library", "build_type"]
# "NAME rrl VERSION (commit C, COMPILER, LIBRARY, BUILD_TYPE)", rrl::version_line.
VERSION_LINE = re.compile(r"^(\S+) rrl (\S+) \(commit (\S+), (.+), (.+), ([^,]+)\)$")


class Schemas:
    """The schemas of SCHEMA_DIR, each checked as a 2020-12 schema; $refs between the files
    resolve through their file URIs, without reading anything else."""

    def __init__(self, folder):
        self.folder = os.path.abspath(folder)
        self.store = {}
        for name in sorted(os.listdir(self.folder)):
            if name.endswith(".schema.json"):
                with open(os.path.join(self.folder, name), encoding="utf-8") as f:
                    schema = json.load(f)
                jsonschema.Draft202012Validator.check_schema(schema)
                self.store[self.uri(name)] = schema

    def uri(self, name):
        return pathlib.Path(self.folder, name).as_uri()

    def errors(self, document):
        """The schema's error messages for `document` (chosen by its "format"), [] if valid."""
        fmt = document.get("format") if isinstance(document, dict) else None
        if fmt not in SCHEMAS:
            return [f"no schema for format {fmt!r}"]
        uri = self.uri(SCHEMAS[fmt])
        resolver = jsonschema.RefResolver(uri, self.store[uri], store=self.store)
        validator = jsonschema.Draft202012Validator(self.store[uri], resolver=resolver)
        return [f"{'/'.join(map(str, e.absolute_path)) or '(top)'}: {e.message[:200]}"
                for e in validator.iter_errors(document)]


def csv_problems(path):
    """Cells of a CSV file that are not a number written at round-trip precision (%.17g)."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    problems = []
    for line, row in enumerate(rows[1:], 2):
        if len(row) != len(rows[0]):
            problems.append(f"{path}:{line}: {len(row)} cells, the header has {len(rows[0])}")
        for cell in row:
            if cell == "":  # evaluate's trace: no u at the start state
                continue
            try:
                value = float(cell)
            except ValueError:
                problems.append(f"{path}:{line}: not a number: {cell!r}")
                continue
            if math.isfinite(value) and "%.17g" % value != cell:
                problems.append(f"{path}:{line}: {cell} is not at round-trip precision")
    return problems[:5]


class Check:
    def __init__(self, bin_dir, schemas, work):
        self.bin, self.schemas, self.work = os.path.abspath(bin_dir), schemas, work
        self.problems = []
        self.build = {}           # program -> its --version fields
        self.documents = {}       # path (relative to work) -> (document, command line)
        self.trace_records = {}   # trace CSV path -> the evaluate result naming it

    def problem(self, text):
        self.problems.append(text)

    def run(self, program, *args, stdout=None):
        """Runs PROGRAM ARGS in the work folder; its JSON stdout is kept as `stdout` when named."""
        argv = [os.path.join(self.bin, program), *args]
        r = subprocess.run(argv, cwd=self.work, capture_output=True, text=True, timeout=120)
        if r.returncode != 0:
            self.problem(f"{' '.join(args)}: exit {r.returncode}: {r.stderr.strip()[-300:]}")
            return None
        if stdout:
            self.documents[stdout] = (json.loads(r.stdout), argv)
        return argv

    def version(self, program):
        r = subprocess.run([os.path.join(self.bin, program), "--version"], capture_output=True,
                           text=True, timeout=30)
        m = VERSION_LINE.match(r.stdout.strip())
        if not m:
            self.problem(f"{program} --version: unexpected line {r.stdout.strip()!r}")
            return
        self.build[program] = dict(zip(PROVENANCE_KEYS, m.groups()[1:]))

    def folder(self, name, argv):
        """The JSON files of run folder `name`, made by the command line `argv`."""
        if argv is None:
            return
        for f in sorted(os.listdir(os.path.join(self.work, name))):
            if f.endswith(".json"):
                with open(os.path.join(self.work, name, f), encoding="utf-8") as fh:
                    self.documents[os.path.join(name, f)] = (json.load(fh), argv)

    def learn_and_search(self):
        """The programs, each with tiny settings (a few seconds in all)."""
        quick = ["--trials", "2", "--quiet"]
        self.folder("pr", self.run("pendulum_swingup", "--scheme", "vg-robust", "--controllers",
                                   "2", "--threads", "2", *quick, "--out", "pr"))
        self.folder("pa", self.run("pendulum_swingup", "--scheme", "adc", "--controllers", "1",
                                   *quick, "--out", "pa"))
        self.folder("cs", self.run("cartpole_swingup", "--scheme", "vg-standard", "--controllers",
                                   "1", *quick, "--out", "cs"))
        self.folder("lin", self.run("linear_hinf", "--trials", "20", "--out", "lin"))
        if not os.path.isfile(os.path.join(self.work, "pr", "controller-1.json")):
            return
        self.run("evaluate", "--controller", "pr/controller-0.json", "--duration", "2",
                 "--trace", "trace.csv", "--linearize", stdout="eval.json")
        self.run("evaluate", "--controller", "pa/controller-0.json", "--tests", "3", "--duration",
                 "1", stdout="eval_tests.json")
        self.run("evaluate", "--controller", "cs/controller-0.json", "--tests", "2", "--duration",
                 "1", stdout="eval_cart.json")
        self.run("robustness_search", "max-param", "--controller", "pr/controller-1.json",
                 "--param", "m", "--max-evaluations", "3", "--global-evaluations", "2",
                 "--grid-step", "3", stdout="maxp.json")
        # from upright the 2-trial controller passes the nominal: the search goes on
        self.run("robustness_search", "max-param", "--controller", "pr/controller-1.json",
                 "--param", "m", "--theta0", "0", "--max-evaluations", "8",
                 "--global-evaluations", "3", "--xtol", "0.5", stdout="maxp_up.json")
        self.run("robustness_search", "min-param", "--controller", "pr/controller-1.json",
                 "--param", "m", "--max-evaluations", "3", "--global-evaluations", "2",
                 "--grid-step", "0.3", stdout="minp.json")
        budget = ["--max-evaluations", "2", "--global-evaluations", "1"]
        # The old form --search NAME: the provenance keeps the command line as given.
        argv = self.run("robustness_search", "--search", "min-gamma", "--controllers", "1",
                        "--required", "1", "--method", "both", "--gamma-lo", "0.9", *budget,
                        *quick, "--result", "mg.json", stdout="mg.stdout")
        self.result_file("mg.json", "mg.stdout", argv)
        argv = self.run("robustness_search", "table1", "--controllers", "1", "--trials", "1",
                        "--quiet", *budget, "--result", "t1.json", stdout="t1.stdout")
        self.result_file("t1.json", "t1.stdout", argv)
        self.folder("t1.json.units", argv)  # the search's journal: unit files and their record
        self.folder("grid", self.run("evaluate_grid", "--controller", "pr/controller-0.json",
                                     "pr/controller-1.json", "--grid", "m=1,2", "--grid",
                                     "mu=0:0.1:2", "--duration", "1", "--quiet", "--out",
                                     "grid"))
        self.folder("map", self.run("robustness_search", "map", "--group", "robust=pr",
                                    "--group", "adc=pa", "--x", "m=1:3:2", "--y", "mu=0,0.1",
                                    *budget, "--quiet", "--out", "map"))

    def result_file(self, name, stdout, argv):
        """A --result file: the same document as the program's stdout."""
        if argv is None:
            return
        with open(os.path.join(self.work, name), encoding="utf-8") as f:
            document = json.load(f)
        if document != self.documents[stdout][0]:
            self.problem(f"{name} differs from what the program printed")
        self.documents[name] = (document, argv)

    def old_controller_loads(self):
        """A controller file without provenance (as written before it existed) loads and runs
        as the same file with it."""
        with open(os.path.join(self.work, "pr", "controller-0.json"), encoding="utf-8") as f:
            old = json.load(f)
        del old["provenance"]
        with open(os.path.join(self.work, "old-controller.json"), "w", encoding="utf-8") as f:
            json.dump(old, f)
        runs = {}
        for name in ["old-controller.json", "pr/controller-0.json"]:
            key = "old" if name.startswith("old") else "new"
            if self.run("evaluate", "--controller", name, "--duration", "2", stdout=key):
                runs[key] = self.documents.pop(key)[0]
        if len(runs) == 2 and runs["old"]["t_up"] != runs["new"]["t_up"]:
            self.problem("the controller without provenance runs differently")
        if self.schemas.errors(old):
            self.problem(f"a v1 controller without provenance fails its schema: "
                         f"{self.schemas.errors(old)[:2]}")

    def provenance_problems(self, document, argv):
        """What is wrong with `document`'s provenance for the command line `argv`."""
        if document.get("format") in UNPROVENANCED:
            return []
        p = document.get("provenance")
        if not isinstance(p, dict):
            return ["no provenance"]
        build = self.build.get(os.path.basename(argv[0]), {})
        wrong = [k for k in PROVENANCE_KEYS if p.get(k) != build.get(k)]
        out = [f"provenance {k} {p.get(k)!r}, the build's {build.get(k)!r}" for k in wrong]
        if p.get("command_line") != argv:
            out.append(f"provenance command_line {p.get('command_line')}, ran {argv}")
        return out

    def check_documents(self):
        formats = {d.get("format") for d, _ in self.documents.values()}
        if formats != set(SCHEMAS):
            self.problem(f"formats written {sorted(map(str, formats))}, expected all of SCHEMAS")
        for path, (document, argv) in sorted(self.documents.items()):
            for text in self.schemas.errors(document)[:3] + self.provenance_problems(document,
                                                                                    argv):
                self.problem(f"{path}: {text}")
            if document.get("format") == "rrl-evaluation" and "trace" in document:
                self.trace_records[document["trace"]] = path
        for folder in ["pr", "pa", "cs", "lin"]:  # the record carries the run's settings
            record = self.documents.get(os.path.join(folder, ".rrl-run.json"), ({},))[0]
            summary = self.documents.get(os.path.join(folder, "summary.json"), ({},))[0]
            if not summary or record.get("settings") != summary.get("settings"):
                self.problem(f"{folder}/.rrl-run.json: its settings are not the summary's")

    def check_csv_files(self):
        """Every CSV: round-trip precision, and a record of where it came from."""
        found = 0
        for folder, _, files in os.walk(self.work):
            for name in sorted(f for f in files if f.endswith(".csv")):
                found += 1
                path = os.path.join(folder, name)
                rel = os.path.relpath(path, self.work)
                for text in csv_problems(path):
                    self.problem(text)
                if rel in self.trace_records:
                    continue
                record = self.documents.get(os.path.join(os.path.dirname(rel), ".rrl-run.json"))
                if not record or name not in record[0].get("files", []):
                    self.problem(f"{rel}: no record names it (.rrl-run.json or evaluate's result)")
        if found < 8:
            self.problem(f"only {found} CSV files were written, expected 8")

    def broken_documents_are_rejected(self):
        """The checks can fail: each broken copy of a real document must be refused."""
        def doc(path):
            return copy.deepcopy(self.documents[path][0]) if path in self.documents else None

        def broken(path, edit):
            d = doc(path)
            if d is not None:
                edit(d)
            return d

        cases = {
            "summary.json without provenance": broken("pr/summary.json",
                                                      lambda d: d.pop("provenance")),
            "a weight that is a string": broken(
                "pr/controller-0.json", lambda d: d["critic"]["weights"][0].__setitem__(0, "1")),
            "an unknown setting": broken("pr/summary.json",
                                         lambda d: d["settings"].__setitem__("etaa", 1.0)),
            "a provenance key too many": broken(
                "maxp.json", lambda d: d["provenance"].__setitem__("host", "x")),
            "a trial result with tests' keys": broken("eval.json",
                                                      lambda d: d.__setitem__("tests", 3)),
            "a run record in an unknown state": broken(
                "lin/.rrl-run.json", lambda d: d.__setitem__("state", "done")),
            "a table1 row without settings": broken(
                "t1.json", lambda d: d["rows"][0].pop("settings")),
            "a max-param result of an unknown status": broken(
                "maxp.json", lambda d: d.__setitem__("status", "found")),
            "a min-param result that says max": broken(
                "minp.json", lambda d: d.__setitem__("direction", "max")),
            "a table1 controller without its status": broken(
                "t1.json", lambda d: d["rows"][0]["controllers"][0].pop("status")),
        }
        for what, d in cases.items():
            if d is None or not self.schemas.errors(d):
                self.problem(f"a broken document was accepted: {what}")
        other = broken("eval.json", lambda d: d["provenance"].__setitem__("commit", "0" * 40))
        if other is None or not self.provenance_problems(other, self.documents["eval.json"][1]):
            self.problem("a provenance of another commit was accepted")
        coarse = os.path.join(self.work, "coarse", "ten_digits.csv")
        os.makedirs(os.path.dirname(coarse))
        with open(coarse, "w", encoding="utf-8") as f:
            f.write("t,x\n0.1,%.10g\n" % (1 / 3))
        if not csv_problems(coarse):
            self.problem("a CSV number at 10 digits was accepted")
        os.unlink(coarse)


def validate_files(schema_dir, files):
    schemas, failed = Schemas(schema_dir), 0
    for path in files:
        with open(path, encoding="utf-8") as f:
            errors = schemas.errors(json.load(f))
        failed += bool(errors)
        print(f"{path}: " + ("valid" if not errors else "; ".join(errors[:5])))
    return 1 if failed else 0


def main(argv):
    if len(argv) >= 3 and argv[0] == "--validate":
        return validate_files(argv[1], argv[2:])
    if len(argv) != 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="rrl-formats.") as work:
        check = Check(argv[0], Schemas(argv[1]), work)
        for program in ["pendulum_swingup", "cartpole_swingup", "linear_hinf", "evaluate",
                        "robustness_search", "evaluate_grid"]:
            check.version(program)
        check.learn_and_search()
        if not check.problems:
            check.old_controller_loads()
            check.check_documents()
            check.check_csv_files()
            check.broken_documents_are_rejected()
        documents = len(check.documents)
    for text in check.problems:
        print(f"PROBLEM: {text}")
    print(f"formats_test: {documents} JSON documents, {len(check.problems)} problems "
          f"({time.monotonic() - start:.1f} s)")
    return 1 if check.problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
