#!/usr/bin/env python3
"""Regenerate the measured tables of a report from the experiments' CSVs, so
the write-up never drifts from the code.

A report marks each generated block with a pair of HTML comments:

    <!-- BEGIN csv results/riccati_accuracy/summary.csv columns=solver,problem where=problem:scalar -->
    ...replaced...
    <!-- END -->

`columns=` (optional) selects and orders columns; `where=COLUMN:VALUE`
(optional, repeatable with `;`; VALUE may be a shell-style pattern such as
`*_orientation_*`) keeps matching rows. Paths are relative to the repository
root. A missing CSV leaves a note in the block instead of a table, and the
script exits 1 so that CI notices.

A single number in running text is marked the same way, inline:

    <!-- value results/bench/per_step_cost.csv column=n48_us where=solver:lyapunov-negative;mode:cold -->...<!-- /value -->

It must select exactly one row, unless `agg=min|max|count` reduces the
matching rows (min/max numerically, ignoring nan). A selection that does not
resolve is reported like a missing CSV.

usage: scripts/fill_report.py REPORT.md [REPORT.md ...]
"""
import csv
import fnmatch
import math
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BLOCK = re.compile(r"(<!-- BEGIN csv (\S+)([^>]*)-->\n)(.*?)(<!-- END -->)", re.S)
VALUE = re.compile(r"(<!-- value (\S+)([^>]*)-->)(.*?)(<!-- /value -->)", re.S)


def options(text):
    out = {}
    for key, value in re.findall(r"(\w+)=(\S+)", text):
        out[key] = value
    return out


def selected_rows(path, opts):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for cond in filter(None, opts.get("where", "").split(";")):
        col, value = cond.split(":", 1)
        rows = [r for r in rows if r.get(col) is not None and fnmatch.fnmatchcase(r[col], value)]
    return rows


def single_value(path, opts):
    """The value a `value` marker selects, or None (with the reason) if it does not resolve."""
    rows = selected_rows(path, opts)
    column, agg = opts.get("column"), opts.get("agg")
    if agg == "count":
        return str(len(rows)), None
    if not column or any(column not in r for r in rows):
        return None, f"no column {column!r}"
    if agg in ("min", "max"):
        numbers = [float(r[column]) for r in rows if r[column] not in ("", "nan")]
        numbers = [x for x in numbers if not math.isnan(x)]
        if not numbers:
            return None, "no numeric rows"
        best = min(numbers) if agg == "min" else max(numbers)
        return next(r[column] for r in rows if r[column] not in ("", "nan") and float(r[column]) == best), None
    if len(rows) != 1:
        return None, f"{len(rows)} rows match (need exactly 1, or agg=)"
    return rows[0][column], None


def markdown_table(path, opts):
    rows = selected_rows(path, opts)
    header = opts["columns"].split(",") if "columns" in opts else (list(rows[0].keys()) if rows else [])
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(r.get(c, "") for c in header) + " |")
    return "\n".join(lines) + "\n"


def fill(report):
    text = report.read_text()
    missing = []

    def replace(match):
        start, rel, rest, _, end = match.groups()
        path = ROOT / rel
        if not path.exists():
            missing.append(rel)
            return f"{start}_(not generated yet: run `./qsddre reproduce` to produce `{rel}`)_\n{end}"
        return start + markdown_table(path, options(rest)) + end

    def replace_value(match):
        start, rel, rest, _, end = match.groups()
        path = ROOT / rel
        if not path.exists():
            missing.append(rel)
            return f"{start}_(not generated yet)_{end}"
        value, why = single_value(path, options(rest))
        if value is None:
            missing.append(f"{rel} ({rest.strip()}): {why}")
            return f"{start}_(unresolved: {why})_{end}"
        return start + value + end

    new = VALUE.sub(replace_value, BLOCK.sub(replace, text))
    report.write_text(new)
    return missing


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    missing = []
    for name in sys.argv[1:]:
        missing += fill(pathlib.Path(name))
    for m in missing:
        print(f"fill_report: missing {m}", file=sys.stderr)
    sys.exit(1 if missing else 0)


if __name__ == "__main__":
    main()
