"""qsddre.riccati: agreement with riccati_solve to the last bit, the CARE
against SciPy, the report, and every error path."""

import numpy as np
import pytest
import scipy.linalg

import qsddre
from conftest import run_binary

HORIZON_S = 0.7


def matrix_text(text):
    """riccati_solve's stdout (%.17g per entry) as a matrix, exactly."""
    return np.array([[float(v) for v in line.split()] for line in text.splitlines()])


def binary_K(files, solver, horizon_s=HORIZON_S, *extra):
    args = ["--solver", solver, "--A", files["A"], "--B", files["B"], "--Q", files["Q"], "--R", files["R"]]
    if "F" in files:
        args += ["--F", files["F"]]
    if horizon_s is not None:
        args += ["--horizon", repr(horizon_s)]
    code, out, err = run_binary("riccati_solve", *args, *extra)
    return code, out, err


@pytest.mark.parametrize("solver", [s["name"] for s in qsddre.riccati.solvers()
                                    if not s["name"].startswith("python-") and s["name"] != "fault-injection"])
def test_every_solver_agrees_with_riccati_solve_to_the_last_bit(problem_files, orientation_problem, solver):
    code, out, err = binary_K(problem_files, solver)
    K, report = qsddre.riccati.solve(*orientation_problem, horizon_s=HORIZON_S, solver=solver, check=False)
    if code == 0:
        assert report["ok"], report
        # %.17g text round-trips every double: equality is bit for bit.
        np.testing.assert_array_equal(K, matrix_text(out))
    else:
        assert not report["ok"]
        assert f"status: {report['status']}" in err


def test_report_carries_status_diagnostics_and_counters(orientation_problem):
    K, report = qsddre.riccati.solve(*orientation_problem, horizon_s=HORIZON_S)
    assert report["status"] == "success" and report["ok"] and report["message"] == ""
    assert report["solver"] == qsddre.riccati.DEFAULT_SOLVER
    assert report["counters"] == {"calls": 1, "failures": 0, "warm_starts": 0, "fallbacks": 0}
    for key in ("relative_residual", "care_relative_residual", "rcond_u11", "closed_loop_spectral_abscissa",
                "exponential_norm", "error_estimate", "iterations", "rhs_evaluations"):
        assert key in report
    assert K.shape == (6, 6) and K.dtype == np.float64
    np.testing.assert_array_equal(K, K.T)  # the solvers symmetrise exactly


def test_layouts_and_dtypes_give_identical_results(orientation_problem):
    A, B, Q, R, F = orientation_problem
    K, _ = qsddre.riccati.solve(A, B, Q, R, F, horizon_s=HORIZON_S)
    fortran = [np.asfortranarray(m) for m in (A, B, Q, R, F)]
    np.testing.assert_array_equal(qsddre.riccati.solve(*fortran, horizon_s=HORIZON_S)[0], K)
    # Non-contiguous views: every other column of a matrix twice as wide.
    def strided(m):
        wide = np.zeros((m.shape[0], 2 * m.shape[1]))
        wide[:, ::2] = m
        view = wide[:, ::2]
        assert not view.flags.c_contiguous and not view.flags.f_contiguous
        return view
    np.testing.assert_array_equal(qsddre.riccati.solve(*map(strided, (A, B, Q, R, F)), horizon_s=HORIZON_S)[0], K)
    # Integer weights are exact: the same problem as their float values.
    Qi, Ri, Fi = (m.astype(np.int64) for m in (Q, R, F))
    np.testing.assert_array_equal(qsddre.riccati.solve(A, B, Qi, Ri, Fi, horizon_s=HORIZON_S)[0], K)
    np.testing.assert_array_equal(qsddre.riccati.solve(A.tolist(), B, Q, R, F, horizon_s=HORIZON_S)[0], K)


def stderr_value(err, key):
    """The value of riccati_solve's 'key: value' report line."""
    return next(line.split(": ", 1)[1] for line in err.splitlines() if line.startswith(key + ": "))


@pytest.mark.parametrize("method", ["auto", "schur", "pencil", "sign"])
def test_care_agrees_with_riccati_solve_root_to_the_last_bit(problem_files, orientation_problem, method):
    A, B, Q, R, _ = orientation_problem
    files = {k: v for k, v in problem_files.items() if k != "F"}
    for root in ("stabilizing", "anti-stabilizing"):
        code, out, err = binary_K(files, "steady-state", None, "--root", root, "--method", method)
        assert code == 0, err
        X, report = qsddre.riccati.care(A, B, Q, R, method=method, root=root)
        assert report["ok"] and report["root"] == root and report["requested_method"] == method
        np.testing.assert_array_equal(X, matrix_text(out))
        assert stderr_value(err, "method").startswith(report["method"] + " ")
        for key in ("condition_number", "forward_error_bound", "sep", "rcond_r"):
            if np.isnan(report[key]):  # not computed: riccati_solve omits the line
                assert not any(line.startswith(key + ": ") for line in err.splitlines()), key
                continue
            # riccati_solve prints %.6g: the same estimate, rounded to 6 digits.
            assert f"{report[key]:.6g}" == stderr_value(err, key), key


@pytest.mark.parametrize("method", ["auto", "schur", "pencil", "sign", "newton"])
def test_care_against_scipy(orientation_problem, method):
    A, B, Q, R, _ = orientation_problem
    reference = scipy.linalg.solve_continuous_are(A, B, Q, R)
    X0 = reference + 1e-3 * np.eye(6) if method == "newton" else None
    X, report = qsddre.riccati.care(A, B, Q, R, method=method, X0=X0)
    assert report["ok"], report
    # Both are backward stable on this well-conditioned CARE (||X|| ~ 1e-1,
    # residuals ~1e-15): 1e-10 relative leaves 5 digits for its conditioning.
    assert np.linalg.norm(X - reference) <= 1e-10 * np.linalg.norm(reference)
    assert report["relative_residual"] < 1e-12  # the method's own check passed well below its 1e-8 bound
    # Every root carries its error bound; here well below the driver's 1e-6 acceptance.
    assert 0 < report["forward_error_bound"] < 1e-6 and report["condition_number"] >= 1


@pytest.mark.parametrize("method", ["auto", "schur", "pencil", "sign"])
def test_indefinite_q_is_a_care_like_any_other(method):
    # Two decoupled scalar CAREs 2 a x - x^2 + q = 0 (b = r = 1): x = a +- sqrt(a^2 + q),
    # the first with q = -0.5 < 0 (a = 1), the second q = 1 (a = -2).
    A = np.diag([1.0, -2.0])
    Q = np.diag([-0.5, 1.0])
    for root, sign in (("stabilizing", 1.0), ("anti-stabilizing", -1.0)):
        X, report = qsddre.riccati.care(A, np.eye(2), Q, np.eye(2), method=method, root=root)
        expected = np.diag([1.0 + sign * np.sqrt(0.5), -2.0 + sign * np.sqrt(5.0)])
        # A condition number ~1 problem: the error is rounding, FERR bounds it.
        assert np.abs(X - expected).max() <= max(1e-14, report["forward_error_bound"]) * np.abs(expected).max()
    with pytest.raises(qsddre.RiccatiInputError, match="Q"):
        # Newton-Kleinman keeps the finite-horizon solvers' requirement Q >= 0.
        qsddre.riccati.care(A, np.eye(2), Q, np.eye(2), method="newton", X0=np.eye(2) * 3)


def test_care_input_errors_have_riccati_solves_text(tmp_path, problem_files, orientation_problem):
    from conftest import save_matrix
    A, B, Q, R, _ = orientation_problem
    Qbad = Q + np.triu(np.ones((6, 6)), 1)
    files = {k: v for k, v in problem_files.items() if k != "F"}
    files["Q"] = save_matrix(tmp_path / "bad_Q.txt", Qbad)
    code, _, err = binary_K(files, "steady-state", None)
    assert code == 2
    with pytest.raises(qsddre.RiccatiInputError) as caught:
        qsddre.riccati.care(A, B, Qbad, R)
    assert caught.value.report["status"] == "invalid-input"
    assert err.strip() == f"riccati_solve: {caught.value.report['message']}"
    _, report = qsddre.riccati.care(A, B, Qbad, R, check=False)
    assert report["input_error"] and not report["ok"]


def test_steady_state_is_the_care_root(orientation_problem):
    A, B, Q, R, F = orientation_problem
    K, _ = qsddre.riccati.solve(A, B, Q, R, F, solver="steady-state")
    X, _ = qsddre.riccati.care(A, B, Q, R)
    assert np.linalg.norm(K - X) <= 1e-12 * np.linalg.norm(X)  # two routes (sign function vs Schur) to one root


def test_input_errors_have_riccati_solves_text(tmp_path, problem_files, orientation_problem):
    from conftest import save_matrix
    A, B, Q, R, F = orientation_problem
    bad = {"R": -R, "Q": Q + np.triu(np.ones((6, 6)), 1), "F": -F}
    for name, matrix in bad.items():
        files = dict(problem_files, **{name: save_matrix(tmp_path / f"bad_{name}.txt", matrix)})
        code, _, err = binary_K(files, "lyapunov-negative")
        assert code == 2
        args = dict(zip("ABQRF", orientation_problem), **{name: matrix})
        with pytest.raises(qsddre.RiccatiInputError) as caught:
            qsddre.riccati.solve(*(args[k] for k in "ABQRF"), horizon_s=HORIZON_S)
        assert isinstance(caught.value, ValueError)
        assert err.strip() == f"riccati_solve: {caught.value}"
        assert caught.value.report["input_error"] and not caught.value.report["ok"]


def test_unknown_solver_has_riccati_solves_text(problem_files, orientation_problem):
    code, _, err = binary_K(problem_files, "no-such-solver")
    assert code == 2
    with pytest.raises(qsddre.UnknownNameError) as caught:
        qsddre.riccati.solve(*orientation_problem, horizon_s=1.0, solver="no-such-solver")
    # The same text, except that this process may list the Python solvers other tests registered.
    binary_text, binary_names = err.strip().removeprefix("riccati_solve: --solver: ").split("; valid choices: ")
    python_text, python_names = str(caught.value).split("; valid choices: ")
    assert binary_text == python_text == 'unknown riccati solver "no-such-solver"'
    assert set(binary_names.split(", ")) == {n for n in python_names.split(", ") if not n.startswith("python-")}


def test_nan_inf_and_shapes_are_named(orientation_problem):
    A, B, Q, R, F = orientation_problem
    for value in (np.nan, np.inf):
        Abad = A.copy()
        Abad[2, 3] = value
        with pytest.raises(qsddre.RiccatiInputError, match=r"^non-finite-input: A has a non-finite entry$"):
            qsddre.riccati.solve(Abad, B, Q, R, F, horizon_s=1.0)
    with pytest.raises(qsddre.RiccatiInputError, match=r"^non-finite-input: horizon_s is nan$"):
        qsddre.riccati.solve(A, B, Q, R, F, horizon_s=float("nan"))
    with pytest.raises(qsddre.RiccatiInputError, match=r"^negative-horizon: "):
        qsddre.riccati.solve(A, B, Q, R, F, horizon_s=-1.0)
    with pytest.raises(qsddre.RiccatiInputError, match=r"^dimension-mismatch: "):
        qsddre.riccati.solve(A, B[:5], Q, R, F, horizon_s=1.0)
    with pytest.raises(qsddre.ArrayError, match=r"^A: must be a 2-D array, got 1-D with shape \(6,\)$"):
        qsddre.riccati.solve(A[0], B, Q, R, F, horizon_s=1.0)
    with pytest.raises(qsddre.ArrayError, match=r"^Q: dtype bool is not supported; valid dtypes: "):
        qsddre.riccati.solve(A, B, Q > 0, R, F, horizon_s=1.0)
    with pytest.raises(qsddre.ArrayError, match=r"^B: dtype complex128 is not supported"):
        qsddre.riccati.solve(A, B + 0j, Q, R, F, horizon_s=1.0)
    with pytest.raises(qsddre.ArrayError, match=r"^R: integer entry 1152921504606846976 is beyond 2\^53 and has no exact double$"):
        qsddre.riccati.solve(A, B, Q, np.eye(3, dtype=np.int64) * 2**60, F, horizon_s=1.0)
    with pytest.raises(qsddre.ArrayError, match=r"^A: must be a 2-D array, got 0-D$"):
        qsddre.riccati.solve(object(), B, Q, R, F, horizon_s=1.0)
    with pytest.raises(qsddre.ArrayError, match=r"^A: dtype object is not supported"):
        qsddre.riccati.solve(np.array([[object()]]), B, Q, R, F, horizon_s=1.0)
    with pytest.raises(qsddre.ArrayError, match=r"^A: dtype >f8 is not in the machine's byte order$"):
        qsddre.riccati.solve(A.astype(">f8"), B, Q, R, F, horizon_s=1.0)
    with pytest.raises(ValueError, match=r"^horizon is required for the finite-horizon solver"):
        qsddre.riccati.solve(A, B, Q, R, F)
    with pytest.raises(ValueError, match=r"^options: unknown key 'max_stepz'; valid keys: "):
        qsddre.riccati.solve(A, B, Q, R, F, horizon_s=1.0, options={"max_stepz": 1})
    with pytest.raises(ValueError, match=r"^method: unknown CARE method 'qz'; valid choices: auto, newton, pencil, schur, sign$"):
        qsddre.riccati.care(A, B, Q, R, method="qz")


def test_check_false_returns_the_failure_in_the_report(orientation_problem):
    A, B, Q, R, F = orientation_problem
    K, report = qsddre.riccati.solve(A, B, Q, -R, F, horizon_s=1.0, check=False)
    assert K is None and report["status"] == "r-not-positive-definite" and not report["ok"]


def test_numerical_failure_raises_riccati_error_with_the_report(orientation_problem):
    A, B, Q, R, F = orientation_problem
    # A work limit of 10 RK4 steps for a 1 s horizon at 1e-4 s steps: too much work.
    options = {"max_integration_steps": 10}
    with pytest.raises(qsddre.RiccatiError) as caught:
        qsddre.riccati.solve(A, B, Q, R, F, horizon_s=1.0, solver="backward-rk4", options=options)
    assert not isinstance(caught.value, ValueError)
    assert caught.value.status == "integrator-failure"
    assert str(caught.value).startswith("integrator-failure: ")


def test_solvers_lists_names_and_descriptions():
    listed = qsddre.riccati.solvers()
    names = [s["name"] for s in listed]
    assert names == sorted(names) and "lyapunov-negative" in names and "steady-state" in names
    assert all(s["description"] and s["controller"] in (True, False) for s in listed)
