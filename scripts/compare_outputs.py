#!/usr/bin/python3
"""Compare the OLD and NEW output folders of scripts/compare_outputs.sh.

    compare_outputs.py OLD NEW [--strict-images] [--failures FILE]
                       [--old-path NAME=PATH]... [--new-path NAME=PATH]... [--close KEY=TOL]...

Prints one line per file of OLD (and per file only in NEW), then the summary
"N files compared, N identical, N with added keys, N same at OLD's precision, N differ". Exit
status 0 only if no learned file differs and no command failed (FILE: one line per failed
command, written by the shell script). --old-path/--new-path name folders of each side
(checkout, binaries) that may appear in outputs; they are replaced by <NAME> before comparing,
as OLD and NEW themselves are by <OUT>. --close KEY=TOL: numbers inside a JSON key KEY are
equal when |a - b| <= TOL * max(1, |a|, |b|) (scripts/cross_toolchain.sh: the analytic H-infinity
solution, which goes through std::complex, whose arithmetic each standard library writes its own
way); such files count as "same at OLD's precision".
"""

import argparse
import csv
import difflib
import fnmatch
import json
import math
import os
import re
import sys

# ============================================================================================
# WHAT IS IGNORED, AND WHY: the one place to edit.
# --------------------------------------------------------------------------------------------
# Files that record only how a run was made (command line, paths, timing), never compared.
SKIPPED_FILES = [
    ".rrl-run.json",  # run record of every program's --out folder: arguments and file list
]
# JSON keys that name the run itself rather than what was learned: ignored wherever they occur
# (a changed or missing value is not a difference; a new one is not an added key). "provenance"
# (every JSON output's rrl version, commit, compiler, build type and command line) differs
# between two commits by design.
RUN_KEYS = {
    "version", "program_version", "commit", "provenance",  # which build made the file
    "command", "commands", "arguments",                     # command lines (contain paths)
    "elapsed", "seconds", "started", "generated",           # wall-clock time
}
# Unit files (io/unit_file.h): their "study" is a digest of the study's arguments, which hold
# the output folder's and the controllers' paths, and their "checksum" covers it, so both differ
# between OLD and NEW whenever a study names a path (the grids and maps); the unit's "result",
# what the unit computed, is compared as every JSON value is.
# Which units a batch computed before its verdict was decided (the gamma search's acquisition
# test, run/batch.h `decided`) depends on the threads' timing, so a unit file on one side only
# is listed, not counted; a unit on both sides must agree.
UNIT_FILES = ["unit-*.json"]
UNIT_DIGEST_KEYS = ("study", "checksum")
# CSV files: compared cell by cell. A number OLD wrote with 10 significant digits (the programs
# before round-trip precision) equals NEW's when NEW's rounds to it ("%.10g"); listed as "same
# at OLD's precision", not a difference. Any other cell must be identical.
CSV_FILES = ["*.csv"]
OLD_DIGITS = 10
# The figures' data records that analysis/reproduce.py computes from those CSV files
# (<figure>_<name>.json and .csv). When some CSV of OLD was written at 10 digits, these differ
# after about the 10th digit (finite differences over the surface grid amplify the rounding to
# ~1e-9): then, and only then, a number in them equals NEW's within the relative
# DERIVED_TOLERANCE ("same within ..."). The programs' own outputs are compared as above.
DERIVED_FILES = ["*_stats.json", "*_stats.csv", "*_pairs.json", "*_pairs.csv", "*_rates.json",
                 "*_rates.csv"]
DERIVED_TOLERANCE = 1e-8
# Output-folder, checkout and binary paths differ between OLD and NEW: every string and text
# line has them replaced by <OUT>, <SRC>, <BIN> (see --old-path/--new-path) before comparing.
#
# Learned data: keys added inside it fail the comparison (elsewhere they are only listed).
LEARNED_FILES = ["controller-*.json"]                    # a learned controller, whole
LEARNED_KEYS = {"critic", "actor", "disturber", "model", "weights"}  # learned approximators
# Settings a file may gain with the value files without them mean (the "default" of
# schemas/settings.schema.json, which tests/io/settings_test.cc checks against
# SettingInfo::if_absent): such an addition to learned data only spells out what was implied,
# so it is listed as an added key, not counted as a learned difference.
SETTINGS_SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "schemas",
                               "settings.schema.json")


def settings_if_absent(path=SETTINGS_SCHEMA):
    with open(path, encoding="utf-8") as f:
        properties = json.load(f)["$defs"]["values"]["properties"]
    return {"settings." + name: p["default"] for name, p in properties.items() if "default" in p}


SETTINGS_IF_ABSENT = settings_if_absent()
#
# Text reports of analysis/reproduce.py: compared after the path replacement, with the
# "[  12.3 s] " prefix of run.log lines removed and timing lines dropped; a difference is shown
# ("text differs", short diff) but is no learned-output failure.
TEXT_FILES = ["report.md", "*.log"]
TIMING_PREFIX = re.compile(r"^\[\s*[0-9.ms ]+\] ")
TIMING_LINES = re.compile(
    r"\d+ s elapsed"            # a program's progress line
    r"|\b(ok|done) in \d"       # reproduce.py: "ok in 0.3 s", "fig3 done in 1.8 s"
    r"|whole run: ~|started \d{4}-|^- generated: |^Run time \d"
    r"|^- commit: |, commit ")  # the checkout's revision, which is the point of the comparison
# PNG images: matplotlib may embed metadata, so a byte difference fails only with
# --strict-images.
IMAGE_FILES = ["*.png"]
# ============================================================================================

DIFF_LINES = 40       # lines of a text file's unified diff shown
DIFF_WIDTH = 150      # characters shown of each of them
DETAILS_SHOWN = 3     # differences shown per JSON file


def matches(name, patterns):
    return any(fnmatch.fnmatch(name, p) for p in patterns)


def files_under(root):
    """Relative paths of all files under root, sorted."""
    out = []
    for folder, dirs, files in os.walk(root):
        dirs.sort()
        out += [os.path.relpath(os.path.join(folder, f), root) for f in files]
    return sorted(out)


class Paths:
    """Replaces one side's folders by their placeholders (longest first)."""

    def __init__(self, pairs):
        expanded = []
        for name, path in pairs:
            for p in {os.path.abspath(path), os.path.realpath(path)}:
                expanded.append((p, f"<{name}>"))
        self.pairs = sorted(expanded, key=lambda pair: -len(pair[0]))

    def __call__(self, text):
        for path, placeholder in self.pairs:
            text = text.replace(path, placeholder)
        return text


# --- JSON ------------------------------------------------------------------------------------

class JsonDiff:
    def __init__(self, tolerance=0.0, keyed=None):
        self.keyed = keyed or {}  # KEY -> TOL of --close
        self.differences = []   # "where: what"
        self.added = []         # key paths only in NEW (list indices as [])
        self.learned_added = []  # the part of added inside learned data
        self.tolerance = tolerance  # relative, for numbers (DERIVED_FILES); 0: exact
        self.approximate = 0    # numbers equal only within the tolerance


def load_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def same_scalar(a, b):
    """Exact equality: a bool is no number; numbers equal as Python values; NaN equals NaN."""
    if isinstance(a, bool) or isinstance(b, bool):
        return type(a) is type(b) and a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return a == b or (isinstance(a, float) and isinstance(b, float)
                          and math.isnan(a) and math.isnan(b))
    return type(a) is type(b) and a == b


def close(a, b, tolerance):
    """Two numbers (no bools) within a relative tolerance > 0."""
    numbers = all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in (a, b))
    return tolerance > 0 and numbers and abs(a - b) <= tolerance * max(abs(a), abs(b))


def close_to_scale(a, b, tolerance):
    """Two numbers (no bools) within tolerance * max(1, |a|, |b|) (--close)."""
    numbers = all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in (a, b))
    return numbers and abs(a - b) <= tolerance * max(1.0, abs(a), abs(b))


def show(value):
    text = json.dumps(value)
    return text if len(text) <= 40 else text[:37] + "..."


def compare_json(old, new, where, learned, diff, old_paths, new_paths, keyed_tol=None):
    """Every key of old must be in new with an identical value (RUN_KEYS aside; numbers under a
    --close key within its tolerance, keyed_tol)."""
    def at(key):
        return f"{where}.{key}" if where else str(key)

    if isinstance(old, dict) and isinstance(new, dict):
        for key, value in old.items():
            if key in RUN_KEYS:
                continue
            if key not in new:
                diff.differences.append(f"{at(key)}: missing in NEW")
            else:
                compare_json(value, new[key], at(key), learned or key in LEARNED_KEYS, diff,
                             old_paths, new_paths, diff.keyed.get(key, keyed_tol))
        for key in new:
            if key not in old and key not in RUN_KEYS:
                name = re.sub(r"\[\d+\]", "[]", at(key))
                if name not in diff.added:
                    diff.added.append(name)
                    implied = SETTINGS_IF_ABSENT.get(name, object()) == new[key]
                    if (learned or key in LEARNED_KEYS) and not implied:
                        diff.learned_added.append(name)
    elif isinstance(old, list) and isinstance(new, list):
        if len(old) != len(new):
            diff.differences.append(f"{where}: {len(old)} elements, NEW has {len(new)}")
        for i, (a, b) in enumerate(zip(old, new)):
            compare_json(a, b, f"{where}[{i}]", learned, diff, old_paths, new_paths, keyed_tol)
    elif isinstance(old, str) and isinstance(new, str):
        if old_paths(old) != new_paths(new):
            diff.differences.append(f"{where}: {show(old)} -> {show(new)}")
    elif not same_scalar(old, new) and (
            close(old, new, diff.tolerance) or
            (keyed_tol is not None and close_to_scale(old, new, keyed_tol))):
        diff.approximate += 1
    elif not same_scalar(old, new):
        diff.differences.append(f"{where or 'value'}: {show(old)} -> {show(new)}")


# --- CSV files -------------------------------------------------------------------------------

def read_rows(path):
    with open(path, newline="", encoding="utf-8", errors="replace") as f:
        return list(csv.reader(f))


def same_cell(old, new):
    """(equal, only at OLD's precision): identical text, or NEW's number rounded to OLD's
    digits is OLD's number."""
    if old == new:
        return True, False
    try:
        a, b = float(old), float(new)
    except ValueError:
        return False, False
    rounded = float(f"%.{OLD_DIGITS}g" % b)
    return (rounded == a or (math.isnan(a) and math.isnan(b))), True


def compare_csv(old_path, new_path, tolerance=0.0):
    """(kind, status) of two CSV files; kind same | precision | differs. With a tolerance
    (DERIVED_FILES), numbers within it are equal too."""
    a, b = read_rows(old_path), read_rows(new_path)
    if len(a) != len(b):
        return "differs", f"DIFFERS: {len(a)} rows, NEW has {len(b)}"
    rounded = 0
    for line, (x, y) in enumerate(zip(a, b), 1):
        if len(x) != len(y):
            return "differs", f"DIFFERS: line {line}: {len(x)} cells, NEW has {len(y)}"
        for old, new in zip(x, y):
            equal, at_precision = same_cell(old, new)
            if not equal and tolerance > 0 and at_precision:
                equal = close(float(old), float(new), tolerance)
            if not equal:
                return "differs", f"DIFFERS: line {line}: {show(old)} -> {show(new)}"
            rounded += at_precision
    if rounded:
        return "precision", f"same at OLD's precision ({rounded} numbers have more digits)"
    return "same", "same"


# --- text reports ----------------------------------------------------------------------------

def normalized_lines(path, paths):
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = [TIMING_PREFIX.sub("", paths(line.rstrip("\n"))) for line in f]
    return [line for line in lines if not TIMING_LINES.search(line)]


# --- one file --------------------------------------------------------------------------------

def compare_file(rel, old_root, new_root, old_paths, new_paths, tolerance=0.0, keyed=None):
    """(kind, status text, extra lines); kind: same | added | precision | differs | image | text.
    `tolerance`: relative, for the numbers of DERIVED_FILES (0: exact)."""
    old, new = os.path.join(old_root, rel), os.path.join(new_root, rel)
    if not os.path.isfile(new):
        if matches(os.path.basename(rel), UNIT_FILES):
            return "text", "missing in NEW (a unit file: not counted)", []
        return "differs", "DIFFERS: missing in NEW", []
    with open(old, "rb") as f:
        old_bytes = f.read()
    with open(new, "rb") as f:
        new_bytes = f.read()
    name = os.path.basename(rel)
    if rel.endswith(".json"):
        try:
            a, b = load_json(old), load_json(new)
        except (ValueError, UnicodeDecodeError) as e:
            if old_bytes == new_bytes:
                return "same", "same", []
            return "differs", f"DIFFERS: not comparable as JSON ({e})", []
        if matches(name, UNIT_FILES) and isinstance(a, dict) and isinstance(b, dict):
            for key in UNIT_DIGEST_KEYS:
                a.pop(key, None), b.pop(key, None)
        diff = JsonDiff(tolerance, keyed)
        compare_json(a, b, "", matches(name, LEARNED_FILES), diff, old_paths, new_paths)
        if diff.differences or diff.learned_added:
            problems = diff.differences + [f"{k}: added inside learned data"
                                           for k in diff.learned_added]
            more = len(problems) - DETAILS_SHOWN
            text = "; ".join(problems[:DETAILS_SHOWN]) + (f"; (+{more} more)" if more > 0 else "")
            return "differs", f"DIFFERS: {text}", []
        bound = f"{tolerance:g}" if tolerance else "--close"
        within = f" within {bound} ({diff.approximate} numbers)" if diff.approximate else ""
        if diff.added:
            return "added", f"same{within} (keys added: {', '.join(diff.added)})", []
        return ("precision", f"same{within}", []) if within else ("same", "same", [])
    if old_bytes == new_bytes:
        return "same", "same", []
    if matches(name, CSV_FILES):
        kind, status = compare_csv(old, new, tolerance)
        return kind, status, []
    if matches(name, IMAGE_FILES):
        return "image", "differs (image)", []
    if matches(name, TEXT_FILES):
        a, b = normalized_lines(old, old_paths), normalized_lines(new, new_paths)
        if a == b:
            return "same", "same", []
        lines = list(difflib.unified_diff(a, b, "OLD/" + rel, "NEW/" + rel, n=1, lineterm=""))
        shown = ["    " + (line if len(line) <= DIFF_WIDTH else line[:DIFF_WIDTH - 3] + "...")
                 for line in lines[:DIFF_LINES]]
        if len(lines) > DIFF_LINES:
            shown.append(f"    ... ({len(lines) - DIFF_LINES} more diff lines)")
        return "text", "text differs (not counted)", shown
    return "differs", f"DIFFERS: {first_difference(old_bytes, new_bytes)}", []


def first_difference(old_bytes, new_bytes):
    """Where two files first differ: the line and both versions of it."""
    a, b = old_bytes.splitlines(), new_bytes.splitlines()
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return f"line {i + 1}: {show(x.decode(errors='replace'))} -> " \
                   f"{show(y.decode(errors='replace'))}"
    return f"{len(a)} lines, NEW has {len(b)}" if len(a) != len(b) else "line endings differ"


def compare_all(old_files, args, old_paths, new_paths):
    """[(file, compare_file's result)]; DERIVED_FILES again within DERIVED_TOLERANCE when a CSV
    of OLD had fewer digits than NEW's."""
    results = [(rel, compare_file(rel, args.old, args.new, old_paths, new_paths, 0.0, args.keyed))
               for rel in old_files]
    if not any(matches(os.path.basename(rel), CSV_FILES) and r[0] == "precision"
               for rel, r in results):
        return results
    return [(rel, compare_file(rel, args.old, args.new, old_paths, new_paths, DERIVED_TOLERANCE,
                               args.keyed)
             if r[0] == "differs" and matches(os.path.basename(rel), DERIVED_FILES) else r)
            for rel, r in results]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--strict-images", action="store_true")
    parser.add_argument("--failures", help="file with one line per failed command")
    parser.add_argument("--old-path", action="append", default=[], metavar="NAME=PATH")
    parser.add_argument("--new-path", action="append", default=[], metavar="NAME=PATH")
    parser.add_argument("--close", action="append", default=[], metavar="KEY=TOL")
    args = parser.parse_args()
    args.keyed = {key: float(tol) for key, tol in (c.split("=", 1) for c in args.close)}
    old_paths = Paths([("OUT", args.old)] + [p.split("=", 1) for p in args.old_path])
    new_paths = Paths([("OUT", args.new)] + [p.split("=", 1) for p in args.new_path])

    failures = []
    if args.failures and os.path.isfile(args.failures):
        with open(args.failures, encoding="utf-8", errors="replace") as f:
            failures = [line.rstrip("\n") for line in f if line.strip()]
    for line in failures:  # "SIDE NAME (exit N): last line of its stderr"
        print(f"COMMAND FAILED: {line if len(line) <= 300 else line[:297] + '...'}")

    old_files = [f for f in files_under(args.old) if not matches(os.path.basename(f),
                                                                  SKIPPED_FILES)]
    new_only = [f for f in files_under(args.new) if not matches(os.path.basename(f),
                                                                 SKIPPED_FILES)
                and not os.path.isfile(os.path.join(args.old, f))]
    width = max([len(f) for f in old_files + new_only] + [10])
    counts = {"same": 0, "added": 0, "precision": 0, "differs": 0, "image": 0, "text": 0}
    for rel, (kind, status, extra) in compare_all(old_files, args, old_paths, new_paths):
        if kind == "image" and args.strict_images:
            status = "DIFFERS (image, --strict-images)"
        counts[kind] += 1
        print(f"{rel:<{width}}  {status}")
        for line in extra:
            print(line)
    for rel in new_only:
        print(f"{rel:<{width}}  new file (not in OLD)")
    skipped = len(files_under(args.old)) - len(old_files)

    failed = counts["differs"] + (counts["image"] if args.strict_images else 0)
    print()
    print(f"{len(old_files)} files compared, {counts['same']} identical, "
          f"{counts['added']} with added keys, {counts['precision']} same at OLD's precision "
          f"(or derived from it, within {DERIVED_TOLERANCE:g}"
          f"{'; or within --close' if args.keyed else ''}), "
          f"{failed} differ")
    print(f"(not counted: {counts['text']} text reports differ, "
          f"{0 if args.strict_images else counts['image']} images differ; {skipped} run records "
          f"skipped; {len(new_only)} files only in NEW; {len(failures)} commands failed)")
    ok = failed == 0 and not failures
    print("RESULT: learned outputs identical" if ok else "RESULT: LEARNED OUTPUTS DIFFER")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
