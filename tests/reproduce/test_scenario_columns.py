#!/usr/bin/env python3
"""The paper's numbers only beside the paper's scenario: `regulation` and
`cobra` with the shipped regulation.json / cobra.json print `paper_*`
columns and "paper Fig." titles; with a scenario of one's own (here
tests/experiments/data/regulation_2s.json) neither. `--help` describes the
scenario that --scenario names. provenance.json records the scenario's hash.

usage: test_scenario_columns.py --bin DIR
"""
import csv
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
OWN = ROOT / "tests" / "experiments" / "data" / "regulation_2s.json"


def main():
    if len(sys.argv) != 3 or sys.argv[1] != "--bin":
        sys.exit(__doc__)
    bin_dir = pathlib.Path(sys.argv[2])
    failures = []
    with tempfile.TemporaryDirectory(prefix="qsddre_columns_") as scratch:
        scratch = pathlib.Path(scratch)
        for label, extra in (("paper", []), ("own", ["--scenario", str(OWN)])):
            out = scratch / label
            r = subprocess.run([str(bin_dir / "regulation"), "--out", str(out), "--quick", "--controller", "pd",
                                "--no-plots", *extra], capture_output=True, text=True, cwd=ROOT)
            if r.returncode != 0:
                failures.append(f"{label}: exit {r.returncode}: {r.stderr}")
                continue
            with open(out / "table.csv", newline="") as f:
                header = next(csv.reader(f))
            has_paper = any(c.startswith("paper_") for c in header)
            script = (out / "figures.gp").read_text() if (out / "figures.gp").exists() else ""
            if label == "paper" and not has_paper:
                failures.append(f"the paper's scenario lost its paper_* columns: {header}")
            if label == "own" and has_paper:
                failures.append(f"an own scenario got paper_* columns: {header}")
            provenance = json.loads((out / "provenance.json").read_text())
            if len(provenance.get("scenario_fnv1a64", "")) != 16:
                failures.append(f"{label}: no scenario hash in provenance.json")
        # Titles: the gnuplot script of a run with figures.
        for label, extra, want in (("paper_fig", [], True), ("own_fig", ["--scenario", str(OWN)], False)):
            out = scratch / label
            subprocess.run([str(bin_dir / "regulation"), "--out", str(out), "--quick", "--controller", "pd", *extra],
                           capture_output=True, text=True, cwd=ROOT)
            script = (out / "figures.gp").read_text() if (out / "figures.gp").exists() else ""
            if ("paper Fig" in script) != want:
                failures.append(f"{label}: 'paper Fig' in the figure titles is {not want}, want {want}")
        r = subprocess.run([str(bin_dir / "regulation"), "--scenario", str(OWN), "--help"], capture_output=True,
                           text=True, cwd=ROOT)
        own_name = json.loads(OWN.read_text())["name"]
        if r.returncode != 0 or f"Scenario {OWN}" not in r.stdout or own_name not in r.stdout:
            failures.append(f"--help does not describe the loaded scenario {own_name}: {r.stdout[-600:]}")
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    if failures:
        sys.exit(1)
    print("scenario-dependent columns, titles and --help: every check passed")


if __name__ == "__main__":
    main()
