"""Readers and statistics of the swing-up runs (Figs. 4-9 of Morimoto & Doya, 2005).

Reads the output folders of build/bin/pendulum_swingup and cartpole_swingup (summary.json,
learning_curves.csv, surface.csv, controller-<k>.json) and computes the statistics that the plot
scripts draw and write and that reproduce.py reports. Every reader raises InputError for a
missing or malformed input.
"""

import math
import os

import numpy as np

from .files import InputError, is_number, load_object, read_csv

# The four learning schemes in the order of the panels of the paper's Fig. 4.
SCHEMES = ("adc", "ac", "vg-robust", "vg-standard")
SCHEME_TITLES = {
    "adc": "actor-disturber-critic",
    "ac": "actor-critic",
    "vg-robust": "value-gradient robust policy",
    "vg-standard": "value-gradient standard policy",
}
# In the report's sentences.
SCHEME_NAMES = {"adc": "actor-disturber-critic", "ac": "actor-critic",
                "vg-robust": "value-gradient robust", "vg-standard": "value-gradient standard"}
PAIR_SCHEMES = ("vg-robust", "vg-standard")  # robust and standard value-gradient (Figs. 5, 7-9)
PAIR_NAMES = {"vg-robust": "robust", "vg-standard": "standard"}
PAIR_COLORS = {"vg-robust": "C0", "vg-standard": "C1"}

# Fig. 4 smoothing and the "learned" threshold of the report.
SMOOTH_WINDOW = 20       # trials of the trailing moving average
UP_THRESHOLD = 10.0      # s: the trial at which the (smoothed) mean curve first exceeds this

# Regions of the state space used for the statistics of Figs. 5 and 6 (θ wrapped to [-π, π]).
UPRIGHT_THETA = math.pi / 4       # |θ| <= π/4 (the t_up region)
BOTTOM_THETA = 3 * math.pi / 4    # |θ| >= 3π/4
SLOW_THETA_DOT = math.pi / 2      # |θ̇| <= π/2 rad/s in both regions


def read_pair(robust, standard, task=None):
    """{scheme: (summary, controller_files)} of a vg-robust and a vg-standard folder, each checked
    for its scheme and, when given, its task."""
    out = {}
    for scheme, d in zip(PAIR_SCHEMES, (robust, standard)):
        s = read_summary(d, scheme)
        if task is not None and s.get("task") != task:
            raise InputError(f"{d} holds task {s.get('task')}, not {task}")
        out[scheme] = (s, controller_files(d, s))
    return out


def controller_files(folder, summary):
    """(per_controller entry, controller file) of every controller a run kept, checked to exist."""
    out = []
    for c in summary["per_controller"]:
        path = os.path.join(folder, f"controller-{int(c.get('index', len(out)))}.json")
        if not os.path.isfile(path):
            raise InputError(f"missing file {path}")
        out.append((c, path))
    return out


# --------------------------------------------------------------------------------------------
# readers


def read_summary(folder, scheme=None):
    """summary.json of a pendulum_swingup or cartpole_swingup folder, checked for the keys the
    figures use (and, when given, for its scheme)."""
    if not os.path.isdir(folder):
        raise InputError(f"no such folder {folder}")
    path = os.path.join(folder, "summary.json")
    s = load_object(path)
    for key in ("scheme", "trials", "controllers", "seed", "per_controller"):
        if key not in s:
            raise InputError(f"{path}: missing key {key}")
    if s["scheme"] not in SCHEMES:
        raise InputError(f"{path}: unknown scheme {s['scheme']!r}")
    if scheme is not None and s["scheme"] != scheme:
        raise InputError(f"{folder} holds scheme {s['scheme']}, expected {scheme}")
    per = s["per_controller"]
    if not isinstance(per, list) or not per:
        raise InputError(f"{path}: per_controller is not a non-empty list")
    for k, c in enumerate(per):
        if not isinstance(c, dict) or not is_number(c.get("seed")) or \
                not isinstance(c.get("t_up"), list) or not all(map(is_number, c["t_up"])):
            raise InputError(f"{path}: per_controller[{k}] lacks a seed or a list of numbers t_up")
    s["_path"] = path
    return s


def gamma_text(summary):
    g = summary.get("gamma")
    if g in ("inf", None) or (isinstance(g, float) and math.isinf(g)):
        return "∞"
    return f"{g:g}" if is_number(g) else str(g)


def seeds_text(summary):
    """'seeds 1-10' (or a list) of the controllers of a run."""
    seeds = [int(c["seed"]) for c in summary["per_controller"]]
    if len(seeds) > 1 and seeds == list(range(seeds[0], seeds[0] + len(seeds))):
        return f"seeds {seeds[0]}-{seeds[-1]}"
    return ("seed " if len(seeds) == 1 else "seeds ") + ", ".join(map(str, seeds))


def read_learning_curves(folder):
    """(trials [N], t_up [N × K]) from learning_curves.csv (columns trial, c0..c{K-1}, mean)."""
    path = os.path.join(folder, "learning_curves.csv")
    header, data = read_csv(path, ["trial", "c0"])
    cols = [j for j, h in enumerate(header) if h.startswith("c") and h[1:].isdigit()]
    trials, t_up = data[:, header.index("trial")], data[:, cols]
    if not np.all(np.isfinite(trials)) or np.any(np.diff(trials) <= 0):
        raise InputError(f"{path}: column trial is not finite and increasing")
    if not np.all(np.isfinite(t_up)) or np.any(t_up < 0):
        raise InputError(f"{path}: t_up values must be finite and >= 0")
    return trials, t_up


def read_surface(folder):
    """surface.csv on its grid: dict theta [nθ], theta_dot [nθ̇], V/u/w [nθ̇ × nθ]."""
    path = os.path.join(folder, "surface.csv")
    names = ["theta", "theta_dot", "V", "u", "w"]
    header, data = read_csv(path, names)
    col = {n: data[:, header.index(n)] for n in names}
    theta = np.unique(col["theta"])
    theta_dot = np.unique(col["theta_dot"])
    if len(theta) < 3 or len(theta_dot) < 3 or len(theta) * len(theta_dot) != len(data):
        raise InputError(f"{path}: the points do not form a full theta × theta_dot grid")
    out = {"theta": theta, "theta_dot": theta_dot, "path": path}
    i = np.searchsorted(theta_dot, col["theta_dot"])
    j = np.searchsorted(theta, col["theta"])
    for n in ("V", "u", "w"):
        grid = np.full((len(theta_dot), len(theta)), np.nan)
        grid[i, j] = col[n]
        if not np.all(np.isfinite(grid)):
            raise InputError(f"{path}: column {n} has missing or non-finite values")
        out[n] = grid
    return out


# --------------------------------------------------------------------------------------------
# statistics


def smooth(y, window=SMOOTH_WINDOW):
    """Trailing moving average along axis 0 (the first window-1 points average what exists)."""
    y = np.asarray(y, dtype=float)
    c = np.cumsum(y, axis=0)
    out = np.empty_like(c)
    n = y.shape[0]
    for i in range(n):
        lo = i - window
        out[i] = (c[i] - (c[lo] if lo >= 0 else 0.0)) / (i + 1 if lo < 0 else window)
    return out


def first_above(trials, y, threshold=UP_THRESHOLD):
    """First trial at which y exceeds threshold, None if never."""
    idx = np.nonzero(np.asarray(y) > threshold)[0]
    return int(trials[idx[0]]) if len(idx) else None


def learning_stats(folder):
    """Fig. 4 numbers of one scheme folder."""
    s = read_summary(folder)
    trials, t_up = read_learning_curves(folder)
    mean = t_up.mean(axis=1)
    last = min(100, len(trials))
    per_last = t_up[-last:].mean(axis=0)
    return {
        "scheme": s["scheme"],
        "gamma": gamma_text(s),
        "controllers": int(t_up.shape[1]),
        "trials": int(len(trials)),
        "seeds": seeds_text(s),
        "mean_last_100": float(mean[-last:].mean()),
        "last_n": last,
        "per_controller_last_100": [float(x) for x in per_last],
        "min_controller_last_100": float(per_last.min()),
        "first_above_smoothed": first_above(trials, smooth(mean)),
        "first_above_raw": first_above(trials, mean),
        "failures": [int(c.get("failures", 0)) for c in s["per_controller"]],
        # learners whose learning diverged: left out of the curves and the means above
        "diverged": [{"seed": int(d["seed"]), "trials_learned": int(d["trials_learned"])}
                     for d in s.get("diverged", [])],
    }


def region_masks(surface):
    """Boolean grids: near upright (|θ| <= π/4) and near the bottom (|θ| >= 3π/4), |θ̇| <= π/2."""
    th, thd = np.meshgrid(surface["theta"], surface["theta_dot"])
    slow = np.abs(thd) <= SLOW_THETA_DOT + 1e-9
    up = (np.abs(th) <= UPRIGHT_THETA + 1e-9) & slow
    bottom = (np.abs(th) >= BOTTOM_THETA - 1e-9) & slow
    return up, bottom


def value_at(surface, key, theta, theta_dot):
    """Grid value nearest to (theta, theta_dot) (theta wrapped; ±π both mean the bottom)."""
    th = surface["theta"]
    wrapped = math.atan2(math.sin(theta), math.cos(theta))
    dist = np.abs(np.angle(np.exp(1j * (th - wrapped))))
    j = int(np.argmin(dist))
    i = int(np.argmin(np.abs(surface["theta_dot"] - theta_dot)))
    return float(surface[key][i, j]), float(th[j]), float(surface["theta_dot"][i])


def value_stats(surface):
    """Fig. 5 numbers of a value function on its grid."""
    V = surface["V"]
    dth = np.gradient(V, surface["theta"], axis=1)
    dthd = np.gradient(V, surface["theta_dot"], axis=0)
    up, bottom = region_masks(surface)
    v_up = value_at(surface, "V", 0.0, 0.0)[0]
    # θ = π and θ = -π are the same state; the grid holds both: average them.
    v_bot = 0.5 * (value_at(surface, "V", math.pi, 0.0)[0] + value_at(surface, "V", -math.pi, 0.0)[0])
    g_up = float(np.mean(np.abs(dth[up])))
    g_bot = float(np.mean(np.abs(dth[bottom])))
    return {
        "V_upright": v_up,
        "V_bottom": v_bot,
        "V_min": float(V.min()),
        "V_max": float(V.max()),
        "dVdtheta_upright": g_up,
        "dVdtheta_bottom": g_bot,
        "grad_upright": float(np.mean(np.hypot(dth, dthd)[up])),
        "grad_bottom": float(np.mean(np.hypot(dth, dthd)[bottom])),
        "ridge_ratio": g_up / g_bot if g_bot > 0 else None,
    }


def policy_stats(surface):
    """Fig. 6 numbers: mean |u| and |w| near upright, near the bottom and over the grid."""
    up, bottom = region_masks(surface)
    out = {}
    for key in ("u", "w"):
        a = np.abs(surface[key])
        out[f"{key}_abs_upright"] = float(a[up].mean())
        out[f"{key}_abs_bottom"] = float(a[bottom].mean())
        out[f"{key}_abs_all"] = float(a.mean())
        out[f"{key}_abs_max"] = float(a.max())
    for key in ("u", "w"):
        i, j = np.unravel_index(int(np.argmax(np.abs(surface[key]))), surface[key].shape)
        out[f"{key}_abs_max_at"] = [float(surface["theta"][j]), float(surface["theta_dot"][i])]
    # Where the disturbance is concentrated: share of Σ|w| in the upright region vs its share of
    # the grid area.
    a = np.abs(surface["w"])
    total = float(a.sum())
    out["w_share_upright"] = float(a[up].sum()) / total if total > 0 else None
    out["area_share_upright"] = float(up.sum()) / up.size
    return out


def region_text():
    return ("near upright: |θ| ≤ π/4, |θ̇| ≤ π/2; near the bottom: |θ| ≥ 3π/4, |θ̇| ≤ π/2 "
            "(θ wrapped)")


def surface_facts(summary, folder):
    """What the statistics of a surface.csv (Figs. 5, 6) are of: controller 0 of the run."""
    return {"folder": os.path.abspath(folder), "gamma": gamma_text(summary), "controller": 0,
            "seed": summary["per_controller"][0]["seed"], "trials": summary["trials"]}
