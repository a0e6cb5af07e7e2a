"""A Riccati solver written in Python, registered at run time and flown by the
C++ closed loop; its failure statuses, its exceptions, and the accuracy study."""

import pathlib
import sys

import numpy as np
import pytest
import scipy.linalg

import qsddre

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"))
import scipy_closed_form_solver  # noqa: E402

SCIPY_SOLVER = scipy_closed_form_solver.register()


def short_regulation(tf_s=1.0):
    """Section 7.1 regulation, cut to tf_s at 100 Hz control (a CI-sized closed loop)."""
    import json
    scenario = json.loads(pathlib.Path(qsddre.builtin_scenario("regulation")).read_text())
    scenario.update(tf_s=tf_s, control_rate_hz=100.0, log_rate_hz=100.0, integrator_max_step_s=1e-3)
    return scenario


def register_once(name, description, factory):
    if name not in [s["name"] for s in qsddre.riccati.solvers()]:
        qsddre.riccati.register_solver(name, description, factory)
    return name


def test_registered_solver_is_listed_for_both_sizes():
    entry = {s["name"]: s for s in qsddre.riccati.solvers()}[SCIPY_SOLVER]
    assert entry["controller"] is True
    with pytest.raises(ValueError, match="is already registered"):
        qsddre.riccati.register_solver(SCIPY_SOLVER, "again", scipy_closed_form_solver.ScipyClosedFormSolver)


def test_python_solver_agrees_with_the_cpp_solvers(orientation_problem):
    for horizon_s in (0.01, 0.5, 5.0, 50.0):
        K_py, report = qsddre.riccati.solve(*orientation_problem, horizon_s=horizon_s, solver=SCIPY_SOLVER)
        K_cpp, _ = qsddre.riccati.solve(*orientation_problem, horizon_s=horizon_s, solver="lyapunov-negative")
        assert report["ok"] and report["solver"] == SCIPY_SOLVER
        # Two independent closed forms (SciPy's CARE/expm vs qsddre's); 1e-9 is
        # the C++ solvers' accuracy promise (max_error_estimate 1e-8) with margin.
        assert np.linalg.norm(K_py - K_cpp) <= 1e-9 * np.linalg.norm(K_cpp)


def test_python_solver_flies_the_regulation_in_the_cpp_loop():
    native = qsddre.fly(short_regulation(), controller="sddre")
    flown = qsddre.fly(short_regulation(), controller="sddre", solver=SCIPY_SOLVER)
    assert flown["status"] == "completed" and flown["solver_failures"] == 0
    assert flown["control_steps"] == native["control_steps"] == 100
    # Same problem, two solvers accurate to ~1e-12 each: the trajectories agree
    # to far better than a millimetre after 1 s of flight.
    for column in ("x_m", "y_m", "z_m"):
        np.testing.assert_allclose(flown["columns"][column], native["columns"][column], atol=1e-9)


class FailsAfter(qsddre.riccati.Solver):
    """Succeeds (through SciPy) for the first `good` calls, then reports not-converged."""

    def __init__(self, good):
        super().__init__()
        self.calls = 0
        self.good = good
        self.inner = scipy_closed_form_solver.ScipyClosedFormSolver()

    def solve(self, A, B, Q, R, F, horizon_s):
        self.calls += 1
        if self.calls > self.good:
            raise qsddre.SolverFailure("not-converged", f"call {self.calls} is past {self.good}")
        return self.inner.solve(A, B, Q, R, F, horizon_s)


def test_solver_failure_statuses_reach_the_controllers_policy():
    name = register_once("python-fails-after-10", "test: fails after 10 calls", lambda: FailsAfter(10))
    flight = qsddre.fly(short_regulation(), controller="sddre", orientation_solver=name)
    # KeepLastGain: every failure counted, the flight goes on with the last good K.
    assert flight["status"] == "completed"
    # The controller runs at the 100 control instants and once more at tf (the
    # last logged row): 101 solves, of which all but the first 10 fail.
    assert flight["solver_failures"] == 101 - 10
    assert flight["longest_solver_failure_streak"] == 91
    assert flight["last_solver_failure"] == f"orientation at t = 1.000000 s: {name}: call 101 is past 10"
    with pytest.raises(qsddre.RiccatiError, match=r"^not-converged: python-fails-after-0: call 1 is past 0$"):
        qsddre.riccati.solve(np.eye(2), np.eye(2), np.eye(2), np.eye(2), horizon_s=1.0,
                             solver=register_once("python-fails-after-0", "test", lambda: FailsAfter(0)))


class Raises(qsddre.riccati.Solver):
    def solve(self, A, B, Q, R, F, horizon_s):
        raise KeyError("a bug in the prototype")


class WrongShape(qsddre.riccati.Solver):
    def solve(self, A, B, Q, R, F, horizon_s):
        return np.zeros((A.shape[0], A.shape[0] + 1))


class ReturnsNan(qsddre.riccati.Solver):
    def solve(self, A, B, Q, R, F, horizon_s):
        return np.full(A.shape, np.nan)


def test_python_exceptions_propagate_unchanged_through_the_cpp_loop():
    name = register_once("python-raises", "test: raises KeyError", Raises)
    with pytest.raises(KeyError, match="a bug in the prototype"):
        qsddre.fly(short_regulation(), controller="sddre", solver=name)
    with pytest.raises(KeyError):
        qsddre.riccati.solve(np.eye(2), np.eye(2), np.eye(2), np.eye(2), horizon_s=1.0, solver=name)
    shaped = register_once("python-wrong-shape", "test: returns n x (n+1)", WrongShape)
    with pytest.raises(qsddre.ArrayError, match=r"^K returned by Python solver 'python-wrong-shape': is 2x3, must be 2x2"):
        qsddre.riccati.solve(np.eye(2), np.eye(2), np.eye(2), np.eye(2), horizon_s=1.0, solver=shaped)


def test_a_non_finite_K_from_python_is_never_a_success():
    name = register_once("python-nan", "test: returns NaN", ReturnsNan)
    K, report = qsddre.riccati.solve(np.eye(2), np.eye(2), np.eye(2), np.eye(2), horizon_s=1.0, solver=name,
                                     check=False)
    assert K is None and not report["ok"]


def test_factory_must_return_a_solver():
    name = register_once("python-bad-factory", "test: factory returns a dict", lambda: {})
    with pytest.raises(ValueError, match="must return a qsddre.riccati.Solver, got dict"):
        qsddre.riccati.solve(np.eye(2), np.eye(2), np.eye(2), np.eye(2), horizon_s=1.0, solver=name)


# SciPy's expm evaluates 2 x 2 matrices by a cosh/sinh formula that overflows
# on davison_maki_hard's long horizons: the prototype then returns NaN, which
# the library reports as a failure (never a success).
@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_python_solver_in_the_accuracy_study():
    study = qsddre.riccati_accuracy([SCIPY_SOLVER, "lyapunov-negative"], quick=True)
    rows = [r for r in study["rows"] if r["solver"] == SCIPY_SOLVER]
    assert rows and SCIPY_SOLVER in study["summary_markdown"]
    scalar = [r for r in rows if r["problem"] == "scalar" and r["horizon_s"] <= 10.0]
    # The scalar DRE has an analytic solution (the study's reference agrees with it).
    assert all(r["status"] == "success" and r["relative_error"] < 1e-12 for r in scalar)
    # Every result is a success within 1e-8 of the reference or a failure status: no silent failure.
    assert all(r["status"] != "success" or r["relative_error"] < 1e-8 for r in rows)
