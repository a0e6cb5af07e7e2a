#!/usr/bin/env python3
"""Markdown summary of Google Benchmark JSON files (`./qsddre bench`).

1. Per-step cost of every registered finite-horizon Riccati solver
   (bench_riccati_core, tau = 1 s): median CPU time per call on the
   translation and orientation subsystems and on random systems
   n = 6, 12, 24, 48, cold and warm, and the fitted cost-growth exponent p of
   time ~ n^p (least squares of log time on log n).
2. The SLICOT reference measured in the same binary: our CARE (ordered Schur)
   beside SB02MD and our Bartels-Stewart Lyapunov beside SB03MD, per size,
   with their exponents and the ratio ours / SLICOT.
3. Cost growth with the horizon (time ~ tau^q over tau = 0.1 .. 100 s) for
   the backward-* and state-transition-stepped solvers, whose cost grows with
   it (and the others for comparison).
4. Every benchmark of every file: median real and CPU time with counters.

With --csv-dir DIR the tables of 1-3 are also written as CSV
(per_step_cost.csv, slicot_reference.csv, horizon_growth.csv) for
scripts/fill_report.py.

Times are medians over repetitions (the aggregate "median" of
--benchmark_repetitions; a single run when there are none), CPU time: the
hosts are shared, and wall time is inflated by other jobs.

usage: scripts/bench_summary.py [--csv-dir DIR] results/bench > results/bench/summary.md
"""
import csv
import json
import math
import pathlib
import re
import sys

SIZES = [6, 12, 24, 48]
HORIZONS = [0.1, 1.0, 10.0, 100.0]
HORIZON_GROWTH_SOLVERS = ("backward-", "state-transition-stepped")
UNIT_TO_US = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}


def fit_exponent(xs, ys):
    """Least-squares slope p of log y = c + p log x, or None with fewer than
    two usable (positive, finite) points."""
    points = [(math.log(x), math.log(y)) for x, y in zip(xs, ys)
              if x and y and x > 0 and y > 0 and math.isfinite(y)]
    if len(points) < 2:
        return None
    mx = sum(p[0] for p in points) / len(points)
    my = sum(p[1] for p in points) / len(points)
    sxx = sum((p[0] - mx) ** 2 for p in points)
    if sxx == 0:
        return None
    return sum((p[0] - mx) * (p[1] - my) for p in points) / sxx


def medians(path):
    """{name: entry} of a JSON file: the median aggregate of each benchmark
    (or its only run), entry = dict(real_us, cpu_us, counters, label, error)."""
    data = json.loads(path.read_text())
    out = {}
    skip = {"name", "run_name", "run_type", "aggregate_name", "aggregate_unit", "repetitions",
            "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
            "family_index", "per_family_instance_index", "error_occurred", "error_message", "label"}
    for b in data.get("benchmarks", []):
        aggregate = b.get("run_type") == "aggregate"
        if aggregate and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        if not aggregate and name in out and out[name].get("aggregate"):
            continue
        scale = UNIT_TO_US[b.get("time_unit", "ns")]
        out[name] = {
            "real_us": b.get("real_time", float("nan")) * scale,
            "cpu_us": b.get("cpu_time", float("nan")) * scale,
            "counters": {k: v for k, v in b.items() if k not in skip and isinstance(v, (int, float))},
            "label": b.get("label", ""),
            "error": b.get("error_message", "") if b.get("error_occurred") else "",
            "aggregate": aggregate,
        }
    return out, data.get("context", {})


def cpu(entries, name):
    e = entries.get(name)
    return None if e is None or e["error"] else e["cpu_us"]


def failed(entries, name):
    """The benchmark's solver returned a failure status (counter or label)."""
    e = entries.get(name)
    return e is not None and (e["counters"].get("failures", 0) > 0 or bool(e["label"]))


def tau_label(tau):
    return f"{tau:g}"


def cell(value, digits=3):
    if value is None:
        return "-"
    return f"{value:.{digits}g}"


def solvers_in(entries):
    names = set()
    for name in entries:
        m = re.match(r"^([a-z0-9-]+)/(translation|orientation|n:\d+)/", name)
        if m and not name.startswith(("care-", "slicot-", "lyapunov-bartels")):
            names.add(m.group(1))
    return sorted(names)


def size_fit(entries, prefix, mode, solver_taus):
    """Exponent of cpu time in n over SIZES at the first tau of solver_taus
    with all sizes measured (prefix/n:N/mode/tau:T); returns (p, tau)."""
    for tau in solver_taus:
        ys = [cpu(entries, f"{prefix}/n:{n}/{mode}/tau:{tau_label(tau)}") for n in SIZES]
        if all(y is not None for y in ys):
            return fit_exponent(SIZES, ys), tau
    return None, None


def per_step_rows(entries):
    rows = []
    for solver in solvers_in(entries):
        for mode in ("cold", "warm"):
            # tau = 1 s where measured; the backward-* solvers' size sweep runs
            # at the shortest horizon only (bench_riccati_core.cpp).
            p, tau = size_fit(entries, solver, mode, [1.0, 0.1])
            tau = tau if tau is not None else 1.0
            t = tau_label(tau)
            names = {"translation": f"{solver}/translation/{mode}/tau:{t}",
                     "orientation": f"{solver}/orientation/{mode}/tau:{t}"}
            names.update({f"n{n}": f"{solver}/n:{n}/{mode}/tau:{t}" for n in SIZES})
            row = {"solver": solver, "mode": mode, "tau_s": t}
            row.update({f"{k}_us": cpu(entries, v) for k, v in names.items()})
            row["size_exponent"] = p
            # Cells whose solve returned a failure status (time of a refusal, not of a K).
            row["failed"] = " ".join(k for k, v in names.items() if failed(entries, v)) or "none"
            if any(row[f"{k}_us"] is not None for k in names):
                rows.append(row)
    return rows


def slicot_rows(entries):
    rows = []
    pairs = [("care-schur", "slicot-sb02md"), ("care-schur-coupled", "slicot-sb02md"),
             ("care-schur-unbalanced", "slicot-sb02md"),
             ("lyapunov-bartels-stewart", "slicot-sb03md")]
    for ours, theirs in pairs:
        for name in (ours, theirs):
            row = {"kernel": name, "translation_us": cpu(entries, f"{name}/translation"),
                   "orientation_us": cpu(entries, f"{name}/orientation")}
            ys = [cpu(entries, f"{name}/n:{n}") for n in SIZES]
            for n, y in zip(SIZES, ys):
                row[f"n{n}_us"] = y
            row["size_exponent"] = fit_exponent(SIZES, ys) if all(y is not None for y in ys) else None
            rows.append(row)
        a, b = rows[-2], rows[-1]
        ratio = {"kernel": f"{ours} / {theirs}"}
        for k in a:
            if k.endswith("_us"):
                ratio[k] = a[k] / b[k] if a[k] is not None and b[k] else None
        ratio["size_exponent"] = None
        rows.append(ratio)
    return rows


def horizon_rows(entries):
    rows = []
    for solver in solvers_in(entries):
        for subsystem in ("translation", "orientation"):
            names = [f"{solver}/{subsystem}/cold/tau:{tau_label(t)}" for t in HORIZONS]
            ys = [cpu(entries, name) for name in names]
            if all(y is None for y in ys):
                continue
            row = {"solver": solver, "subsystem": subsystem,
                   "grows_with_horizon": "yes" if solver.startswith(HORIZON_GROWTH_SOLVERS) else "no"}
            for t, y in zip(HORIZONS, ys):
                row[f"tau{tau_label(t)}_us"] = y
            row["horizon_exponent"] = fit_exponent(HORIZONS, ys)
            row["failed"] = " ".join(f"tau{tau_label(t)}" for t, name in zip(HORIZONS, names)
                                     if failed(entries, name)) or "none"
            rows.append(row)
    return rows


def markdown(rows, columns, digits=3):
    lines = ["| " + " | ".join(columns) + " |", "|" + "|".join(" --- " for _ in columns) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(r[c] if isinstance(r.get(c), str) else cell(r.get(c), digits)
                                        for c in columns) + " |")
    return "\n".join(lines) + "\n"


def write_csv(path, rows, columns):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([r[c] if isinstance(r.get(c), str) else cell(r.get(c), 4) for c in columns])


def main(argv):
    csv_dir = None
    if len(argv) >= 2 and argv[0] == "--csv-dir":
        csv_dir, argv = pathlib.Path(argv[1]), argv[2:]
    if len(argv) != 1:
        sys.exit(__doc__)
    folder = pathlib.Path(argv[0])
    files = sorted(folder.glob("*.json"))
    if not files:
        sys.exit(f"bench_summary: no JSON files in {folder}")
    parsed = {f.stem: medians(f) for f in files}
    print("# Benchmark summary (medians, CPU time per call in microseconds)\n")
    print("Generated by `scripts/bench_summary.py` from `results/bench/*.json` (`./qsddre bench`).\n")

    core = parsed.get("bench_riccati_core")
    if core:
        entries, ctx = core
        print(f"bench_riccati_core: host {ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs, "
              f"load average {ctx.get('load_avg', '?')}, date {ctx.get('date', '?')}\n")
        size_cols = [f"n{n}_us" for n in SIZES]
        tables = [
            ("Per-step cost per solver and size (tau = 1 s; backward-* sizes at tau_s)", "per_step_cost.csv",
             per_step_rows(entries),
             ["solver", "mode", "tau_s", "translation_us", "orientation_us"] + size_cols + ["size_exponent", "failed"]),
            ("SLICOT reference in the same binary (CARE: SB02MD, Lyapunov: SB03MD)", "slicot_reference.csv",
             slicot_rows(entries), ["kernel", "translation_us", "orientation_us"] + size_cols + ["size_exponent"]),
            ("Cost growth with the horizon (cold)", "horizon_growth.csv", horizon_rows(entries),
             ["solver", "subsystem", "grows_with_horizon"] + [f"tau{tau_label(t)}_us" for t in HORIZONS]
             + ["horizon_exponent", "failed"]),
        ]
        for title, name, rows, columns in tables:
            print(f"## {title}\n")
            print(markdown(rows, columns))
            if csv_dir:
                write_csv(csv_dir / name, rows, columns)
        print("`failed`: cells whose solve returned a failure status (the time of a refusal). "
              "`size_exponent`: least-squares p of cpu time ~ n^p over n = 6, 12, 24, 48; "
              "`horizon_exponent`: q of time ~ tau^q over tau = 0.1 .. 100 s. "
              "`warm`: a new, slightly changed problem at every call with warm start on "
              "(orientation along a trajectory; random systems drifting smoothly).\n")

    print("## Every benchmark\n")
    for stem, (entries, ctx) in parsed.items():
        if not entries:
            continue
        print(f"### {stem}\n")
        print(f"host: {ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs at "
              f"{ctx.get('mhz_per_cpu', '?')} MHz, date {ctx.get('date', '?')}\n")
        print("| benchmark | real_us | cpu_us | counters |")
        print("| --- | --- | --- | --- |")
        for name, e in entries.items():
            c = ", ".join(f"{k}={v:.3g}" for k, v in sorted(e["counters"].items()))
            note = f" ({e['error'] or e['label']})" if e["error"] or e["label"] else ""
            print(f"| {name}{note} | {e['real_us']:.4g} | {e['cpu_us']:.4g} | {c} |")
        print()


if __name__ == "__main__":
    main(sys.argv[1:])
