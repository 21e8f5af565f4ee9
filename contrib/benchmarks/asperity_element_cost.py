#!/usr/bin/python3
"""TRI6 against P1P1 on the asperity scene (thesis 4.5.2): which element buys
a given accuracy of the reaction-force curve (figure 4.28) for less.

Each element runs asperity_shearing.prm up to before crack initiation
(360 ms, u = 1.44 mm: contact closure, the rise and the plastic plateau; the
crack comes at 377-444 ms with these seeds, and after it the path depends on
round-off-sized details, doc/pfem_solid.md)
with the seeds 1, 0.7, 0.5 (the scene's) and 0.35 mm (point adaptivity
l_seed with them). The reference curve is the mean of the two 0.35 mm runs;
their difference is the reference's own uncertainty, stated with the table.
Error: the relative L2 difference of F_x(t) from the reference over the
output times. Cost: the wall time of the time loop (Release, one core per
run, two runs at a time). Writes doc/benchmarks/asperity_element_cost.md
and .png.

Usage: asperity_element_cost.py [--binary build/bin/asperity_shearing]
                                [--jobs 2]
Build in Release first (contrib/build.sh)."""
import argparse
import csv
import os
import tempfile
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from asperity_shearing_runs import ROOT, run_scene

ELEMENTS = ["P1P1", "TRI6"]
SEEDS = [1.0, 0.7, 0.5, 0.35]
END_TIME = 360.0
VELOCITY = 4e-3


def run(binary, element, seed, folder):
    summary = run_scene(binary, folder,
                        [f"discretisation/element={element}",
                         f"asperity pair/seed size={seed}",
                         f"point adaptivity/l_seed={seed}",
                         f"time/end time={END_TIME:g}",
                         f"asperity pair/top displacement={VELOCITY * END_TIME:g}"])
    with open(os.path.join(folder, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    return {"summary": summary,
            "t": np.array([float(r["time"]) for r in rows]),
            "F": np.array([float(r["reaction_force_x"]) for r in rows])}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/asperity_shearing"))
    parser.add_argument("--jobs", type=int, default=2)
    options = parser.parse_args()
    tmp = tempfile.mkdtemp()
    # The finest runs first, so that the two longest overlap.
    cases = [(e, s) for s in reversed(SEEDS) for e in ELEMENTS]
    with ThreadPoolExecutor(options.jobs) as pool:
        results = list(pool.map(
            lambda c: run(options.binary, *c, os.path.join(tmp, f"{c[0]}-{c[1]}")), cases))
    table = dict(zip(cases, results))

    # The common output times (every 2 ms) of every run that reached its end.
    grid = np.arange(2.0, END_TIME + 1e-9, 2.0)

    def curve(r):
        return np.interp(grid, r["t"], r["F"])

    finest = [table[(e, SEEDS[-1])] for e in ELEMENTS]
    reference = 0.5 * (curve(finest[0]) + curve(finest[1]))
    norm = np.linalg.norm(reference)
    spread = np.linalg.norm(curve(finest[0]) - curve(finest[1])) / norm

    out = os.path.join(ROOT, "doc", "benchmarks")
    fig, (ax_curve, ax_cost) = plt.subplots(1, 2, figsize=(12, 4.8))
    lines = []
    for e, marker in zip(ELEMENTS, ("o", "s")):
        costs, errors = [], []
        for s in SEEDS:
            r = table[(e, s)]
            summary = r["summary"]
            completed = summary["completed"]
            error = np.linalg.norm(curve(r) - reference) / norm if completed else float("nan")
            wall = summary["wall_time_seconds"]["time_loop"]
            lines.append(f"| {e} | {s:g} | {'yes' if completed else 'no, ' + format(summary['final_time'], 'g') + ' ms'}"
                         f" | {summary['steps']} | {summary['rollbacks']} | {summary['newton_iterations']}"
                         f" | {wall:.0f} s | {error:.2%} |\n")
            ax_curve.plot(VELOCITY * r["t"], r["F"], label=f"{e}, seed {s:g} mm",
                          linestyle="-" if e == "P1P1" else "--")
            if completed and s != SEEDS[-1]:
                costs.append(wall)
                errors.append(error)
        ax_cost.loglog(costs, errors, marker=marker, label=e)
    ax_curve.set_xlabel("top displacement u [mm]")
    ax_curve.set_ylabel("horizontal reaction F_x [N/mm]")
    ax_curve.set_title(f"asperity scene up to {END_TIME:g} ms")
    ax_curve.grid(True, alpha=0.3)
    ax_curve.legend(fontsize=7)
    ax_cost.axhline(spread, color="grey", linewidth=0.8, label="difference of the two references")
    ax_cost.set_xlabel("wall time of the run [s] (Release, one core)")
    ax_cost.set_ylabel("relative L2 error of F_x(t)")
    ax_cost.set_title("accuracy against cost (seeds 1, 0.7, 0.5 mm)")
    ax_cost.grid(True, which="both", alpha=0.3)
    ax_cost.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "asperity_element_cost.png"), dpi=120)

    with open(os.path.join(out, "asperity_element_cost.md"), "w") as f:
        f.write("# TRI6 against P1P1 on the asperity scene\n\n"
                "`contrib/benchmarks/asperity_element_cost.py`: `asperity_shearing.prm` to "
                f"{END_TIME:g} ms (u = {VELOCITY * END_TIME:g} mm, before crack initiation), seed sizes "
                "(and point adaptivity l_seed) as listed, Release, one core per run, two runs at a time. "
                "Error: relative L2 difference of F_x(t) over the output times from the mean of the two "
                f"0.35 mm runs, which differ from each other by {spread:.2%}.\n\n"
                "| element | seed (mm) | reached the end | steps | rollbacks | Newton | wall | error of F_x(t) |\n"
                "|---|---|---|---|---|---|---|---|\n")
        f.writelines(lines)
        f.write("\n![accuracy against cost](asperity_element_cost.png)\n")
    print("wrote doc/benchmarks/asperity_element_cost.md")


if __name__ == "__main__":
    main()
