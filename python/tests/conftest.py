"""Shared fixtures of the qsddre Python tests.

The agreement tests run the C++ command-line tools of the same build
(QSDDRE_BIN_DIR, set by ctest; build/release/bin otherwise) on the same
inputs and compare outputs bit for bit.
"""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import qsddre

REPO = pathlib.Path(__file__).resolve().parents[2]
BIN_DIR = pathlib.Path(os.environ.get("QSDDRE_BIN_DIR", REPO / "build" / "release" / "bin"))


def run_binary(name, *args):
    """(exit code, stdout, stderr) of a built binary."""
    path = BIN_DIR / name
    if not path.exists():
        pytest.fail(f"{path} is not built (build the release preset first)")
    done = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True, timeout=600)
    return done.returncode, done.stdout, done.stderr


def save_matrix(path, matrix):
    """The matrix-file format riccati_solve reads, every double round-tripping (%.17g)."""
    np.savetxt(path, np.atleast_2d(matrix), fmt="%.17g")
    return path


@pytest.fixture(scope="session")
def hover_state():
    """The quaternion state at rest at the origin, level (Section 7.1's start)."""
    x = np.zeros(qsddre.plant.QUATERNION_STATE["size"])
    x[qsddre.plant.QUATERNION_STATE["quaternion"]] = [1.0, 0.0, 0.0, 0.0]
    return x


@pytest.fixture(scope="session")
def tilted_state():
    """A tilted, spinning state: the orientation SDC then has every block filled."""
    x = np.zeros(13)
    x[3:7] = qsddre.plant.quaternion_from_euler([0.3, -0.2, 0.5])
    x[7:10] = [0.4, -0.3, 0.2]
    x[10:13] = [1.5, -0.7, 0.9]
    return x


@pytest.fixture(scope="session")
def orientation_problem(tilted_state):
    """(A, B, Q, R, F) of the orientation subsystem at tilted_state with the
    regulation scenario's weights (the problem the controller solves)."""
    A, B = qsddre.plant.orientation_sdc(tilted_state)
    import json

    scenario = json.loads(pathlib.Path(qsddre.builtin_scenario("regulation")).read_text())
    weights = scenario["sddre"]["orientation"]
    return A, B, np.diag(weights["Q_diag"]), np.diag(weights["R_diag"]), np.diag(weights["F_diag"])


@pytest.fixture()
def problem_files(tmp_path, orientation_problem):
    """orientation_problem written as riccati_solve's input files."""
    names = "ABQRF"
    return {name: save_matrix(tmp_path / f"{name}.txt", m) for name, m in zip(names, orientation_problem)}
