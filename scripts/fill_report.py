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

The bare word `host` in a marker (`<!-- BEGIN csv results/bench/x.csv host -->`)
says its figures depend on the machine (wall times, benchmark timings): a
missing CSV keeps the block's current text (no failure), and `--check` does
not compare it.

`rounding=COLUMN,COLUMN` on a block (the bare word `rounding` on a value)
says those figures sit at the rounding floor (errors of 1e-16 .. 1e-12, a
quaternion's norm drift, an adaptive integrator's step count at tight
tolerances): their last digits change with the compiler, the build type and
the machine. `--check` compares their numbers to within a factor of 10
(every other character, and every other column, exactly); two numbers
that are both below the double's relative spacing (DBL_EPSILON, 2.2e-16) in
magnitude agree whatever their ratio: such an error is smaller than the
rounding of the result itself, so its digits are noise (a relative error of
9.3e-17 in one build and 3.6e-18 in another). The report says which figures
are marked so.

`floor_rounding=COLUMN,COLUMN floor_where=COLUMN:PATTERN` on a block makes
the cells of the floor_rounding columns rounding figures in the rows that
match floor_where (in both the committed and the new table): a column that
holds measurements in most rows and a figure below its reference's own
floor in some (an error the study itself labels as at the floor) compares
the measurements exactly and the floor-level cells within a factor of 10.

`--check --only EXP,EXP` compares only the blocks and values that read
`results/EXP/...` of a named experiment (a test that re-runs a few of a
report's experiments); every other block and value is listed as "not
checked" (never as agreeing), and a named experiment that no compared block
or value reads is an error.

usage: scripts/fill_report.py [--out DIR] [--results DIR] [--check [--only EXP,...]] REPORT.md [REPORT.md ...]

  (default)      fill each REPORT.md in place
  --out DIR      write the filled copy to DIR/<report path> (e.g. results/papers/nekoo2022/README.md);
                 the committed report is left alone (`./qsddre reproduce` does this)
  --results DIR  read the CSVs named `results/...` from DIR/... instead (a test's scratch directory)
  --check        write nothing; compare every block and value that is not `host` (and whose CSV
                 exists) with the report's committed text (`rounding` figures to within a factor
                 of 10); exit 1 listing each that differs
  --only EXP,...  with --check: compare only what reads results/EXP/ of these experiments; list the
                 rest as not checked; exit 1 if a named experiment has nothing compared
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
    bare = re.sub(r"\w+=\S+", "", text).split()
    out["host"] = "host" in bare
    out["rounding_value"] = "rounding" in bare
    return out


# The double's relative spacing: rounding figures below it carry no digit to compare.
DBL_EPSILON = sys.float_info.epsilon
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def within_a_decade(old, new):
    """Rounding-floor text equal up to its numbers, each within a factor of 10."""
    if old == new:
        return True
    if NUMBER.sub("#", old) != NUMBER.sub("#", new):
        return False
    for a, b in zip(NUMBER.findall(old), NUMBER.findall(new)):
        x, y = float(a), float(b)
        if x == y or max(abs(x), abs(y)) < DBL_EPSILON:  # both below the rounding of the result itself
            continue
        if x * y <= 0 or not (math.isfinite(x) and math.isfinite(y)) or max(abs(x), abs(y)) > 10 * min(abs(x), abs(y)):
            return False
    return True


def row_matches(header, cells, floor_where):
    """True if the row's cell in floor_where's column matches its pattern."""
    if not floor_where:
        return False
    column, pattern = floor_where.split(":", 1)
    values = dict(zip(header, (c.strip() for c in cells)))
    return column in values and fnmatch.fnmatchcase(values[column], pattern)


def tables_agree(old, new, rounding_columns, floor_columns=frozenset(), floor_where=None):
    """A committed table against this run's: equal, except that cells of
    rounding_columns, and cells of floor_columns in rows matching floor_where
    in both tables, need only be within_a_decade."""
    if old == new:
        return True
    if not rounding_columns and not floor_columns:
        return False
    old_rows, new_rows = old.rstrip("\n").split("\n"), new.rstrip("\n").split("\n")
    if len(old_rows) != len(new_rows) or old_rows[0] != new_rows[0]:
        return False
    header = [c.strip() for c in old_rows[0].strip("|").split("|")]
    for o, n in zip(old_rows, new_rows):
        o_cells, n_cells = o.strip("|").split("|"), n.strip("|").split("|")
        if len(o_cells) != len(n_cells):
            return False
        at_floor = row_matches(header, o_cells, floor_where) and row_matches(header, n_cells, floor_where)
        for column, a, b in zip(header, o_cells, n_cells):
            if a == b:
                continue
            rounding = column in rounding_columns or (at_floor and column in floor_columns)
            if not rounding or not within_a_decade(a.strip(), b.strip()):
                return False
    return True


RESULTS = None  # --results DIR: where `results/...` paths resolve
ONLY = None  # --only EXP,...: the experiments whose blocks and values --check compares


def experiment_of(rel):
    """The experiment whose results `rel` reads (`results/EXP/...`), else None."""
    parts = rel.split("/")
    return parts[1] if len(parts) > 2 and parts[0] == "results" else None


def checked(rel):
    return ONLY is None or experiment_of(rel) in ONLY


def csv_path(rel):
    if RESULTS is not None and rel.startswith("results/"):
        return RESULTS / rel[len("results/"):]
    return ROOT / rel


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
    """The filled text of `report`; the problems found; the differences to
    the current text of the blocks `--check` compares; the blocks --only
    leaves out; the experiment of each block and value compared."""
    text = report.read_text()
    missing, differences, unchecked, compared = [], [], [], []

    def left_out(kind, match):
        """A block or value of an experiment --only does not name: kept as committed."""
        unchecked.append(f"{report}: {kind} {match.group(2)} {match.group(3).strip()}".rstrip())
        return match.group(0)

    def replace(match):
        start, rel, rest, old, end = match.groups()
        if not checked(rel):
            return left_out("table", match)
        opts = options(rest)
        path = csv_path(rel)
        if not path.exists():
            if opts["host"]:
                return match.group(0)  # host-dependent figures from another command: keep them
            missing.append(rel)
            return f"{start}_(not generated yet: run `./qsddre reproduce` to produce `{rel}`)_\n{end}"
        new = markdown_table(path, opts)
        rounding = set(filter(None, opts.get("rounding", "").split(",")))
        floor_columns = set(filter(None, opts.get("floor_rounding", "").split(",")))
        floor_where = opts.get("floor_where")
        if bool(floor_columns) != bool(floor_where) or (floor_where and ":" not in floor_where):
            sys.exit(f"fill_report: {report}: table {rel}: floor_rounding=COLUMN,... and "
                     f"floor_where=COLUMN:PATTERN must be given together (got {rest.strip()})")
        if not opts["host"]:
            compared.append(experiment_of(rel))
            if not tables_agree(old, new, rounding, floor_columns, floor_where):
                differences.append(f"{report}: table {rel} {rest.strip()}")
        return start + new + end

    def replace_value(match):
        start, rel, rest, old, end = match.groups()
        if not checked(rel):
            return left_out("value", match)
        opts = options(rest)
        path = csv_path(rel)
        if not path.exists():
            if opts["host"]:
                return match.group(0)
            missing.append(rel)
            return f"{start}_(not generated yet)_{end}"
        value, why = single_value(path, opts)
        if value is None:
            missing.append(f"{rel} ({rest.strip()}): {why}")
            return f"{start}_(unresolved: {why})_{end}"
        agrees = within_a_decade(old, value) if opts["rounding_value"] else value == old
        if not opts["host"]:
            compared.append(experiment_of(rel))
            if not agrees:
                differences.append(f"{report}: value {rel} {rest.strip()}: committed {old!r}, measured {value!r}")
        return start + value + end

    new = VALUE.sub(replace_value, BLOCK.sub(replace, text))
    return new, missing, differences, unchecked, compared


def main():
    global RESULTS, ONLY
    args = sys.argv[1:]
    out_dir, check, reports = None, False, []
    while args:
        a = args.pop(0)
        if a == "--out" and args:
            out_dir = pathlib.Path(args.pop(0))
        elif a == "--results" and args:
            RESULTS = pathlib.Path(args.pop(0)).resolve()
        elif a == "--check":
            check = True
        elif a == "--only" and args:
            ONLY = set(filter(None, args.pop(0).split(",")))
        elif a.startswith("-"):
            sys.exit(f"fill_report: unknown option {a!r}\n{__doc__}")
        else:
            reports.append(pathlib.Path(a))
    if not reports:
        sys.exit(__doc__)
    if ONLY is not None and (not check or not ONLY):
        print("fill_report: --only takes a comma-separated list of experiments and needs --check (a report "
              "filled from some experiments only would be half stale)", file=sys.stderr)
        sys.exit(2)
    missing, differences, unchecked, compared = [], [], [], []
    for report in reports:
        new, m, d, u, c = fill(report)
        missing += m
        differences += d
        unchecked += u
        compared += c
        if check:
            continue
        if out_dir is None:
            report.write_text(new)
        else:
            target = out_dir / report.resolve().relative_to(ROOT)
            target.parent.mkdir(parents=True, exist_ok=True)
            tmp = target.with_suffix(target.suffix + ".tmp")
            tmp.write_text(new)
            tmp.replace(target)
            print(f"fill_report: wrote {target}", file=sys.stderr)
    for m in missing:
        print(f"fill_report: missing {m}", file=sys.stderr)
    nothing_compared = sorted(ONLY - set(compared)) if ONLY is not None else []
    if check:
        for u in unchecked:
            print(f"fill_report: not checked (--only {','.join(sorted(ONLY))}): {u}", file=sys.stderr)
        for e in nothing_compared:
            print(f"fill_report: --only {e}: no block or value of the report that is compared reads "
                  f"results/{e}/", file=sys.stderr)
        for d in differences:
            print(f"fill_report: differs from the committed report: {d}", file=sys.stderr)
        if not differences and not nothing_compared:
            scope = f" of {', '.join(sorted(ONLY))}" if ONLY is not None else ""
            print(f"fill_report: every compared table and value{scope} ({len(compared)}) equals the committed report"
                  + (f"; {len(unchecked)} of other experiments not checked" if unchecked else ""), file=sys.stderr)
    sys.exit(1 if missing or (check and (differences or nothing_compared)) else 0)


if __name__ == "__main__":
    main()
