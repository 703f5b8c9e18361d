"""Files: the one atomic write, and readers that fail with a one-line InputError.

Every file the analysis writes goes through `_write_atomically`: a temporary file in the same
folder, then os.replace, so that a reader never sees half a file.
"""

import csv
import json
import math
import os
import tempfile

import numpy as np


class InputError(Exception):
    """A missing or malformed input file or folder (exit status 2 of the plot scripts)."""


def _write_atomically(path, write, mode):
    """Call write(file) on a temporary file next to `path` opened in `mode`, then rename it."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp",
                               dir=folder)
    try:
        kwargs = {"encoding": "utf-8", "newline": ""} if "b" not in mode else {}
        with os.fdopen(fd, mode, **kwargs) as f:
            write(f)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def write_text(path, text):
    _write_atomically(path, lambda f: f.write(text), "w")


def write_bytes(path, data):
    _write_atomically(path, lambda f: f.write(data), "wb")


def write_json(path, obj):
    write_text(path, json.dumps(obj, indent=1, sort_keys=True, allow_nan=False) + "\n")


def write_csv(path, header, rows):
    """`header` (a comma-separated line) and one line per row, the cells as str() gives them."""
    lines = [header] + [",".join(str(x) for x in row) for row in rows]
    write_text(path, "\n".join(lines) + "\n")


def save_figure(fig, path, dpi=120, tight=None):
    """Save a matplotlib figure as PNG, atomically, and close it; with `tight` (a rect), after
    fig.tight_layout(rect=tight)."""
    import matplotlib.pyplot as plt
    if tight is not None:
        fig.tight_layout(rect=tight)
    _write_atomically(path, lambda f: fig.savefig(f, format="png", dpi=dpi), "wb")
    plt.close(fig)


def load_json(path):
    """The JSON value of `path`; InputError (one line) when it is missing or malformed."""
    if not os.path.isfile(path):
        raise InputError(f"missing file {path}")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise InputError(f"cannot parse {path}: {e}")


def load_object(path):
    """load_json for a file that must hold a JSON object."""
    value = load_json(path)
    if not isinstance(value, dict):
        raise InputError(f"{path} is not a JSON object")
    return value


def get(obj, *keys, where):
    """obj[k1][k2]...; a missing key is an InputError naming its path in `where`."""
    for k in keys:
        try:
            obj = obj[k]
        except (KeyError, IndexError, TypeError):
            raise InputError(f"{where}: missing {'.'.join(map(str, keys))}")
    return obj


def is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def finite_number(x, what, path):
    """float(x) of a finite number; InputError naming `what` in `path` otherwise."""
    if not is_number(x):
        raise InputError(f"{path}: {what} is not a finite number ({x!r})")
    return float(x)


def read_csv(path, required, min_rows=1):
    """(header, float array rows × columns) of a numeric CSV that has the `required` columns;
    empty cells are NaN, blank lines are skipped."""
    if not os.path.isfile(path):
        raise InputError(f"missing file {path}")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = [r for r in csv.reader(f) if r and any(c.strip() for c in r)]
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"cannot read {path}: {e}")
    if len(rows) < 1 + min_rows:
        raise InputError(f"{path} has {max(0, len(rows) - 1)} data row(s), need {min_rows}")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(f"{path} lacks column(s) {', '.join(missing)}")
    data = np.empty((len(rows) - 1, len(header)))
    for i, row in enumerate(rows[1:]):
        if len(row) != len(header):
            raise InputError(f"{path}:{i + 2}: {len(row)} fields, header has {len(header)}")
        for j, cell in enumerate(row):
            try:
                data[i, j] = float(cell) if cell.strip() else math.nan
            except ValueError:
                raise InputError(f"{path}:{i + 2}: not a number: {cell!r}")
    return header, data


def read_columns(path, names, min_rows=1):
    """{name: column as a numpy array} of the `names` columns of a numeric CSV."""
    header, data = read_csv(path, names, min_rows)
    return {n: data[:, header.index(n)] for n in names}
