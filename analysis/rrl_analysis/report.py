"""Markdown for report.md: number formats, tables, inline commands and the settings table that
compares the paper's printed learning settings with ours (both read from the summaries)."""

import json
import os

from . import REPO
from .files import InputError
from .runner import command_text

DEVIATIONS = os.path.join(REPO, "docs", "DEVIATIONS.md")
NOT_SETTINGS = ("scheme",)  # in the settings objects, but it names the run


def fmt(x, digits=5):
    if x is None:
        return "—"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    if x != 0 and (abs(x) < 1e-3 or abs(x) >= 1e5):
        return f"{x:.2e}"
    return f"{x:.{digits}g}"


def pct(x):
    return "—" if x is None else f"{100 * x:.2f} %"


def rel(learned, exact):
    if learned is None or exact is None or exact == 0:
        return None
    return abs(learned - exact) / abs(exact)


def setting_text(x):
    return fmt(x) if isinstance(x, (int, float)) or x is None else str(x)


def md_table(columns, rows):
    def cell(c):
        return str(c).replace("|", "\\|").replace("\n", " ")
    out = ["| " + " | ".join(map(cell, columns)) + " |",
           "|" + "|".join("---" for _ in columns) + "|"]
    out += ["| " + " | ".join(cell(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def bullets(items):
    return [f"- {d}" for d in items]


def seeds_range(seeds):
    if seeds and seeds == list(range(seeds[0], seeds[0] + len(seeds))):
        return f"{seeds[0]}..{seeds[-1]}" if len(seeds) > 1 else str(seeds[0])
    return ", ".join(map(str, seeds))


def then(parts):
    """Commands (argv lists, shown as inline code) and words (str), joined by '; then '."""
    return "; then ".join(p if isinstance(p, str) else f"`{command_text(p)}`" for p in parts)


# --- the learning settings: the paper's and ours -----------------------------------------------


def printed_settings(summary, experiment):
    """The paper's learning settings next to summary["settings"]: summary["printed_settings"]
    (null: not printed), which the programs write from the recipes of include/rrl/recipes/."""
    if "printed_settings" not in summary:
        raise InputError(f"{experiment}: summary.json has no \"printed_settings\" (written by an "
                         "older rrl: run the experiment again)")
    return summary["printed_settings"] or {}


def deviation_anchors():
    """The section anchors of docs/DEVIATIONS.md (its ## and ### headings)."""
    with open(DEVIATIONS, encoding="utf-8") as f:
        return {line.lstrip("#").strip() for line in f if line.startswith(("## ", "### "))}


def deviation_link(anchor, report_dir):
    """A link to a section of docs/DEVIATIONS.md, relative to the report."""
    target = os.path.relpath(DEVIATIONS, report_dir).replace(os.sep, "/")
    return f"[DEVIATIONS.md#{anchor}]({target}#{anchor})"


def _joined(values, missing):
    """One text when all `values` (per run) agree, else 'run value, ...'."""
    def text(v):
        return missing if v is None else setting_text(v)
    if len(set(map(json.dumps, values.values()))) == 1:
        return text(next(iter(values.values())))
    return ", ".join(f"{k} {text(v)}" for k, v in values.items())


def settings_rows(summaries, experiment, report_dir, also_link=()):
    """Rows [setting, paper, ours, note] of the settings of `summaries` ({run: summary}). The
    note marks **differs** and links to docs/DEVIATIONS.md for a setting that differs or that
    the paper does not print (and for those in `also_link`)."""
    ours = {k: s.get("settings") or {} for k, s in summaries.items()}
    printed = {k: printed_settings(s, experiment) for k, s in summaries.items()}
    keys = [k for k in dict.fromkeys(key for p in printed.values() for key in p)
            if k not in NOT_SETTINGS]
    anchors = deviation_anchors()
    rows = []
    for key in keys:
        values = {k: v[key] for k, v in ours.items() if key in v}
        if not values:
            continue
        paper = {k: printed[k].get(key) for k in values}
        differs = any(paper[k] is not None and values[k] != paper[k] for k in values)
        unprinted = all(p is None for p in paper.values())
        note = ["**differs**"] if differs else []
        if key in anchors and (differs or unprinted or key in also_link):
            note.append(deviation_link(key, report_dir))
        elif unprinted:  # a choice where the paper is silent
            note.append(deviation_link("paper-silent", report_dir))
        rows.append([key, _joined(paper, "not given"), _joined(values, "—"), "; ".join(note)])
    return rows
