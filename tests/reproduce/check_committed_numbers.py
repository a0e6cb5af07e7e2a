#!/usr/bin/env python3
"""The numbers a committed report quotes, measured again by this build: runs
the report's experiments from --bin (full size, with the arguments `./qsddre
reproduce` gives them, without figures) into a scratch directory and compares
the report's generated tables and values with its committed text
(scripts/fill_report.py --check; figures marked `host` are not compared,
`rounding` ones to within a factor of 10). Registered for the presets named
below, so two equivalent builds (release, debug, sanitize) must agree with
the committed digits, hence with each other.

  (default)  papers/nekoo2022/README.md: `regulation`, `cobra`, `ambiguities`,
             and every block and value of the report (every preset).
  --report papers/solver-study/README.md --experiments EXP,...
             only the named experiments, and only the blocks and values that
             read their results (fill_report.py --only); every other block is
             listed as not checked. The solver study's full grid takes ~25 min
             in release (riccati_accuracy ~460 s, riccati_stress ~760 s,
             closed_loop_matrix ~155 s), so CI re-checks only:
               committed_numbers_solver_study (every preset): integrator_study
                 (~10-15 s in release);
               committed_numbers_solver_study_carex (release only):
                 carex_table and carex_scipy (~35-50 s in release; carex_table's
                 n = 421 example would take many minutes under the sanitizers).
             riccati_accuracy, riccati_stress and closed_loop_matrix are
             checked only by a full `./qsddre reproduce`.

usage: check_committed_numbers.py --bin DIR [--report REPORT --experiments EXP,...]
"""
import pathlib
import re
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
NEKOO2022 = (ROOT / "papers" / "nekoo2022" / "README.md", ["regulation", "cobra", "ambiguities"])
# SciPy as the third CAREX peer reads carex_table's matrices and table (cmd_reproduce in ./qsddre).
SCIPY_PEER = "carex_scipy"


def reproduce_experiments():
    """`./qsddre reproduce`'s experiments in order, each with its binary and flags
    (REPRODUCE and REPRODUCE_COMMAND in the driver), and carex_scipy after them."""
    driver = (ROOT / "qsddre").read_text()
    order = re.search(r"^REPRODUCE=\(([^)]*)\)", driver, re.M)
    commands = re.search(r"^declare -A REPRODUCE_COMMAND=\((.*)\)$", driver, re.M)
    if not order or not commands:
        sys.exit("check_committed_numbers: REPRODUCE / REPRODUCE_COMMAND not found in ./qsddre")
    flags = {name: line.split() for name, line in re.findall(r'\[(\w+)\]="([^"]*)"', commands.group(1))}
    return {name: flags.get(name, [name]) for name in order.group(1).split() + [SCIPY_PEER]}


def run_experiment(name, command, bin_dir, results):
    """One experiment into results/<name>, as `./qsddre reproduce` runs it."""
    if name == SCIPY_PEER:
        argv = ["/usr/bin/python3", str(ROOT / "scripts" / "carex_scipy.py"), "--carex",
                str(results / "carex_table"), "--out", str(results / name)]
    else:
        binary = str(bin_dir / command[0])
        help_text = subprocess.run([binary, "--help"], capture_output=True, text=True).stdout
        no_plots = ["--no-plots"] if "--no-plots" in help_text else []  # figures quote no committed number
        argv = [binary, *command[1:], "--out", str(results / name), *no_plots]
    start = time.monotonic()
    r = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{name} failed (exit {r.returncode}):\n{r.stderr}")
    print(f"check_committed_numbers: {name} ran in {time.monotonic() - start:.1f} s", file=sys.stderr)


def arguments(argv):
    if len(argv) == 2 and argv[0] == "--bin":
        return pathlib.Path(argv[1]), NEKOO2022[0], NEKOO2022[1], False
    if len(argv) == 6 and argv[0] == "--bin" and argv[2] == "--report" and argv[4] == "--experiments":
        return pathlib.Path(argv[1]), ROOT / argv[3], list(filter(None, argv[5].split(","))), True
    print(__doc__, file=sys.stderr)
    sys.exit(2)


def main():
    bin_dir, report, experiments, only = arguments(sys.argv[1:])
    known = reproduce_experiments()
    unknown = [e for e in experiments if e not in known]
    if unknown or not experiments or not report.is_file():
        print(f"check_committed_numbers: report {report} must exist and --experiments name some of "
              f"{', '.join(known)} (unknown: {', '.join(unknown) or '-'})", file=sys.stderr)
        sys.exit(2)
    needed = set(experiments) | ({"carex_table"} if SCIPY_PEER in experiments else set())
    with tempfile.TemporaryDirectory(prefix="qsddre_committed_") as scratch:
        results = pathlib.Path(scratch) / "results"
        for name, command in known.items():
            if name in needed:
                run_experiment(name, command, bin_dir, results)
        check = [sys.executable, str(ROOT / "scripts" / "fill_report.py"), "--results", str(results), "--check"]
        if only:
            check += ["--only", ",".join(experiments)]
        r = subprocess.run(check + [str(report)], capture_output=True, text=True)
        sys.stderr.write(r.stderr)
        sys.exit(r.returncode)


if __name__ == "__main__":
    main()
