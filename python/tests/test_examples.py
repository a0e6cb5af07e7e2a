"""The examples under examples/python run end to end in their smoke mode."""

import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"


def run_example(name, *args, cwd):
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONDONTWRITEBYTECODE="1")
    done = subprocess.run([sys.executable, str(EXAMPLES / name), "--smoke", *args], capture_output=True, text=True,
                          cwd=cwd, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_compare_scipy(tmp_path):
    out = run_example("compare_scipy.py", cwd=tmp_path)
    assert "## CARE" in out and "## DRE" in out
    care_rows = [line for line in out.splitlines() if line.startswith("| orientation") or line.startswith("| random")]
    assert care_rows
    # The CARE roots agree (both methods backward stable on these problems).
    care_section = out.split("## DRE")[0]
    differences = [float(line.split("|")[3]) for line in care_section.splitlines() if line.startswith("| ") and
                   not line.startswith("| problem")]
    assert differences and max(differences) < 1e-9


def test_table1_matplotlib(tmp_path):
    out = run_example("table1_matplotlib.py", "--out", "t1.png", cwd=tmp_path)
    assert "| sddre | quaternion | completed |" in out
    png = (tmp_path / "t1.png").read_bytes()
    assert png.startswith(b"\x89PNG") and len(png) > 10_000


def test_fly_python_solver(tmp_path):
    out = run_example("fly_python_solver.py", cwd=tmp_path)
    assert "| python-scipy-closed-form | completed |" in out
    assert "python-scipy-closed-form" in out.split("## riccati_accuracy")[1]
