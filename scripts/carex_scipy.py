#!/usr/bin/python3
"""SciPy as the third CAREX peer: scipy.linalg.solve_continuous_are on every
example of a carex_table run, against the same references.

    scripts/carex_scipy.py [--carex results/carex_table] [--out results/carex_scipy] [--check]

Reads carex_table's matrices.json (A, B, Q, R and the reference root of each
example that has one) and table.csv (our error, status, SB02MD's and SB02OD's
errors), and writes table.csv / table.md / summary.txt into --out: per example
SciPy's error max|X - X_ref| / max|X_ref| (the quantity FERR bounds, as in
carex_table), the best of SB02MD, SB02OD and SciPy, and whether our error is
within 10x of it. --check exits 1 unless at least 90 % of the examples with a
reference are within 10x of the best of the three and every other one has a
failure status (the CARE driver's promise on the collection).
"""

import argparse
import csv
import json
import math
import os
import sys

import numpy as np
import scipy
import scipy.linalg

WITHIN_FACTOR = 10.0  # "within 10x of the best peer"
REQUIRED_SHARE = 0.9  # of the examples with a reference
ERROR_FLOOR = 1e-15  # a peer exact to rounding counts as 1e-15, as in carex_table


def number(value):
    return "nan" if value is None or math.isnan(value) else f"{value:.2e}"


def peer_error(text):
    """carex_table's peer column: a number, 'nan', or 'info=K' (the peer failed)."""
    return math.nan if text.startswith("info=") else float(text)


def scipy_root(example):
    A, B, Q, R = (np.array(example[k], dtype=float) for k in "ABQR")
    try:
        X = scipy.linalg.solve_continuous_are(A, B, Q, R)
    except (np.linalg.LinAlgError, ValueError) as error:
        return None, f"fails: {error}".replace("\n", " ")
    if not np.all(np.isfinite(X)):
        return None, "fails: non-finite root"
    return X, "ok"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--carex", default="results/carex_table", help="a carex_table --out directory")
    parser.add_argument("--out", default="results/carex_scipy", help="output directory")
    parser.add_argument("--check", action="store_true", help="exit 1 unless the bounds above hold")
    args = parser.parse_args()
    try:
        with open(os.path.join(args.carex, "matrices.json")) as f:
            examples = {e["example"]: e for e in json.load(f)}
        with open(os.path.join(args.carex, "table.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, ValueError) as error:
        sys.exit(f"carex_scipy: cannot read the carex_table run in {args.carex}: {error} (run carex_table first)")

    header = ["example", "n", "status", "our_error", "sb02md_error", "sb02od_error", "scipy_error", "scipy_status",
              "best_peer", "within_10x_best_of_three"]
    out_rows, with_reference, within, unexplained = [], 0, 0, []
    for row in rows:
        example = examples.get(row["example"])
        if example is None:  # no reference root: nothing to compare
            continue
        with_reference += 1
        X, scipy_status = scipy_root(example)
        X_ref = np.array(example["X_ref"], dtype=float)
        scipy_error = math.nan if X is None else float(np.abs(X - X_ref).max() / np.abs(X_ref).max())
        peers = {"sb02md": peer_error(row["sb02md_error"]), "sb02od": peer_error(row["sb02od_error"]),
                 "scipy": scipy_error}
        finite = {k: v for k, v in peers.items() if not math.isnan(v)}
        best_name = min(finite, key=finite.get) if finite else "none"
        best = max(finite[best_name], ERROR_FLOOR) if finite else math.inf
        ours = float(row["our_error"])
        ok = not math.isnan(ours) and ours <= WITHIN_FACTOR * best
        within += ok
        if not ok and row["status"] == "success":
            unexplained.append(row["example"])
        out_rows.append([row["example"], row["n"], row["status"], number(ours), number(peers["sb02md"]),
                         number(peers["sb02od"]), number(scipy_error), scipy_status, best_name,
                         "yes" if ok else "no"])

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "table.csv.tmp"), "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows([header] + out_rows)
    markdown = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    markdown += ["| " + " | ".join(r) + " |" for r in out_rows]
    with open(os.path.join(args.out, "table.md.tmp"), "w") as f:
        f.write("\n".join(markdown) + "\n")
    summary = (f"{within} of {with_reference} examples with a reference within {WITHIN_FACTOR:g}x of the best of "
               f"SB02MD, SB02OD and SciPy {scipy.__version__}; successes outside it: "
               f"{', '.join(unexplained) if unexplained else 'none'}\n")
    with open(os.path.join(args.out, "summary.txt.tmp"), "w") as f:
        f.write(summary)
    for name in ("table.csv", "table.md", "summary.txt"):  # complete files only, never half-written ones
        os.replace(os.path.join(args.out, name + ".tmp"), os.path.join(args.out, name))
    print("\n".join(markdown))
    print(summary, end="")
    if args.check:
        if with_reference == 0:
            sys.exit("carex_scipy: --check: no example with a reference in the run")
        if within < REQUIRED_SHARE * with_reference or unexplained:
            sys.exit(f"carex_scipy: --check failed: {within} of {with_reference} within {WITHIN_FACTOR:g}x "
                     f"(need {REQUIRED_SHARE:.0%}); successes outside: {unexplained}")


if __name__ == "__main__":
    main()
