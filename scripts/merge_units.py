#!/usr/bin/python3
"""Merge the work units of the shards of one study (docs/CLUSTER.md#job-arrays).

    merge_units.py DEST SRC [SRC...]

Each SRC is the folder a shard's run kept its units in: the --out folder of a learning run or
of evaluate_grid, or RESULT.units of a search's --result, run with --shard K/N. All must hold
runs of the same program and the same study (their .rrl-run.json records say so: "program" and
"study_digest"); DEST gets every unit file of them, and a record of state "partial" naming them.
DEST may be missing, an empty folder, or hold an earlier merge or an unfinished run of the same
study; anything else is refused. Then the study's command, with --resume and DEST as its --out
(or, for a search, --result R with DEST = R.units), computes what is still missing and writes
the outputs.

Every unit file is a claim verified before anything is written (docs/RELIABILITY.md#units): it
must be a regular file named for its unit, of the unit format this rrl writes, name the
study's digest and match its own checksum; a unit found in several places must be the same
bytes. A refused merge changes nothing; a merge that fails while copying (a full disk) removes
what it copied. Every file is written under a temporary name and renamed, so an interrupted
merge leaves only complete files. Exit status: 0 merged, 2 bad input (one-line message), 1 the
environment failed (a write).
"""

import hashlib
import json
import os
import stat
import sys

RECORD = ".rrl-run.json"
PROGRAM = "merge_units.py"
UNIT_FORMAT, UNIT_VERSION = "rrl-unit", 2
CHECKSUM_KEY = b',"checksum":"'
MAX_BYTES = 256 << 20  # the most rrl reads from such a file (io/files.h)


class InputError(Exception):
    pass


def read_regular(path):
    """The bytes of the regular file `path`, opened without blocking: a FIFO, a device or a
    folder in its place is refused at once, never waited on."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOCTTY | os.O_CLOEXEC)
    except FileNotFoundError:
        raise
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = ("a folder" if stat.S_ISDIR(st.st_mode) else "a FIFO"
                    if stat.S_ISFIFO(st.st_mode) else "a socket" if stat.S_ISSOCK(st.st_mode)
                    else "a device")
            raise InputError(f"{path} is {kind}, not a regular file")
        if st.st_size > MAX_BYTES:
            raise InputError(f"{path} is larger than {MAX_BYTES >> 20} MiB")
        os.set_blocking(fd, True)
        chunks = []
        while True:
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                return b"".join(chunks)
            chunks.append(chunk)
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    finally:
        os.close(fd)


def read_record(folder):
    path = os.path.join(folder, RECORD)
    try:
        data = read_regular(path)
    except FileNotFoundError:
        raise InputError(f"{folder}: no {RECORD}: not a folder an rrl run kept units in")
    try:
        record = json.loads(data)
    except ValueError:
        raise InputError(f"{path}: not JSON: not an rrl run record")
    if not isinstance(record, dict) or record.get("format") != "rrl-run":
        raise InputError(f"{path}: not an rrl run record")
    digest = record.get("study_digest")
    if not (isinstance(digest, str) and len(digest) == 64):
        raise InputError(f"{path}: names no study digest (a run of an older rrl): "
                         "run its shards again")
    return record


def same_study(a, b):
    return a.get("program") == b.get("program") and a.get("study_digest") == b.get("study_digest")


def verified_unit(path, name, digest):
    """The bytes of unit file `path`, verified as the claim it makes (io/unit_file.h)."""
    data = read_regular(path)
    try:
        unit = json.loads(data)
    except ValueError:
        raise InputError(f"{path}: not JSON (truncated?), not a unit file")
    if not isinstance(unit, dict) or unit.get("format") != UNIT_FORMAT:
        raise InputError(f"{path}: not a unit file")
    if unit.get("version") != UNIT_VERSION:
        raise InputError(f"{path}: a unit file of another format version (this rrl reads "
                         f"version {UNIT_VERSION})")
    if "unit-" + str(unit.get("unit")) + ".json" != name:
        raise InputError(f"{path}: not the unit file of its name")
    if unit.get("study") != digest:
        raise InputError(f"{path}: a unit of another study")
    at = data.rfind(CHECKSUM_KEY)
    start = at + len(CHECKSUM_KEY)
    if at < 0 or len(data) != start + 64 + 3 or data[start + 64:] != b'"}\n':
        raise InputError(f"{path}: no checksum where a unit file has it")
    if hashlib.sha256(data[:at]).hexdigest().encode() != data[start:start + 64]:
        raise InputError(f"{path}: its checksum does not match its content "
                         "(changed after it was written)")
    if "result" not in unit:
        raise InputError(f"{path}: no result")
    return data


def units_of(folder, digest):
    """Every unit file in `folder` (listed in its record or not: a run killed between writing a
    unit and rewriting the record leaves one unlisted), each verified: {name: bytes}."""
    names = sorted(n for n in os.listdir(folder) if n.startswith("unit-") and n.endswith(".json"))
    return {n: verified_unit(os.path.join(folder, n), n, digest) for n in names}


def check_destination(dest, first):
    """What DEST holds (its verified units), or a refusal; nothing is changed."""
    if os.path.lexists(dest) and not os.path.isdir(dest):
        raise InputError(f"{dest}: exists and is not a folder")
    if not os.path.exists(dest):
        return {}
    if not os.path.lexists(os.path.join(dest, RECORD)):
        if os.listdir(dest):
            raise InputError(f"{dest}: not empty and not an rrl run folder")
        return {}
    earlier = read_record(dest)
    if not same_study(first, earlier):
        raise InputError(f"{dest}: holds a run of another program or study")
    if earlier.get("state") == "complete":
        raise InputError(f"{dest}: holds a finished run (state complete): nothing to merge "
                         "into it; choose another folder")
    return units_of(dest, first["study_digest"])


def plan(dest, sources):
    """The units to copy into DEST ({name: (source path, bytes)}) and DEST's own, all verified,
    or a refusal."""
    records = [(s, read_record(s)) for s in sources]
    first = records[0][1]
    for folder, record in records[1:]:
        if not same_study(first, record):
            raise InputError(f"{folder}: a run of another program or study than {sources[0]}")
    have = check_destination(dest, first)
    copies = {}
    for folder, _ in records:
        same_folder = os.path.exists(dest) and os.path.samefile(folder, dest)
        for name, data in units_of(folder, first["study_digest"]).items():
            earlier = have.get(name, copies.get(name, (None, data))[1])
            if earlier != data:
                raise InputError(f"{os.path.join(folder, name)}: differs from the unit of the "
                                 "same name elsewhere in the merge: not one study")
            if not same_folder and name not in have:
                copies[name] = (os.path.join(folder, name), data)
    return first, have, copies


def write_atomically(path, data):
    temporary = os.path.join(os.path.dirname(path), f".{os.path.basename(path)}.tmp")
    try:
        with open(temporary, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(temporary, path)
    except BaseException:
        if os.path.lexists(temporary):
            os.unlink(temporary)
        raise


def merge(dest, sources):
    first, have, copies = plan(dest, sources)
    created = not os.path.exists(dest)
    written = []
    try:
        os.makedirs(dest, exist_ok=True)
        for name, (_, data) in sorted(copies.items()):
            write_atomically(os.path.join(dest, name), data)
            written.append(name)
        units = sorted(set(have) | set(copies))
        merged = {k: first[k] for k in ("format", "version", "program", "arguments", "outputs",
                                        "provenance", "settings", "study", "study_digest")
                  if k in first}
        merged.update({"state": "partial", "files": units, "units": units})
        write_atomically(os.path.join(dest, RECORD),
                         (json.dumps(merged, indent=1, sort_keys=True) + "\n").encode())
    except BaseException:
        for name in written:  # what this merge added goes again
            os.unlink(os.path.join(dest, name))
        if created:
            try:
                os.rmdir(dest)
            except OSError:
                pass
        raise
    return len(units)


def main(argv):
    if len(argv) < 2:
        print(f"usage: {PROGRAM} DEST SRC [SRC...]", file=sys.stderr)
        return 2
    try:
        count = merge(argv[0], argv[1:])
    except InputError as e:
        print(f"{PROGRAM}: error: {e}".replace("\n", "\\n"), file=sys.stderr)
        return 2
    except OSError as e:
        where = f"{e.filename}: " if e.filename else ""
        print(f"{PROGRAM}: error: {where}{e.strerror or e}", file=sys.stderr)
        return 1
    print(f"{PROGRAM}: {count} units in {argv[0]}; run the study's command with --resume there")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
