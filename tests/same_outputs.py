#!/usr/bin/python3
"""Two runs' outputs are the same apart from what records the run itself.

    same_outputs.py A B

A and B are two files or two folders (compared file by file, .rrl-run.json left out: it records
the command line and the run's state). A JSON file may differ only in its top-level
"provenance" (docs/FORMATS.md#provenance: the command line, which names the output folder and
the flags such as --threads), and so may each line of a file of one JSON result per line
(max-param over several controllers); every other file must be byte-identical. Exit 0 when the same, 1
naming the first difference.
"""
import json
import os
import sys

RECORD = ".rrl-run.json"


def files(root):
    out = []
    for folder, _, names in os.walk(root):
        out += [os.path.relpath(os.path.join(folder, n), root) for n in names if n != RECORD]
    return sorted(out)


def without_provenance(path):
    """The JSON document at `path` (or, for a file of one result per line, the list of them)
    without the top-level "provenance"."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    try:
        documents = [json.loads(text)]
    except json.JSONDecodeError:
        documents = [json.loads(line) for line in text.splitlines()]
    for document in documents:
        if isinstance(document, dict):
            document.pop("provenance", None)
    return documents


def same_file(a, b):
    if a.endswith(".json"):
        return without_provenance(a) == without_provenance(b)
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def main(a, b):
    if os.path.isfile(a) and os.path.isfile(b):
        pairs = [("", a, b)]
    else:
        names_a, names_b = files(a), files(b)
        if names_a != names_b:
            print(f"different files: {sorted(set(names_a) ^ set(names_b))}")
            return 1
        pairs = [(n, os.path.join(a, n), os.path.join(b, n)) for n in names_a]
    for name, x, y in pairs:
        if not same_file(x, y):
            print(f"{name or x} differs")
            return 1
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
