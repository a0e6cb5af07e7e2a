#!/usr/bin/env python3
"""scripts/fill_report.py: --out writes a filled copy and leaves the report
alone; --check compares every block and value not marked `host` with the
report's text (exit 1 naming the difference); a `host` block keeps its text
when its CSV is missing and is never compared; --results reads the CSVs from
another directory; `rounding` figures (and, with floor_rounding, a column's cells in the rows
floor_where names) are compared to within a factor of 10;
--only EXP compares only what reads results/EXP/ and lists the rest as not
checked (never as agreeing). Each case on a scratch report with hand-written CSVs."""
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "fill_report.py"

REPORT = """# r
<!-- BEGIN csv results/{tag}/t.csv columns=name,error_mm -->
old
<!-- END -->
error of b: <!-- value results/{tag}/t.csv column=error_mm where=name:b -->?<!-- /value --> mm
<!-- BEGIN csv results/{tag}/missing_timing.csv host -->
| kept | timing |
<!-- END -->
<!-- BEGIN csv results/{tag}/t.csv host columns=name,wall_time_s -->
old timing
<!-- END -->
"""

FILLED_TABLE = "| name | error_mm |\n| --- | --- |\n| a | 1.5 |\n| b | 2.25 |\n"


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True, text=True)


def main():
    failures = []

    def check(condition, what):
        if not condition:
            failures.append(what)

    with tempfile.TemporaryDirectory(dir=ROOT / "tests" / "reproduce") as scratch:
        scratch = pathlib.Path(scratch)
        tag = scratch.name
        # The CSVs live in a --results directory: nothing is written under results/.
        csv_dir = scratch / "results" / tag
        csv_dir.mkdir(parents=True)
        (csv_dir / "t.csv").write_text("name,error_mm,wall_time_s\na,1.5,0.1\nb,2.25,0.2\n")
        report = scratch / "README.md"
        report.write_text(REPORT.format(tag=tag))
        original = report.read_text()

        out = scratch / "out"
        r = run("--results", scratch / "results", "--out", out, report)
        check(r.returncode == 0, f"--out: exit {r.returncode}: {r.stderr}")
        check(report.read_text() == original, "--out changed the committed report")
        copy = out / report.resolve().relative_to(ROOT)
        text = copy.read_text() if copy.exists() else ""
        check(FILLED_TABLE in text, "--out: table not filled")
        check("2.25<!-- /value -->" in text, "--out: value not filled")
        check("| kept | timing |" in text, "a host block without its CSV lost its text")
        check("| a | 0.1 |" in text, "a host block with its CSV was not filled")

        r = run("--results", scratch / "results", "--check", report)
        check(r.returncode == 1, f"--check of a stale report: exit {r.returncode}, want 1")
        check("table results/" + tag + "/t.csv columns=name,error_mm" in r.stderr, "--check did not name the table")
        check("committed '?', measured '2.25'" in r.stderr, "--check did not name the value: " + r.stderr)
        check("wall_time_s" not in r.stderr, "--check compared a host block")

        # The report as filled, with only the host block's timing changed: --check passes.
        filled = text.replace("| a | 0.1 |", "| a | 9.9 |")
        report.write_text(filled)
        r = run("--results", scratch / "results", "--check", report)
        check(r.returncode == 0, f"--check of a report equal up to host figures: exit {r.returncode}: {r.stderr}")

        # `rounding` figures: --check accepts their numbers within a factor of
        # 10 of the committed ones (rounding-floor digits change with the
        # build), and nothing else.
        (csv_dir / "floor.csv").write_text("name,drift,steps\na,2.22e-16,4496\n")
        rounding_report = (
            "<!-- BEGIN csv results/{tag}/floor.csv rounding=drift -->\n"
            "| name | drift | steps |\n| --- | --- | --- |\n| a | {drift} | {steps} |\n<!-- END -->\n"
            "floor <!-- value results/{tag}/floor.csv column=drift where=name:a rounding -->{value}<!-- /value -->\n"
        )
        for drift, steps, value, agrees, why in [
            ("1.11e-16", "4496", "1.11e-16", True, "a rounding figure within a factor of 10"),
            ("3e-15", "4496", "2.22e-16", False, "a rounding figure off by more than 10"),
            ("1.11e-16", "4497", "2.22e-16", False, "a column not marked rounding"),
            ("2.22e-16", "4496", "3e-15", False, "a rounding value off by more than 10"),
            ("-4.44e-16", "4496", "2.22e-16", False, "a rounding figure of the other sign"),
        ]:
            report.write_text(rounding_report.format(tag=tag, drift=drift, steps=steps, value=value))
            r = run("--results", scratch / "results", "--check", report)
            check((r.returncode == 0) == agrees, f"--check, {why}: exit {r.returncode}: {r.stderr}")

        # Below the double's relative spacing (2.2e-16) a rounding figure's
        # digits are noise: two such numbers agree whatever their ratio; one
        # above it still needs the factor of 10.
        (csv_dir / "floor.csv").write_text("name,drift,steps\na,9.28e-17,4496\n")
        for drift, value, agrees, why in [
            ("3.64e-18", "9.28e-17", True, "two rounding figures below DBL_EPSILON, 25x apart"),
            ("0", "9.28e-17", True, "an exact zero against a figure below DBL_EPSILON"),
            ("1.2e-15", "9.28e-17", False, "a rounding figure above DBL_EPSILON, 13x apart"),
            ("9.28e-17", "1.2e-15", False, "a rounding value above DBL_EPSILON, 13x apart"),
        ]:
            report.write_text(rounding_report.format(tag=tag, drift=drift, steps="4496", value=value))
            r = run("--results", scratch / "results", "--check", report)
            check((r.returncode == 0) == agrees, f"--check, {why}: exit {r.returncode}: {r.stderr}")

        # floor_rounding + floor_where: a column's cells are rounding figures
        # only in the rows the study labels as at its reference's floor; the
        # same column's measurements elsewhere are compared exactly.
        (csv_dir / "study.csv").write_text(
            "setting,error,note\ncoarse,0.00034,\nfine,1.21e-12,error below 100 x reference floor 1.3e-12\n")
        floor_report = (
            "<!-- BEGIN csv results/{tag}/study.csv rounding=note floor_rounding=error "
            "floor_where=note:error*below*reference*floor* -->\n"
            "| setting | error | note |\n| --- | --- | --- |\n| coarse | {coarse} |  |\n"
            "| fine | {fine} | {note} |\n<!-- END -->\n"
        )
        floor_note = "error below 100 x reference floor 1.3e-12"
        for coarse, fine, note, agrees, why in [
            ("0.00034", "1.22e-12", floor_note, True, "a floor-level cell within a factor of 10"),
            ("0.00034", "2e-11", floor_note, False, "a floor-level cell off by more than 10"),
            ("0.000341", "1.21e-12", floor_note, False, "a measured cell of the same column"),
            ("0.00034", "1.22e-12", "", False, "a committed row not labelled at the floor"),
        ]:
            report.write_text(floor_report.format(tag=tag, coarse=coarse, fine=fine, note=note))
            r = run("--results", scratch / "results", "--check", report)
            check((r.returncode == 0) == agrees, f"--check, {why}: exit {r.returncode}: {r.stderr}")

        # floor_rounding without floor_where (a typo would silently compare
        # nothing as rounding): an error naming both options, nothing written.
        bad_floor = floor_report.replace(" floor_where=note:error*below*reference*floor*", "")
        report.write_text(bad_floor.format(tag=tag, coarse="0.00034", fine="1.21e-12", note=floor_note))
        r = run("--results", scratch / "results", "--check", report)
        check(r.returncode != 0 and "floor_where=COLUMN:PATTERN must be given together" in r.stderr,
              f"floor_rounding without floor_where: exit {r.returncode}: {r.stderr}")

        # --only: the named experiment's blocks and values are compared, those
        # of another experiment (stale text, no CSV: it was not re-run) are
        # listed as not checked and never counted as agreeing.
        only_report = (
            "<!-- BEGIN csv results/{tag}/t.csv columns=name,error_mm -->\n{table}<!-- END -->\n"
            "b <!-- value results/{tag}/t.csv column=error_mm where=name:b -->{value}<!-- /value -->\n"
            "<!-- BEGIN csv results/{tag}_other/t.csv -->\nstale\n<!-- END -->\n"
            "stale <!-- value results/{tag}_other/t.csv column=x -->?<!-- /value -->\n"
        )
        for table, value, only, exit_code, why in [
            (FILLED_TABLE, "2.25", tag, 0, "the named experiment's figures equal, another's stale and not re-run"),
            (FILLED_TABLE, "2.5", tag, 1, "a value of the named experiment differs"),
            ("stale\n", "2.25", tag, 1, "a table of the named experiment differs"),
            (FILLED_TABLE, "2.25", f"{tag},{tag}_absent", 1, "a named experiment that no block reads"),
            (FILLED_TABLE, "2.25", f"{tag}_other", 1, "the named experiment's CSV is missing"),
        ]:
            report.write_text(only_report.format(tag=tag, table=table, value=value))
            r = run("--results", scratch / "results", "--check", "--only", only, report)
            check(r.returncode == exit_code, f"--check --only, {why}: exit {r.returncode}, want {exit_code}: {r.stderr}")
            if exit_code == 0:
                check(f"not checked (--only {tag}): {report}: table results/{tag}_other/t.csv" in r.stderr,
                      "--only did not list the other experiment's table as not checked: " + r.stderr)
                check(f"value results/{tag}_other/t.csv column=x" in r.stderr,
                      "--only did not list the other experiment's value as not checked")
                check("(2) equals the committed report; 2 of other experiments not checked" in r.stderr,
                      "--only did not count what it compared and what it left out: " + r.stderr)
        r = run("--results", scratch / "results", "--only", tag, report)
        check(r.returncode == 2 and "needs --check" in r.stderr, f"--only without --check: exit {r.returncode}")
        check(report.read_text() == only_report.format(tag=tag, table=FILLED_TABLE, value="2.25"),
              "--only without --check wrote the report")

        r = run("--bogus", report)
        check(r.returncode != 0 and "unknown option" in r.stderr, "an unknown option was accepted")

    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    if failures:
        sys.exit(1)
    print("fill_report: every check passed")


if __name__ == "__main__":
    main()
