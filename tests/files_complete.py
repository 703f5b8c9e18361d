#!/usr/bin/python3
"""Whether every file in a folder is complete, as an interrupted or killed run must leave it.

    files_complete.py DIR [--temporaries-allowed]

Every entry, hidden ones included, must be a regular file that is complete: JSON parses; a CSV
ends with a newline and has a header and numeric rows of equal width. Any other entry fails.
A writer's hidden temporary (.NAME.tmp.PID, all a SIGKILL between writing and renaming can
leave) fails unless --temporaries-allowed, and is then checked as NAME. Prints what is wrong
and exits 1, or exits 0.
"""
import csv
import json
import os
import sys


def problem(path, name, temporaries_allowed):
    """What is wrong with the entry `name` at `path`, or None."""
    base = name
    if ".tmp." in name:
        if not temporaries_allowed:
            return "a temporary file"
        base = name.lstrip(".").split(".tmp.")[0]
    if not os.path.isfile(path) or os.path.islink(path):
        return "not a regular file"
    text = open(path, encoding="utf-8", errors="replace").read()
    try:
        if base.endswith(".json"):
            json.loads(text)
        elif base.endswith(".csv"):
            rows = list(csv.reader(text.splitlines()))
            if not text.endswith("\n") or len(rows) < 2 or len({len(r) for r in rows}) != 1:
                raise ValueError("ragged or truncated CSV")
            for r in rows[1:]:
                [float(v) for v in r]
        else:
            raise ValueError("unexpected file")
    except Exception as e:  # noqa: BLE001 - any failure to read is an incomplete file
        return f"incomplete ({e})"
    return None


def main(argv):
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] != "--temporaries-allowed"):
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 64
    folder, allowed = argv[1], len(argv) == 3
    bad = []
    for name in sorted(os.listdir(folder)):
        why = problem(os.path.join(folder, name), name, allowed)
        if why:
            bad.append(f"{name}: {why}")
    if bad:
        print("incomplete files: " + "; ".join(bad))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
