"""Paper Section 7.1 / Table I from Python: PD, SMC, SDDRE and SDRE regulation
to (-2, 3, 1.5) m, the table printed and the position histories drawn with
matplotlib (Agg backend) into a PNG.

    ./qsddre python examples/python/table1_matplotlib.py [--out table1.png] [--smoke]

--smoke flies the scenario at 250 Hz control (as `regulation --quick`).
The paper's own Table I values are in results/regulation/table.md after
`./qsddre reproduce` (the regulation binary prints them beside ours).
"""

import argparse
import json
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import qsddre  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="table1.png", help="figure file (PNG)")
    parser.add_argument("--smoke", action="store_true", help="250 Hz control, as regulation --quick (CI)")
    args = parser.parse_args()

    scenario = json.loads(pathlib.Path(qsddre.builtin_scenario("regulation")).read_text())
    if args.smoke:
        scenario.update(control_rate_hz=250.0, log_rate_hz=50.0)
    flights = {name: qsddre.fly(scenario, controller=name) for name in scenario["controllers"]}

    print("| controller | plant | status | position error (mm) | energy | settle time (s) |")
    print("|---|---|---|---|---|---|")
    for name, f in flights.items():
        m = f["metrics"]
        print(f"| {name} | {f['plant']} | {f['status']} | {m['position_error_mm']:.4f} | {m['energy']:.6f} | "
              f"{m['settle_time_s']:.4f} |")

    figure, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for axis, column, target in zip(axes, ("x_m", "y_m", "z_m"), scenario["target"]["position_m"]):
        for name, f in flights.items():
            axis.plot(f["columns"]["t_s"], f["columns"][column], label=name, linestyle="--" if name == "sdre" else "-")
        axis.axhline(target, color="grey", linewidth=0.8, linestyle="--")
        axis.set_ylabel(column.replace("_m", " (m)"))
        axis.grid(True, linewidth=0.3)
    axes[0].legend(ncol=4, fontsize="small")
    axes[0].set_title("Regulation to (-2, 3, 1.5) m (paper Section 7.1, Figs. 2-4)")
    axes[-1].set_xlabel("t (s)")
    figure.tight_layout()
    figure.savefig(args.out, dpi=100)
    print(f"\nfigure: {args.out}")


if __name__ == "__main__":
    main()
