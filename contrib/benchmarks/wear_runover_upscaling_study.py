#!/usr/bin/python3
"""The upscaling step of the geometry update (3.34): the 0 deg sinusoid
(parameter_files/wear_runover/sinusoid_0deg_2d.prm as shipped) run to a number
of cycles with the largest wear depth per passover delta_max l_e at
delta_max = 0.02 (the thesis' value, the scene's default), 0.01 and 0.005
(`wear/maximum depth ratio`). Shows what the explicit update does to the
passover-to-passover course of mu_x and what a smaller step costs (Release, the
assembly threaded on all cores). Writes
doc/benchmarks/wear_runover_upscaling_study.{md,png}.

Each passover's mu_x belongs to the cycles before it (the tool it ran on).
The zigzag is the mean over the inner passovers of |mu_k - the straight line
through its two neighbours at its cycles|, which a smooth course keeps small
whatever its slope; the trend is mu_x of a straight line fitted against the
cycles, at half the target. The last passover is left out of both where the
target clipped its upscaling.

Usage: wear_runover_upscaling_study.py [--binary build/bin/wear_runover] [--cycles 30000]"""
import argparse
import csv
import json
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/wear_runover/sinusoid_0deg_2d.prm")
DEPTH_RATIOS = (0.02, 0.01, 0.005)


def run(binary, folder, depth_ratio, cycles):
    subprocess.run([binary, SCENE, "--output", folder, "--set", "output/sheet vtu every=0",
                    "--set", "output/print timing=false", "--set", f"wear/target cycles={cycles}",
                    "--set", f"wear/maximum depth ratio={depth_ratio}"],
                   stdout=subprocess.DEVNULL, check=True)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(folder, "wear_history.csv")) as f:
        history = list(csv.DictReader(f))
    return summary, history


def course(history):
    """(cycles before, mu_x) of the passovers, without a last one whose
    upscaling the target clipped."""
    points = [(float(r["cycles"]) - float(r["upscaling"]), float(r["mu_x"])) for r in history]
    if len(history) > 2 and float(history[-1]["upscaling"]) < 0.5 * float(history[-2]["upscaling"]):
        points.pop()
    return points


def zigzag(points):
    inner = []
    for (c0, m0), (c, m), (c1, m1) in zip(points, points[1:], points[2:]):
        inner.append(abs(m - (m0 + (m1 - m0) * (c - c0) / (c1 - c0))))
    return sum(inner) / len(inner) if inner else float("nan")


def trend(points, at):
    """mu_x of the least-squares line through @p points at @p at cycles."""
    n = len(points)
    if n < 2:
        return float("nan")
    mc = sum(c for c, _ in points) / n
    mm = sum(m for _, m in points) / n
    slope = sum((c - mc) * (m - mm) for c, m in points) / sum((c - mc) ** 2 for c, _ in points)
    return mm + slope * (at - mc)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    parser.add_argument("--cycles", type=float, default=30000)
    options = parser.parse_args()

    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for ratio in DEPTH_RATIOS:
            results[ratio] = run(options.binary, os.path.join(tmp, str(ratio)), ratio, options.cycles)
            summary, history = results[ratio]
            print(f"delta_max = {ratio}: {summary['passovers']} passovers, {summary['wall_time']:.0f} s, "
                  f"last mu_x {summary['final_mu_x']:.4f}")

    out = os.path.join(ROOT, "doc", "benchmarks")
    os.makedirs(out, exist_ok=True)
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    for ratio, marker in zip(DEPTH_RATIOS, ("o-", "s-", "^-")):
        history = results[ratio][1]
        cycles = [float(r["cycles"]) for r in history]
        # A passover measures the friction of the tool it ran on, before its
        # wear was upscaled onto it; "cycles" counts them after.
        before = [c - float(r["upscaling"]) for c, r in zip(cycles, history)]
        a.plot(before, [float(r["mu_x"]) for r in history], marker, markersize=3, label=f"delta_max = {ratio}")
        b.plot(cycles, [1e3 * float(r["max_wear_depth"]) for r in history], marker, markersize=3,
               label=f"delta_max = {ratio}")
    a.set_xlabel("cycles before the passover")
    a.set_ylabel("mu_x of the passover")
    b.set_xlabel("cycles")
    b.set_ylabel("largest wear depth of the tool [um]")
    for axis in (a, b):
        axis.legend(fontsize=8)
    fig.suptitle("0 deg sinusoid, l_e = 10 um, 2d: the upscaling step delta_max l_e of (3.34)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "wear_runover_upscaling_study.png"), dpi=120)

    with open(os.path.join(out, "wear_runover_upscaling_study.md"), "w") as f:
        f.write("# The upscaling step of the geometry update\n\n")
        f.write("Written by `contrib/benchmarks/wear_runover_upscaling_study.py`: `parameter_files/wear_runover/"
                f"sinusoid_0deg_2d.prm` as shipped, run to {options.cycles:.0f} cycles with `wear/maximum depth "
                "ratio` delta_max = 0.02 (the thesis' value and the default), 0.01 and 0.005 (Release, the assembly "
                f"threaded on the {os.cpu_count()} cores of the machine, no sheet VTU). Each passover's mu_x at the "
                "cycles before it; zigzag: the mean over the inner passovers of |mu_k - the line through its "
                "neighbours|; trend: a straight line fitted to mu_x against the cycles (a last passover that the "
                "target clipped left out of both).\n\n")
        half = 0.5 * options.cycles
        f.write(f"| delta_max | passovers | wall time [s] | Newton | mu_x, first -> last | trend of mu_x at {half:.0f} "
                "cycles | zigzag of mu_x | largest wear depth [um] |\n|---|---|---|---|---|---|---|---|\n")
        for ratio in DEPTH_RATIOS:
            summary, history = results[ratio]
            mu = [float(r["mu_x"]) for r in history]
            points = course(history)
            newton = sum(int(r["newton"]) for r in history)
            f.write(f"| {ratio} | {summary['passovers']} | {summary['wall_time']:.0f} | {newton} | "
                    f"{mu[0]:.4f} -> {mu[-1]:.4f} | {trend(points, half):.4f} | {zigzag(points):.4f} | "
                    f"{1e3 * summary['max_wear_depth']:.3f} |\n")
        f.write("\n![mu_x and the largest wear depth against cycles](wear_runover_upscaling_study.png)\n")


if __name__ == "__main__":
    main()
