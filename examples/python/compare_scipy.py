"""qsddre against SciPy on the same problems: the CARE (scipy.linalg.solve_continuous_are)
and the finite-horizon DRE (scipy.integrate.solve_ivp), errors and per-call times side by side.

    ./qsddre python examples/python/compare_scipy.py [--smoke]

CARE rows: the relative difference of the two roots and each root's own
relative residual ||A^T X + X A - X S X + Q||_F / ||X||_F (computed here in
numpy). DRE rows: K(tf - tau) from qsddre's solvers against solve_ivp on
dK/dtau = Q + K A + A^T K - K S K, K(0) = F (paper Eq. 15 in tau = tf - t) at
rtol 1e-12. Times are timeit's best of 5 repeats (per call); the ratio is
SciPy / qsddre. A benchmark, not a test: run it pinned (taskset -c 0) on a
quiet machine; --smoke runs every path once, small (the pytest suite runs it).
"""

import argparse
import json
import pathlib
import timeit

import numpy as np
import scipy.integrate
import scipy.linalg

import qsddre


def regulation_weights(subsystem):
    scenario = json.loads(pathlib.Path(qsddre.builtin_scenario("regulation")).read_text())
    w = scenario["sddre"][subsystem]
    return np.diag(w["Q_diag"]), np.diag(w["R_diag"]), np.diag(w["F_diag"])


def tilted_state():
    x = np.zeros(13)
    x[3:7] = qsddre.plant.quaternion_from_euler([0.3, -0.2, 0.5])
    x[7:10] = [0.4, -0.3, 0.2]
    x[10:13] = [1.5, -0.7, 0.9]
    return x


def random_problem(n, rng):
    """A random stabilisable system (m = max(1, n // 3)), unit weights."""
    m = max(1, n // 3)
    A = rng.standard_normal((n, n))
    B = rng.standard_normal((n, m))
    return A, B, np.eye(n), np.eye(m), np.eye(n)


def problems(smoke):
    x = tilted_state()
    out = [("orientation (tilted)", *qsddre.plant.orientation_sdc(x), *regulation_weights("orientation")),
           ("translation (tilted)", *qsddre.plant.translation_sdc(x), *regulation_weights("translation"))]
    rng = np.random.default_rng(20221101)
    for n in ([6] if smoke else [6, 12, 24, 48]):
        out.append((f"random n={n}", *random_problem(n, rng)))
    return out


def relative_residual(A, B, Q, R, X):
    S = B @ np.linalg.solve(R, B.T)
    return np.linalg.norm(A.T @ X + X @ A - X @ S @ X + Q) / max(np.linalg.norm(X), np.linalg.norm(Q))


def per_call_s(function, repeats, number):
    return min(timeit.repeat(function, repeat=repeats, number=number)) / number


def dre_by_solve_ivp(A, B, Q, R, F, horizon_s):
    n = A.shape[0]
    S = B @ np.linalg.solve(R, B.T)

    def rhs(_, k):
        K = k.reshape(n, n)
        return (Q + K @ A + A.T @ K - K @ S @ K).ravel()

    solution = scipy.integrate.solve_ivp(rhs, (0.0, horizon_s), F.ravel(), method="DOP853", rtol=1e-12, atol=1e-14)
    if not solution.success:
        raise RuntimeError(solution.message)
    K = solution.y[:, -1].reshape(n, n)
    return 0.5 * (K + K.T)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="one small pass of every path (CI)")
    args = parser.parse_args()
    repeats, number = (1, 1) if args.smoke else (5, 20)

    print("## CARE: qsddre.riccati.care (ordered Schur) vs scipy.linalg.solve_continuous_are\n")
    print("| problem | n | ||X_q - X_s|| / ||X_s|| | residual qsddre | residual SciPy | qsddre us/call | SciPy us/call | SciPy / qsddre |")
    print("|---|---|---|---|---|---|---|---|")
    for name, A, B, Q, R, _ in problems(args.smoke):
        X_q, _ = qsddre.riccati.care(A, B, Q, R, method="schur")
        X_s = scipy.linalg.solve_continuous_are(A, B, Q, R)
        t_q = per_call_s(lambda: qsddre.riccati.care(A, B, Q, R, method="schur"), repeats, number)
        t_s = per_call_s(lambda: scipy.linalg.solve_continuous_are(A, B, Q, R), repeats, number)
        print(f"| {name} | {A.shape[0]} | {np.linalg.norm(X_q - X_s) / np.linalg.norm(X_s):.2e} | "
              f"{relative_residual(A, B, Q, R, X_q):.2e} | {relative_residual(A, B, Q, R, X_s):.2e} | "
              f"{t_q * 1e6:.1f} | {t_s * 1e6:.1f} | {t_s / t_q:.1f} |")

    horizons = [0.5] if args.smoke else [0.1, 1.0, 10.0]
    solvers = ["lyapunov-negative"] if args.smoke else ["lyapunov-negative", "state-transition-stepped", "backward-cvode"]
    print("\n## DRE: qsddre.riccati.solve vs scipy.integrate.solve_ivp (DOP853, rtol 1e-12) on Eq. (15)\n")
    print("| problem | horizon s | solver | ||K_q - K_ivp|| / ||K_ivp|| | qsddre us/call | solve_ivp us/call | solve_ivp / qsddre |")
    print("|---|---|---|---|---|---|---|")
    for name, A, B, Q, R, F in problems(args.smoke)[:2]:
        for tau in horizons:
            K_ivp = dre_by_solve_ivp(A, B, Q, R, F, tau)
            t_ivp = per_call_s(lambda: dre_by_solve_ivp(A, B, Q, R, F, tau), 1 if args.smoke else 3, 1)
            for solver in solvers:
                K_q, _ = qsddre.riccati.solve(A, B, Q, R, F, horizon_s=tau, solver=solver)
                t_q = per_call_s(lambda: qsddre.riccati.solve(A, B, Q, R, F, horizon_s=tau, solver=solver),
                                 repeats, 1 if solver.startswith("backward") else number)
                print(f"| {name} | {tau:g} | {solver} | {np.linalg.norm(K_q - K_ivp) / np.linalg.norm(K_ivp):.2e} | "
                      f"{t_q * 1e6:.1f} | {t_ivp * 1e6:.0f} | {t_ivp / t_q:.0f} |")
    print("\nqsddre times include the Python call and the numpy conversions (the solve itself runs without the GIL).")


if __name__ == "__main__":
    main()
