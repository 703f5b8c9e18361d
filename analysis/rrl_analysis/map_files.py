"""The reader and statistics of a robustness map's map.json (robustness_search map,
docs/FORMATS.md#robustness-map): checked against the format, then summarised per group (the
share of points that succeed, the boundary at the nominal y, the difference of two groups),
for plot_maps.py and the report (maps.py)."""

import math
import os

import numpy as np

from .files import InputError, get, is_number, load_json

FORMAT, VERSION = "rrl-robustness-map", 1
# How a parameter's name is shown (its unit and description are the map's own: map.json's axes,
# from the plant's parameters()).
SYMBOLS = {"mu": "μ", "mp": "m_p", "mc": "m_c", "mu_p": "μ_p", "mu_c": "μ_c"}
AT_LEAST = 0.5     # a point "succeeds" for a group when its success rate is at least this
EPS = 1e-9

# ------------------------------------------------------------------------------


def parameter_label(axis, long=True):
    """'pendulum mass m [kg]' (long) or 'm [kg]', from a map's axis (x or y)."""
    symbol, unit, what = parameter_symbol(axis["name"]), axis.get("unit"), axis.get("description")
    text = f"{what} {symbol}" if long and what else symbol
    return text + (f" [{unit}]" if unit else "")


def parameter_symbol(name):
    return SYMBOLS.get(name, name)


def parameter_value(axis, value):
    """'m = 1 kg', 'μ = 0.01', for a map's axis (x or y)."""
    unit = axis.get("unit")
    return f"{parameter_symbol(axis['name'])} = {value:g}" + (f" {unit}" if unit else "")


def angle_text(theta):
    """An angle as a multiple of π when it is one (5π/6, π, 0), else in rad."""
    if theta is None:
        return "—"
    for den in range(1, 13):
        num = theta / math.pi * den
        if abs(num - round(num)) < 1e-9:
            num = int(round(num))
            if num == 0:
                return "0"
            top = {1: "π", -1: "-π"}.get(num, f"{num}π")
            return top if den == 1 else f"{top}/{den}"
    return f"{theta:.3g} rad"


def starts_text(starts):
    if "tests" in starts:
        return (f"from {starts['tests']} random starts θ(0) ~ U(-π, π) per controller and point "
                f"(seed {starts.get('seed', '—')})")
    return (f"from rest at θ(0) = {angle_text(starts['theta0'])}, one trial per controller and "
            "point")


def _number(x, what, path, none=False):
    if x is None and none:
        return math.nan
    if not is_number(x):
        raise InputError(f"{path}: {what} is not a finite number ({x!r})")
    return float(x)


def _int(x, what, path, low=0):
    if isinstance(x, bool) or not isinstance(x, int) or x < low:
        raise InputError(f"{path}: {what} is not an integer >= {low} ({x!r})")
    return x


def _axis(data, key, path):
    a = get(data, key, where=path)
    if not isinstance(a, dict) or not isinstance(a.get("name"), str) or not a["name"]:
        raise InputError(f"{path}: {key} has no name")
    values = get(a, "values", where=f"{path}: {key}")
    if not isinstance(values, list) or not values:
        raise InputError(f"{path}: {key}.values is not a non-empty list")
    values = [_number(v, f"{key}.values[{i}]", path) for i, v in enumerate(values)]
    if len(set(values)) != len(values):
        raise InputError(f"{path}: {key}.values repeats a value")
    order = np.argsort(values)
    return {"name": a["name"], "unit": a.get("unit"), "description": a.get("description"),
            "values": [values[i] for i in order],
            "nominal": _number(a.get("nominal"), f"{key}.nominal", path)}


def _index(values, v):
    """The index of `v` in the (sorted) axis values; None when it is none of them."""
    i = int(np.argmin(np.abs(np.array(values) - v)))
    return i if abs(values[i] - v) <= EPS * max(1.0, abs(v)) else None


def _groups(data, path):
    controllers = get(data, "controllers", where=path)
    if not isinstance(controllers, list) or not controllers:
        raise InputError(f"{path}: controllers is not a non-empty list")
    groups = get(data, "groups", where=path)
    if not isinstance(groups, list) or not groups:
        raise InputError(f"{path}: groups is not a non-empty list")
    out = []
    for k, g in enumerate(groups):
        if not isinstance(g, dict) or not isinstance(g.get("name"), str) or \
                not isinstance(g.get("controllers"), list) or not g["controllers"]:
            raise InputError(f"{path}: groups[{k}] lacks a name or its controllers")
        members = []
        for i in g["controllers"]:
            if isinstance(i, bool) or not isinstance(i, int) or not 0 <= i < len(controllers) \
                    or not isinstance(controllers[i], dict):
                raise InputError(f"{path}: groups[{k}] names controller {i!r}, not one of the "
                                 f"{len(controllers)}")
            members.append(controllers[i])
        schemes = sorted({str(c.get("scheme")) for c in members})
        seeds = [c.get("seed") for c in members]
        out.append({"name": g["name"], "folder": g.get("folder"), "controllers": len(members),
                    "indices": list(g["controllers"]), "schemes": schemes,
                    "seeds": seeds if all(is_number(s) for s in seeds) else None,
                    "parameters": members[0].get("parameters") or {}})
    return out


def _points(data, groups, x, y, path):
    nx, ny = len(x["values"]), len(y["values"])
    shape = (len(groups), nx, ny)
    rate, successes, tests = np.full(shape, np.nan), np.zeros(shape, int), np.zeros(shape, int)
    points = get(data, "points", where=path)
    if not isinstance(points, list) or len(points) != len(groups) * nx * ny:
        raise InputError(f"{path}: points has {len(points) if isinstance(points, list) else 0} "
                         f"entries, the groups and axes make {len(groups) * nx * ny}")
    for k, p in enumerate(points):
        where = f"points[{k}]"
        if not isinstance(p, dict):
            raise InputError(f"{path}: {where} is not an object")
        g = p.get("group")
        if isinstance(g, bool) or not isinstance(g, int) or not 0 <= g < len(groups):
            raise InputError(f"{path}: {where}.group {g!r} is not a group's index")
        i = _index(x["values"], _number(p.get("x"), f"{where}.x", path))
        j = _index(y["values"], _number(p.get("y"), f"{where}.y", path))
        if i is None or j is None:
            raise InputError(f"{path}: {where} ({p.get('x')}, {p.get('y')}) is not on the grid")
        if not math.isnan(rate[g, i, j]):
            raise InputError(f"{path}: {where} repeats the point ({p['x']}, {p['y']}) of group "
                             f"{g}")
        r = _number(p.get("success_rate"), f"{where}.success_rate", path)
        if not 0.0 <= r <= 1.0:
            raise InputError(f"{path}: {where}.success_rate {r} is not in [0, 1]")
        rate[g, i, j] = r
        tests[g, i, j] = _int(p.get("tests"), f"{where}.tests", path, 1)
        successes[g, i, j] = _int(p.get("successes"), f"{where}.successes", path)
    return rate, successes, tests


def _curves(data, groups, y, path):
    """Per group: the boundary's mean, min, max (NaN: no controller passes at its nominal x),
    failing_at_nominal per y (sorted y), per-controller values (NaN: null)."""
    ny = len(y["values"])
    curves = get(data, "curves", where=path)
    if not isinstance(curves, list) or len(curves) != len(groups) * ny:
        raise InputError(f"{path}: curves has {len(curves) if isinstance(curves, list) else 0} "
                         f"entries, the groups and y values make {len(groups) * ny}")
    out = [{"mean": np.full(ny, np.nan), "min": np.full(ny, np.nan), "max": np.full(ny, np.nan),
            "failing": np.full(ny, -1), "values": np.full((ny, g["controllers"]), np.nan)}
           for g in groups]
    for k, c in enumerate(curves):
        where = f"curves[{k}]"
        if not isinstance(c, dict):
            raise InputError(f"{path}: {where} is not an object")
        g = c.get("group")
        if isinstance(g, bool) or not isinstance(g, int) or not 0 <= g < len(groups):
            raise InputError(f"{path}: {where}.group {g!r} is not a group's index")
        j = _index(y["values"], _number(c.get("y"), f"{where}.y", path))
        if j is None or out[g]["failing"][j] >= 0:
            raise InputError(f"{path}: {where}.y {c.get('y')!r} is not a y value or repeats one")
        for key in ("mean", "min", "max"):
            out[g][key][j] = _number(c.get(key), f"{where}.{key}", path, none=True)
        out[g]["failing"][j] = _int(c.get("failing_at_nominal"), f"{where}.failing_at_nominal",
                                    path)
        values = c.get("values")
        if not isinstance(values, list) or len(values) != groups[g]["controllers"]:
            raise InputError(f"{path}: {where}.values is not one value per controller of its "
                             "group")
        out[g]["values"][j] = [_number(v, f"{where}.values", path, none=True) for v in values]
    return out


def read(folder):
    """map.json of `folder` (the output of robustness_search map --out FOLDER), checked; the
    success rates as arrays [group, x, y] on the sorted axes, the boundary per group."""
    path = os.path.join(folder, "map.json")
    if not os.path.isfile(path):
        raise InputError(f"{path} not found (run robustness_search map ... --out {folder})")
    data = load_json(path)
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise InputError(f"{path}: not a robustness map (format {FORMAT!r} expected)")
    if data.get("version") != VERSION:
        raise InputError(f"{path}: version {data.get('version')!r}, this script reads version "
                         f"{VERSION}")
    starts = get(data, "starts", where=path)
    if not isinstance(starts, dict) or not ("tests" in starts or is_number(starts.get("theta0"))):
        raise InputError(f"{path}: starts names neither tests nor theta0")
    groups = _groups(data, path)
    x, y = _axis(data, "x", path), _axis(data, "y", path)
    rate, successes, tests = _points(data, groups, x, y, path)
    boundary = get(data, "boundary", where=path)
    if boundary is not None and not isinstance(boundary, dict):
        raise InputError(f"{path}: boundary is neither an object nor null")
    return {"path": path, "folder": folder, "task": data.get("task"), "groups": groups,
            "x": x, "y": y, "starts": starts, "duration": data.get("duration"),
            "success_time": data.get("success_time"), "boundary": boundary,
            "command_line": (data.get("provenance") or {}).get("command_line"),
            "rate": rate, "successes": successes, "tests": tests,
            "curves": None if boundary is None else _curves(data, groups, y, path)}


def _none(x):
    """NaN -> None, numpy scalars -> float (for JSON)."""
    return None if x is None or (isinstance(x, float) and math.isnan(x)) else float(x)


def _boundary_at(curve, j, y, top, xtol):
    ok = curve["values"][j][~np.isnan(curve["values"][j])]
    return {"y": y["values"][j], "mean": _none(curve["mean"][j]), "min": _none(curve["min"][j]),
            "max": _none(curve["max"][j]), "passing": int(ok.size),
            "failing_at_nominal": int(curve["failing"][j]),
            "at_upper_end": int(np.sum(ok >= top - max(xtol, EPS))),
            "values": [_none(v) for v in curve["values"][j]]}


def stats(data):
    """The numbers that the report reads (also drawn): per group the share of the map's points
    it succeeds on (success rate >= 50 %), its mean success rate, the rate at the grid point
    closest to the training plant, the boundary at the y value closest to the training y; the
    first group minus the second."""
    x, y, rate = data["x"], data["y"], data["rate"]
    ix = int(np.argmin(np.abs(np.array(x["values"]) - x["nominal"])))
    jy = int(np.argmin(np.abs(np.array(y["values"]) - y["nominal"])))
    boundary = data["boundary"]
    xtol = (boundary or {}).get("xtol") if is_number((boundary or {}).get("xtol")) else 0.0
    top = max(x["values"])
    groups = []
    for g, group in enumerate(data["groups"]):
        r = rate[g]
        st = {"name": group["name"], "folder": group["folder"], "schemes": group["schemes"],
              "controllers": group["controllers"], "seeds": group["seeds"],
              "points": int(r.size), "mean_success_rate": float(r.mean()),
              "fraction_points_at_least_50": float(np.mean(r >= AT_LEAST - EPS)),
              "fraction_points_all": float(np.mean(r >= 1.0 - EPS)),
              "fraction_points_none": float(np.mean(r <= EPS)),
              "success_rate_at_nominal": float(r[ix, jy]),
              "boundary_at_nominal_y": None, "boundary_mean_over_y": None,
              "boundary_y_without_passing": None}
        if data["curves"] is not None:
            c = data["curves"][g]
            st["boundary_at_nominal_y"] = _boundary_at(c, jy, y, top, xtol)
            defined = c["mean"][~np.isnan(c["mean"])]
            st["boundary_mean_over_y"] = float(defined.mean()) if defined.size else None
            st["boundary_y_without_passing"] = int(np.sum(np.isnan(c["mean"])))
        groups.append(st)
    difference = None
    if len(groups) >= 2:
        d = rate[0] - rate[1]
        difference = {"first": groups[0]["name"], "second": groups[1]["name"],
                      "mean": float(d.mean()), "min": float(d.min()), "max": float(d.max()),
                      "fraction_points_first_ahead": float(np.mean(d > EPS)),
                      "fraction_points_second_ahead": float(np.mean(d < -EPS)),
                      "fraction_points_equal": float(np.mean(np.abs(d) <= EPS))}
    axis = {k: {"name": data[k]["name"], "unit": data[k]["unit"],
                "description": data[k]["description"], "label": parameter_label(data[k]),
                "lo": min(data[k]["values"]), "hi": max(data[k]["values"]),
                "n": len(data[k]["values"]), "nominal": data[k]["nominal"]} for k in ("x", "y")}
    return {"file": os.path.abspath(data["path"]), "task": data["task"],
            "command_line": data["command_line"], "x": axis["x"], "y": axis["y"],
            "starts": data["starts"], "starts_text": starts_text(data["starts"]),
            "duration": data["duration"], "success_time": data["success_time"],
            "boundary": boundary, "at_least": AT_LEAST,
            "nominal_point": {"x": x["values"][ix], "y": y["values"][jy]},
            "groups": groups, "difference": difference}


