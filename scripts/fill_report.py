#!/usr/bin/env python3
"""Regenerate the measured tables of a report from the experiments' CSVs, so
the write-up never drifts from the code.

A report marks each generated block with a pair of HTML comments:

    <!-- BEGIN csv results/riccati_accuracy/summary.csv columns=solver,problem where=problem:scalar -->
    ...replaced...
    <!-- END -->

`columns=` (optional) selects and orders columns; `where=COLUMN:VALUE`
(optional, repeatable with `;`) keeps matching rows. Paths are relative to
the repository root. A missing CSV leaves a note in the block instead of a
table, and the script exits 1 so that CI notices.

usage: scripts/fill_report.py REPORT.md [REPORT.md ...]
"""
import csv
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BLOCK = re.compile(r"(<!-- BEGIN csv (\S+)([^>]*)-->\n)(.*?)(<!-- END -->)", re.S)


def options(text):
    out = {}
    for key, value in re.findall(r"(\w+)=(\S+)", text):
        out[key] = value
    return out


def markdown_table(path, opts):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    header = opts["columns"].split(",") if "columns" in opts else (list(rows[0].keys()) if rows else [])
    for cond in filter(None, opts.get("where", "").split(";")):
        col, value = cond.split(":", 1)
        rows = [r for r in rows if r.get(col) == value]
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

    new = BLOCK.sub(replace, text)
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
