#!/usr/bin/python3
"""The whole 0 deg sinusoid wear study of thesis 3.4.1: parameter_files/wear_runover/sinusoid_0deg_2d.prm
(2d, rigid tool, t_ext = 250 MPa, l_e = 10 um) run to its 300k cycles, passover after passover
(Release, the assembly threaded on all cores). Writes doc/benchmarks/wear_runover_study.md (wall time,
passovers, Newton iterations, cut-backs and rezones, mu_x and the largest wear depth against cycles)
and doc/benchmarks/wear_runover_study.png (mu_x and m against the cycles before each passover, the
largest wear depth against the cycles after it; the tool's wear depth along x at the end).

Usage: wear_runover_study.py [--binary build/bin/wear_runover] [--output DIR]
With --output DIR holding a completed run (summary.json says so), only the report is written."""
import argparse
import csv
import json
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from wear_runover_runs import completed

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/wear_runover/sinusoid_0deg_2d.prm")


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def report(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    history = read_csv(os.path.join(folder, "wear_history.csv"))
    cycles = [float(r["cycles"]) for r in history]
    # A passover measures the friction of the tool it ran on, before its wear
    # was upscaled onto it; "cycles" counts them after.
    before = [float(r["cycles"]) - float(r["upscaling"]) for r in history]
    last_tool = sorted(p for p in os.listdir(folder) if p.startswith("tool-") and p.endswith(".csv"))[-1]
    tool = read_csv(os.path.join(folder, last_tool))

    out = os.path.join(ROOT, "doc", "benchmarks")
    os.makedirs(out, exist_ok=True)
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(14, 4))
    a.plot(before, [float(r["mu_x"]) for r in history], "o-", markersize=3, label="mu_x")
    a.plot(before, [float(r["m"]) for r in history], "^:", markersize=3, label="m")
    a.axhline(0.15, color="gray", lw=0.8, label="local mu = 0.15")
    a.set_xlabel("cycles before the passover")
    a.set_ylabel("effective friction of the passover")
    a.legend(fontsize=8)
    b.plot(cycles, [1e3 * float(r["max_wear_depth"]) for r in history], "o-", markersize=3)
    b.set_xlabel("cycles")
    b.set_ylabel("largest wear depth of the tool [um]")
    c.plot([float(r["x"]) for r in tool], [1e3 * float(r["wear_depth"]) for r in tool])
    c.set_xlabel("x on the tool [mm]")
    c.set_ylabel(f"wear depth after {summary['cycles']:.0f} cycles [um]")
    fig.suptitle("0 deg sinusoid (lambda = 200 um, amplitude 10 um), t_ext = 250 MPa, l_e = 10 um, 2d")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "wear_runover_study.png"), dpi=120)

    newton = sum(int(r["newton"]) for r in history)
    cutbacks = sum(int(r["cutbacks"]) for r in history)
    rezones = sum(int(r["rezones"]) for r in history)
    with open(os.path.join(out, "wear_runover_study.md"), "w") as f:
        f.write("# The whole 0 deg sinusoid wear study\n\n")
        f.write("Written by `contrib/benchmarks/wear_runover_study.py`: `parameter_files/wear_runover/"
                f"sinusoid_0deg_2d.prm` as shipped (Release, the assembly threaded on the {os.cpu_count()} cores "
                "of the machine, no sheet VTU).\n\n")
        f.write(f"- completed: {'yes' if summary['completed'] else 'no'} ({summary['stop_reason']}), "
                f"{summary['cycles']:.0f} cycles in {summary['passovers']} passovers\n")
        f.write(f"- wall time {summary['wall_time']:.0f} s (assembly {summary['wall_time_assembly']:.0f} s, "
                f"linear solves {summary['wall_time_solve']:.0f} s), "
                f"{summary['wall_time'] / summary['passovers']:.1f} s per passover\n")
        f.write(f"- {newton} Newton iterations, {cutbacks} cut-backs, {rezones} rezones of the sheet\n")
        f.write(f"- mu_x {summary['initial_mu_x']:.4f} (first passover) -> {summary['final_mu_x']:.4f} (last), "
                f"largest wear depth {1e3 * summary['max_wear_depth']:.2f} um, worn volume "
                f"{summary['worn_volume']:.4g} mm^2 per mm of width\n\n")
        f.write("| passover | cycles | M | mu_x | m | largest wear depth [um] | Newton | cut-backs | rezones |\n"
                "|---|---|---|---|---|---|---|---|---|\n")
        for i, r in enumerate(history):
            if i < 5 or i % 5 == 4 or i == len(history) - 1:
                f.write(f"| {r['passover']} | {float(r['cycles']):.0f} | {float(r['upscaling']):.0f} | "
                        f"{float(r['mu_x']):.4f} | {float(r['m']):.4f} | {1e3 * float(r['max_wear_depth']):.3f} | "
                        f"{r['newton']} | {r['cutbacks']} | {r['rezones']} |\n")
        f.write("\n![mu_x and wear against cycles](wear_runover_study.png)\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    parser.add_argument("--output", default=None)
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = options.output or os.path.join(tmp, "study")
        if not completed(folder):
            subprocess.run([options.binary, SCENE, "--output", folder, "--set", "output/sheet vtu every=0"],
                           check=False)
        report(folder)


if __name__ == "__main__":
    main()
