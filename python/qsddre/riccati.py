"""Finite-horizon Riccati solvers and the CARE, numpy in, numpy out.

    K, report = qsddre.riccati.solve(A, B, Q, R, F, horizon_s=2.0, solver="lyapunov-negative")
    X, report = qsddre.riccati.care(A, B, Q, R, method="auto")

solve() gives K(tf - horizon) of -dK/dt = Q + K A + A^T K - K B R^-1 B^T K,
K(tf) = F (paper Eq. 15); care() a root of A^T X + X A - X B R^-1 B^T X + Q = 0
(Eq. 16). Arrays of any layout (C or Fortran order, slices) and dtype float64,
float32 or integer are accepted; the problem is checked by the library (the
same messages as riccati_solve). The GIL is released while C++ solves.
"""

from . import _qsddre
from ._errors import RiccatiError, RiccatiInputError, SolverFailure, raise_for_report

_core = _qsddre.riccati

Solver = _core.Solver
"""Base class of a solver written in Python: override solve(A, B, Q, R, F, horizon_s) -> K."""

DEFAULT_SOLVER = "lyapunov-negative"  # the SDDRE's default (models/control/sddre_options.hpp)


def solve(A, B, Q, R, F=None, horizon_s=None, solver=DEFAULT_SOLVER, options=None, check=True):
    """K and the report (status, message, diagnostics, counters) of one solve.

    F defaults to zeros; horizon_s is required except for "steady-state".
    options: RiccatiSolverOptions fields by name (care_method, warm_start,
    max_error_estimate, max_step_s, ...). A failure status raises RiccatiError
    (RiccatiInputError, also a ValueError, for rejected input) carrying the
    report; with check=False it is returned with K = None instead.
    """
    out = _core.solve(A, B, Q, R, F, horizon_s, solver, dict(options or {}))
    if check:
        raise_for_report(out["report"])
    return out["K"], out["report"]


def care(A, B, Q, R, method="auto", root="stabilizing", X0=None, check=True):
    """A root of the CARE (Eq. 16) and its report, as riccati_solve's CARE path.

    method: "auto" (the Hamiltonian Schur method when R is well conditioned,
    the extended-pencil QZ method otherwise, the other tried on refusal),
    "schur", "pencil" (never forms B R^-1 B^T), "sign" (matrix sign function
    of the Hamiltonian), all through the CARE driver, which needs Q and R only
    symmetric (R nonsingular; an indefinite Q is a CARE like any other); or
    "newton" (Newton-Kleinman from X0, falling back to Schur; R > 0, Q >= 0).
    root: "stabilizing" or "anti-stabilizing". Every root's report carries
    condition_number and forward_error_bound (FERR, the max-entry relative
    error bound SLICOT's SB02QD computes); the driver's methods succeed only
    when FERR <= 1e-6. Rejected data give status "invalid-input".
    """
    out = _core.care(A, B, Q, R, method, root, X0)
    if check:
        raise_for_report(out["report"])
    return out["X"], out["report"]


def solvers():
    """The registered solvers: [{name, description, controller}]; controller
    is True for every one (one registration serves every size, the SDDRE
    controller's 6 x 3 subsystems included)."""
    return _core.solvers()


def register_solver(name, description, factory):
    """Registers a Python solver for riccati.solve, the accuracy study and the
    closed loop. factory() returns a Solver instance (a class works)."""
    _core.register_solver(name, description, factory)


__all__ = ["Solver", "SolverFailure", "RiccatiError", "RiccatiInputError", "solve", "care", "solvers",
           "register_solver", "DEFAULT_SOLVER"]
