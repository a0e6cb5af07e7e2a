"""A Riccati solver written in Python (SciPy closed form, scipy_closed_form_solver.py)
flown by the C++ closed loop on the Section 7.1 regulation, beside the C++
solver, and placed in the riccati_accuracy study's table.

    ./qsddre python examples/python/fly_python_solver.py [--smoke]

--smoke: 2 s of flight at 100 Hz control and the accuracy study's quick grid.
"""

import argparse
import json
import pathlib
import time

import numpy as np

import qsddre
import scipy_closed_form_solver


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--smoke", action="store_true", help="short flight, quick study (CI)")
    args = parser.parse_args()
    name = scipy_closed_form_solver.register()

    scenario = json.loads(pathlib.Path(qsddre.builtin_scenario("regulation")).read_text())
    if args.smoke:
        scenario.update(tf_s=2.0, control_rate_hz=100.0, log_rate_hz=100.0)
    print(f"## Section 7.1 regulation, SDDRE, tf = {scenario['tf_s']} s at {scenario['control_rate_hz']:g} Hz\n")
    print("| solver | status | position error (mm) | energy | solver failures | wall time (s) |")
    print("|---|---|---|---|---|---|")
    flights = {}
    for solver in ("lyapunov-negative", name):
        start = time.perf_counter()
        flights[solver] = f = qsddre.fly(scenario, controller="sddre", solver=solver)
        m = f["metrics"]
        print(f"| {solver} | {f['status']} | {m['position_error_mm']:.4f} | {m['energy']:.6f} | "
              f"{f['solver_failures']} | {time.perf_counter() - start:.2f} |")
    gap = max(np.max(np.abs(flights[name]["columns"][c] - flights["lyapunov-negative"]["columns"][c]))
              for c in ("x_m", "y_m", "z_m"))
    print(f"\nlargest position difference between the two flights: {gap:.3e} m")

    study = qsddre.riccati_accuracy([name, "lyapunov-negative"], quick=args.smoke)
    print("\n## riccati_accuracy study (against the long double reference)\n")
    print(study["summary_markdown"])


if __name__ == "__main__":
    main()
