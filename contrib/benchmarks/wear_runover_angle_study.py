#!/usr/bin/python3
"""Effective friction against the sliding angle (thesis 3.4.1, 3d cut-outs).

The first passover of parameter_files/wear_runover/sinusoid_45deg_3d.prm at
the sliding angles 0, 22.5, 45, 67.5 and 90 deg, with the top of the sheet
free in z (the issue's condition, which makes the net lateral force vanish)
and fixed in z (the top takes a lateral reaction), or one of the two. Reports
mu_x, mu_z, alpha_res and the cost (Release, the assembly threaded on all
cores) and writes doc/benchmarks/wear_runover_angle_study_<l_e>um.{md,png}.
The element size is a parameter: at the thesis' l_e = 10 um a 45 deg passover
takes 9 minutes, the 22.5 and 67.5 deg cut-outs are larger, so the default is
a coarser 20 um.

Usage: wear_runover_angle_study.py [--binary build/bin/wear_runover]
                                   [--element-size 0.02] [--top free|fixed|both]
                                   [--angles 0 22.5 45 67.5 90] [--report NAME]

--angles runs a subset (the fine cut-outs take an hour each); --report names
the files written in doc/benchmarks (default wear_runover_angle_study_<l_e>um)."""
import argparse
import os
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from wear_runover_runs import run_first_passover

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/wear_runover/sinusoid_45deg_3d.prm")
ANGLES = (0.0, 22.5, 45.0, 67.5, 90.0)
TOP_CONDITIONS = ("free", "fixed")


def run(binary, folder, angle, top, element_size):
    settings = ["output/print timing=false", f"tool/sliding angle={angle}", f"load/top in z={top}",
                f"sheet/element size={element_size}"]
    if angle == 0.0:
        # The z-invariant surface: a cut-out of two elements' width.
        settings.append(f"tool/invariant width={2 * element_size}")
    return run_first_passover(binary, SCENE, folder, settings)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    parser.add_argument("--element-size", type=float, default=0.02)
    parser.add_argument("--top", choices=("free", "fixed", "both"), default="both")
    parser.add_argument("--angles", type=float, nargs="+", default=list(ANGLES))
    parser.add_argument("--report", default=None)
    options = parser.parse_args()
    h = options.element_size
    top_conditions = TOP_CONDITIONS if options.top == "both" else (options.top,)
    angles_run = tuple(options.angles)
    name = options.report or f"wear_runover_angle_study_{1000 * h:.0f}um"

    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for top in top_conditions:
            for angle in angles_run:
                result = run(options.binary, os.path.join(tmp, f"{angle}-{top}"), angle, top, h)
                results[(angle, top)] = result
                p = result["passover"]
                print(f"{angle} deg, top {top} in z: "
                      + (f"mu_x = {float(p['mu_x']):.4f}, mu_z = {float(p['mu_z']):.4f}, "
                         f"{result['summary']['wall_time']:.1f} s, {p['newton']} Newton"
                         if p else "failed: " + result["error"]), flush=True)

    out = os.path.join(ROOT, "doc", "benchmarks")
    os.makedirs(out, exist_ok=True)
    fig, (ax, ax_cost) = plt.subplots(1, 2, figsize=(11, 4.5))
    for top, marker in zip(top_conditions, ("o", "s")):
        done = [(a, results[(a, top)]) for a in angles_run if results[(a, top)]["passover"]]
        angles = [a for a, _ in done]
        ax.plot(angles, [float(r["passover"]["mu_x"]) for _, r in done], marker=marker,
                label=f"mu_x, top {top} in z")
        ax.plot(angles, [float(r["passover"]["mu_z"]) for _, r in done], marker=marker, linestyle="--",
                label=f"mu_z, top {top} in z")
        ax_cost.plot(angles, [r["summary"]["wall_time"] for _, r in done], marker=marker, label=f"top {top} in z")
    ax.axhline(0.15, color="grey", linewidth=0.8, label="local mu = 0.15")
    ax.set_xlabel("sliding angle [deg]")
    ax.set_ylabel("effective friction of the first passover")
    ax.set_title(f"sinusoid, t_ext = 250 MPa, rigid tool, 3d, l_e = {1000 * h:.0f} um")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax_cost.set_xlabel("sliding angle [deg]")
    ax_cost.set_ylabel("wall time of the passover [s] (Release, threaded assembly)")
    ax_cost.grid(True, alpha=0.3)
    ax_cost.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + ".png"), dpi=120)

    with open(os.path.join(out, name + ".md"), "w") as f:
        f.write("# Sinusoid runover in 3d: effective friction against the sliding angle\n\n")
        f.write("Written by `contrib/benchmarks/wear_runover_angle_study.py`: the first passover of "
                f"`parameter_files/wear_runover/sinusoid_45deg_3d.prm` at l_e = {1000 * h:.0f} um "
                "(Release, the assembly threaded on all cores); mu averaged over the drag from 1 to 2 lambda.\n\n")
        f.write("| angle [deg] | top in z | cells | mu_x | mu_z | alpha_res [deg] | increments | Newton | "
                "cut-backs | wall time [s] |\n|---|---|---|---|---|---|---|---|---|---|\n")
        for top in top_conditions:
            for angle in angles_run:
                r = results[(angle, top)]
                p = r["passover"]
                if p:
                    f.write(f"| {angle} | {top} | {r['summary']['cells']} | {float(p['mu_x']):.4f} | "
                            f"{float(p['mu_z']):.4f} | {float(p['alpha_res']):.1f} | {p['increments']} | "
                            f"{p['newton']} | {p['cutbacks']} | {r['summary']['wall_time']:.1f} |\n")
                else:
                    f.write(f"| {angle} | {top} | {r['summary']['cells']} | failed: {r['error']} "
                            "| | | | | | |\n")
        f.write(f"\n![mu against the sliding angle]({name}.png)\n")


if __name__ == "__main__":
    main()
