#!/usr/bin/env python3
"""scripts/bench_summary.py: the cost-growth fits on synthetic input with
known exponents, and the tables it derives from a synthetic Google Benchmark
JSON file (names as bench_riccati_core.cpp stamps them)."""
import json
import pathlib
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
import bench_summary  # noqa: E402


class FitExponent(unittest.TestCase):
    def test_recovers_power_law_exponent(self):
        xs = [6, 12, 24, 48]
        # Exact power law: the least-squares slope is the exponent to rounding (1e-12).
        self.assertAlmostEqual(bench_summary.fit_exponent(xs, [3.0 * x ** 2.7 for x in xs]), 2.7, places=12)

    def test_least_squares_through_scatter(self):
        # Scatter x2 at both ends and /2 in the middle is symmetric in log x, so
        # the least-squares slope stays 3 (an endpoint-only fit would too, a
        # wrong weighting would not).
        xs = [1.0, 2.0, 4.0, 8.0]
        ys = [x ** 3 * f for x, f in zip(xs, [2.0, 0.5, 0.5, 2.0])]
        self.assertAlmostEqual(bench_summary.fit_exponent(xs, ys), 3.0, places=12)

    def test_needs_two_usable_points(self):
        self.assertIsNone(bench_summary.fit_exponent([6], [1.0]))
        self.assertIsNone(bench_summary.fit_exponent([6, 12], [1.0, None]))
        self.assertIsNone(bench_summary.fit_exponent([6, 6], [1.0, 2.0]))


def entry(name, cpu_ns):
    return [{"name": f"{name}_median", "run_name": name, "run_type": "aggregate", "aggregate_name": "median",
             "real_time": 2 * cpu_ns, "cpu_time": cpu_ns, "time_unit": "ns", "iterations": 5},
            {"name": f"{name}_mean", "run_name": name, "run_type": "aggregate", "aggregate_name": "mean",
             "real_time": 99.0, "cpu_time": 99.0, "time_unit": "ns", "iterations": 5}]


class Tables(unittest.TestCase):
    def setUp(self):
        benchmarks = []
        for n in bench_summary.SIZES:
            benchmarks += entry(f"closed-form/n:{n}/cold/tau:1", 1000.0 * n ** 3)
            benchmarks += entry(f"care-schur/n:{n}", 500.0 * n ** 3)
            benchmarks += entry(f"slicot-sb02md/n:{n}", 250.0 * n ** 3)
        for tau in bench_summary.HORIZONS:
            benchmarks += entry(f"backward-rk4/translation/cold/tau:{tau:g}", 1e6 * tau)
        for n in bench_summary.SIZES:  # the backward-* size sweep runs at tau = 0.1 s only
            benchmarks += entry(f"backward-rk4/n:{n}/cold/tau:0.1", 7.0 * n ** 2)
        benchmarks[-8]["failures"] = 1.0  # the median of n:6 reports a failure status
        self.entries = {}
        with tempfile.TemporaryDirectory() as d:
            path = pathlib.Path(d) / "bench_riccati_core.json"
            path.write_text(json.dumps({"context": {}, "benchmarks": benchmarks}))
            self.entries, _ = bench_summary.medians(path)

    def test_median_not_mean_in_microseconds(self):
        self.assertAlmostEqual(self.entries["closed-form/n:6/cold/tau:1"]["cpu_us"], 216.0)

    def test_size_exponent_per_solver(self):
        rows = {r["solver"] + "/" + r["mode"]: r for r in bench_summary.per_step_rows(self.entries)}
        self.assertAlmostEqual(rows["closed-form/cold"]["size_exponent"], 3.0, places=12)
        self.assertAlmostEqual(rows["closed-form/cold"]["n48_us"], 1000.0 * 48 ** 3 / 1e3)
        # sizes only at tau = 0.1 s: fitted and reported there
        self.assertEqual(rows["backward-rk4/cold"]["tau_s"], "0.1")
        self.assertAlmostEqual(rows["backward-rk4/cold"]["size_exponent"], 2.0, places=12)
        self.assertEqual(rows["backward-rk4/cold"]["failed"], "n6")
        self.assertEqual(rows["closed-form/cold"]["failed"], "none")

    def test_slicot_ratio(self):
        rows = {r["kernel"]: r for r in bench_summary.slicot_rows(self.entries)}
        self.assertAlmostEqual(rows["care-schur / slicot-sb02md"]["n24_us"], 2.0)
        self.assertAlmostEqual(rows["slicot-sb02md"]["size_exponent"], 3.0, places=12)

    def test_horizon_exponent(self):
        rows = bench_summary.horizon_rows(self.entries)
        self.assertEqual(len(rows), 1)
        self.assertEqual(rows[0]["grows_with_horizon"], "yes")
        self.assertAlmostEqual(rows[0]["horizon_exponent"], 1.0, places=12)


if __name__ == "__main__":
    unittest.main()
