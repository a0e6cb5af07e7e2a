#!/usr/bin/env python3
"""Every number papers/nekoo2022/README.md commits, measured again by this
build: runs `regulation`, `cobra` and `ambiguities` (full size, no figures)
from --bin into a scratch directory and compares each generated table and
value of the report with its committed text (scripts/fill_report.py --check;
figures marked `host` are not compared). Registered for every preset, so two
equivalent builds (release, debug, sanitize) must agree with the committed
digits, hence with each other.

usage: check_committed_numbers.py --bin DIR
"""
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXPERIMENTS = ["regulation", "cobra", "ambiguities"]
REPORT = ROOT / "papers" / "nekoo2022" / "README.md"


def main():
    if len(sys.argv) != 3 or sys.argv[1] != "--bin":
        sys.exit(__doc__)
    bin_dir = pathlib.Path(sys.argv[2])
    with tempfile.TemporaryDirectory(prefix="qsddre_committed_") as scratch:
        results = pathlib.Path(scratch) / "results"
        for name in EXPERIMENTS:
            r = subprocess.run([str(bin_dir / name), "--out", str(results / name), "--no-plots"], cwd=ROOT,
                               capture_output=True, text=True)
            if r.returncode != 0:
                sys.exit(f"{name} failed (exit {r.returncode}):\n{r.stderr}")
        r = subprocess.run([sys.executable, str(ROOT / "scripts" / "fill_report.py"), "--results", str(results),
                            "--check", str(REPORT)], capture_output=True, text=True)
        sys.stderr.write(r.stderr)
        sys.exit(r.returncode)


if __name__ == "__main__":
    main()
