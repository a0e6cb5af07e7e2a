"""A finite-horizon Riccati solver prototyped in numpy/SciPy, as a qsddre plug-in.

K(tau) of -dK/dt = Q + K A + A^T K - K S K, K(tf) = F, S = B R^-1 B^T
(paper Eq. 15), tau = tf - t, in closed form about the stabilising CARE root
K+ (Eq. 16): with Acl = A - S K+ (stable), P = K - K+ solves
dP/dtau = P Acl + Acl^T P - P S P, P(0) = D = F - K+, whose solution is

    P(tau) = Phi^T D (I + W D)^-1 Phi,   Phi = expm(Acl tau),
    W(tau) = int_0^tau e^{Acl s} S e^{Acl^T s} ds = W_inf - Phi W_inf Phi^T,
    Acl W_inf + W_inf Acl^T + S = 0.

Every factor decays with tau (Acl is stable), so long horizons are as
accurate as short ones. SciPy does the CARE, the Lyapunov equation and the
exponential: an implementation independent of qsddre's C++ solvers.
"""

import numpy as np
import scipy.linalg

import qsddre


class ScipyClosedFormSolver(qsddre.riccati.Solver):
    def solve(self, A, B, Q, R, F, horizon_s):
        try:
            K_plus = scipy.linalg.solve_continuous_are(A, B, Q, R)
        except (np.linalg.LinAlgError, ValueError) as error:
            raise qsddre.SolverFailure("no-stabilizing-solution", f"scipy solve_continuous_are: {error}")
        S = B @ np.linalg.solve(R, B.T)
        A_cl = A - S @ K_plus
        W_inf = scipy.linalg.solve_continuous_lyapunov(A_cl, -S)
        Phi = scipy.linalg.expm(A_cl * horizon_s)
        W = W_inf - Phi @ W_inf @ Phi.T
        D = F - K_plus
        n = A.shape[0]
        try:
            P = Phi.T @ D @ np.linalg.solve(np.eye(n) + W @ D, Phi)
        except np.linalg.LinAlgError as error:
            raise qsddre.SolverFailure("singular-terminal-difference", f"I + W D: {error}")
        K = K_plus + P
        return 0.5 * (K + K.T)


class WrappedCppSolver(qsddre.riccati.Solver):
    """Calls a C++ solver through qsddre.riccati.solve: the numerics are the
    C++ solver's, so timing it against that solver measures what a Python
    plug-in costs per call (GIL, conversions, the Python call)."""

    def __init__(self, name="lyapunov-negative"):
        super().__init__()
        self.name = name

    def solve(self, A, B, Q, R, F, horizon_s):
        return qsddre.riccati.solve(A, B, Q, R, F, horizon_s=horizon_s, solver=self.name)[0]


def register(name="python-scipy-closed-form"):
    """Registers ScipyClosedFormSolver under name (once per process)."""
    if name not in [s["name"] for s in qsddre.riccati.solvers()]:
        qsddre.riccati.register_solver(name, "SciPy closed form about the CARE root (examples/python)",
                                       ScipyClosedFormSolver)
    return name
