#!/usr/bin/env python3
"""Markdown summary of Google Benchmark JSON files: the median of each
benchmark (real time, in microseconds) with its user counters.

usage: scripts/bench_summary.py results/bench > results/bench/summary.md
"""
import json
import pathlib
import sys


def rows(path):
    data = json.loads(path.read_text())
    for b in data.get("benchmarks", []):
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b.get("time_unit", "ns")]
        skip = {"name", "run_name", "run_type", "aggregate_name", "aggregate_unit", "repetitions",
                "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
                "family_index", "per_family_instance_index", "error_occurred", "error_message"}
        counters = {k: v for k, v in b.items() if k not in skip and isinstance(v, (int, float))}
        yield name, b["real_time"] * scale, counters, data.get("context", {})


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = pathlib.Path(sys.argv[1])
    files = sorted(folder.glob("*.json"))
    if not files:
        sys.exit(f"bench_summary: no JSON files in {folder}")
    print("# Benchmark summary (medians)\n")
    for f in files:
        entries = list(rows(f))
        if not entries:
            continue
        ctx = entries[0][3]
        print(f"## {f.stem}\n")
        print(f"host: {ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs at "
              f"{ctx.get('mhz_per_cpu', '?')} MHz, date {ctx.get('date', '?')}\n")
        print("| benchmark | median_us | counters |")
        print("| --- | --- | --- |")
        for name, us, counters, _ in entries:
            c = ", ".join(f"{k}={v:.3g}" for k, v in sorted(counters.items()))
            print(f"| {name} | {us:.3f} | {c} |")
        print()


if __name__ == "__main__":
    main()
