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
step). The wrapped solver's inner qsddre.riccati.solve creates a new
dynamic-size solver per call (cold, validated afresh) while the loop's C++
solver is a warm fixed-size 6 x 3 object, so the flight difference is an
upper bound of the plug-in cost; the second table isolates the adapter:
qsddre.riccati.solve on the orientation problem through the C++ solver and
through the Python solver wrapping it (the same cold dynamic solve inside),
timeit best of --repeats. A benchmark, not a test: pin it and report ratios
on a loaded host.
"""

import argparse
import json
import pathlib
import statistics
import sys
import time
import timeit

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

    import compare_scipy  # noqa: E402
    x = compare_scipy.tilted_state()
    problem = (*qsddre.plant.orientation_sdc(x), *compare_scipy.regulation_weights("orientation"))
    per_call = {}
    for solver in ("lyapunov-negative", wrapped):
        runs = timeit.repeat(lambda: qsddre.riccati.solve(*problem, horizon_s=1.0, solver=solver),
                             repeat=args.repeats, number=200)
        per_call[solver] = min(runs) / 200
    print("\n| qsddre.riccati.solve, orientation problem | us per call (best of repeats) |")
    print("|---|---|")
    for solver, t in per_call.items():
        print(f"| {solver} | {t * 1e6:.2f} |")
    adapter = per_call[wrapped] - per_call["lyapunov-negative"]
    print(f"| adapter (difference) | {adapter * 1e6:.2f} |")


if __name__ == "__main__":
    main()
