"""Shared fixtures of the qsddre Python tests.

The agreement tests run the C++ command-line tools of the same build
(QSDDRE_BIN_DIR, set by ctest; build/release/bin otherwise) on the same
inputs and compare outputs bit for bit.
"""

import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import qsddre

REPO = pathlib.Path(__file__).resolve().parents[2]
BIN_DIR = pathlib.Path(os.environ.get("QSDDRE_BIN_DIR", REPO / "build" / "release" / "bin"))
sys.path.insert(0, str(REPO / "examples" / "python"))
import compare_scipy  # noqa: E402  (the examples' problems are the tests' problems)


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
    return compare_scipy.tilted_state()


@pytest.fixture(scope="session")
def orientation_problem(tilted_state):
    """(A, B, Q, R, F) of the orientation subsystem at tilted_state with the
    regulation scenario's weights (the problem the controller solves)."""
    return (*qsddre.plant.orientation_sdc(tilted_state), *compare_scipy.regulation_weights("orientation"))


@pytest.fixture()
def problem_files(tmp_path, orientation_problem):
    """orientation_problem written as riccati_solve's input files."""
    names = "ABQRF"
    return {name: save_matrix(tmp_path / f"{name}.txt", m) for name, m in zip(names, orientation_problem)}
