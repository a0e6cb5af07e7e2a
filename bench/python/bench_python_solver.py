"""Per-step cost of a Riccati solver written in Python, flown by the C++ closed loop.

    taskset -c 0 ./qsddre python bench/python/bench_python_solver.py [--repeats 5] [--tf 2]

Three SDDRE flights of the same regulation scenario (both subsystems on the
named solver, 1 kHz control): the C++ solver "lyapunov-negative" itself;
"python-wrapped-lyapunov-negative", a Python Solver whose solve() calls that
same C++ solver through qsddre.riccati.solve (same numerics, so the
difference is what the Python plug-in path costs: GIL, numpy conversions,
the Python call, the result checks); and the SciPy closed-form prototype of
examples/python. Reported: median wall time of each flight over
--repeats alternating runs and the cost per solve (two solves per control
step). A benchmark, not a test: pin it and report ratios on a loaded host.
"""

import argparse
import json
import pathlib
import statistics
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "python"))

import qsddre  # noqa: E402
import scipy_closed_form_solver  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--tf", type=float, default=2.0, help="flight length (s) at 1 kHz")
    args = parser.parse_args()
    scenario = json.loads(pathlib.Path(qsddre.builtin_scenario("regulation")).read_text())
    scenario["tf_s"] = args.tf
    wrapped = "python-wrapped-lyapunov-negative"
    qsddre.riccati.register_solver(wrapped, "Python Solver calling lyapunov-negative (overhead benchmark)",
                                   scipy_closed_form_solver.WrappedCppSolver)
    scipy_solver = scipy_closed_form_solver.register()
    solvers = ["lyapunov-negative", wrapped, scipy_solver]
    times = {s: [] for s in solvers}
    steps = None
    for _ in range(args.repeats):
        for solver in solvers:  # alternating, so drift of the host's speed hits each alike
            start = time.perf_counter()
            flight = qsddre.fly(scenario, controller="sddre", solver=solver)
            times[solver].append(time.perf_counter() - start)
            assert flight["status"] == "completed" and flight["solver_failures"] == 0, flight["status"]
            steps = flight["control_steps"]
    solves = 2 * steps
    native = statistics.median(times["lyapunov-negative"])
    print(f"{steps} control steps, {solves} solves per flight, median of {args.repeats}\n")
    print("| solver | flight s (median) | us per solve | extra us per solve vs C++ | ratio to C++ |")
    print("|---|---|---|---|---|")
    for solver in solvers:
        t = statistics.median(times[solver])
        print(f"| {solver} | {t:.3f} | {t / solves * 1e6:.2f} | {(t - native) / solves * 1e6:.2f} | {t / native:.2f} |")


if __name__ == "__main__":
    main()
