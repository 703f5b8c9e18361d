#!/usr/bin/python3
"""Merge the work units of the shards of one study (docs/CLUSTER.md#job-arrays).

    merge_units.py DEST SRC [SRC...]

Each SRC is the folder a shard's run kept its units in: the --out folder of a learning run or
of evaluate_grid, or RESULT.units of a search's --result, run with --shard K/N. All must hold
runs of the same program and the same study (their .rrl-run.json records say so: "program" and
"study"); DEST gets every unit file of them (a unit found in several shards must be the same
bytes), and a record of state "partial" naming them. DEST may hold an earlier merge or a shard
of the same study; anything else is refused. Then the study's command, with --resume and DEST
as its --out (or, for a search, --result R with DEST = R.units), computes what is still missing
and writes the outputs.

Every unit file is written under a temporary name and renamed, so an interrupted merge leaves
only complete files. Exit status: 0 merged, 2 bad input (one-line message), 1 other failures.
"""

import json
import os
import sys

RECORD = ".rrl-run.json"
PROGRAM = "merge_units.py"


class InputError(Exception):
    pass


def read_record(folder):
    path = os.path.join(folder, RECORD)
    try:
        with open(path, encoding="utf-8") as f:
            record = json.load(f)
    except FileNotFoundError:
        raise InputError(f"{folder}: no {RECORD}: not a folder an rrl run kept units in")
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: unreadable: {e}")
    if not isinstance(record, dict) or record.get("format") != "rrl-run":
        raise InputError(f"{path}: not an rrl run record")
    return record


def same_study(a, b):
    return a.get("program") == b.get("program") and a.get("study") == b.get("study")


def unit_names(folder):
    """The unit files in `folder` (listed in its record or not: a run killed between writing a
    unit and rewriting the record leaves one unlisted), each checked to be the unit it is named
    for."""
    names = sorted(n for n in os.listdir(folder) if n.startswith("unit-") and n.endswith(".json"))
    for name in names:
        path = os.path.join(folder, name)
        try:
            with open(path, encoding="utf-8") as f:
                unit = json.load(f)
        except (OSError, ValueError) as e:
            raise InputError(f"{path}: unreadable: {e}")
        if not (isinstance(unit, dict) and unit.get("format") == "rrl-unit"
                and "unit-" + str(unit.get("unit")) + ".json" == name):
            raise InputError(f"{path}: not the unit file of its name")
    return names


def copy_atomically(source, target):
    with open(source, "rb") as f:
        data = f.read()
    if os.path.exists(target):
        with open(target, "rb") as f:
            if f.read() != data:
                raise InputError(f"{source}: differs from the unit of the same name in "
                                 f"{os.path.dirname(target)}: not one study")
        return
    temporary = os.path.join(os.path.dirname(target), f".{os.path.basename(target)}.tmp")
    with open(temporary, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(temporary, target)


def merge(dest, sources):
    records = [(s, read_record(s)) for s in sources]
    first = records[0][1]
    for folder, record in records[1:]:
        if not same_study(first, record):
            raise InputError(f"{folder}: a run of another program or study than {sources[0]}")
    units = set()
    if os.path.exists(os.path.join(dest, RECORD)):
        earlier = read_record(dest)
        if not same_study(first, earlier):
            raise InputError(f"{dest}: holds a run of another program or study")
        units |= set(unit_names(dest))
    elif os.path.isdir(dest) and os.listdir(dest):
        raise InputError(f"{dest}: not empty and not an rrl run folder")
    os.makedirs(dest, exist_ok=True)
    for folder, record in records:
        for name in unit_names(folder):
            if os.path.abspath(folder) != os.path.abspath(dest):
                copy_atomically(os.path.join(folder, name), os.path.join(dest, name))
            units.add(name)
    merged = {k: first[k] for k in ("format", "version", "program", "arguments", "outputs",
                                    "provenance", "settings", "study") if k in first}
    merged.update({"state": "partial", "files": sorted(units), "units": sorted(units)})
    temporary = os.path.join(dest, f".{RECORD}.tmp")
    with open(temporary, "w", encoding="utf-8") as f:
        f.write(json.dumps(merged, indent=1, sort_keys=True) + "\n")
    os.replace(temporary, os.path.join(dest, RECORD))
    return len(units)


def main(argv):
    if len(argv) < 2:
        print(f"usage: {PROGRAM} DEST SRC [SRC...]", file=sys.stderr)
        return 2
    try:
        count = merge(argv[0], argv[1:])
    except InputError as e:
        print(f"{PROGRAM}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"{PROGRAM}: error: {e}", file=sys.stderr)
        return 1
    print(f"{PROGRAM}: {count} units in {argv[0]}; run the study's command with --resume there")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
