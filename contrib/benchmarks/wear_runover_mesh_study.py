#!/usr/bin/python3
"""Accuracy against cost of the 0 deg sinusoid runover (thesis 3.4.1, Figure 3.7).

The first passover of parameter_files/wear_runover/sinusoid_0deg_2d.prm (2d,
rigid tool, t_ext = 250 MPa) for the element sizes of the thesis' mesh study,
l_e = 13, 10 and 7 um, and at l_e = 10 um for three drag increments. Reports
mu_x of the passover (averaged over the drag from 1 to 2 lambda), the wall
time, Newton iterations and cut-backs, one case at a time (Release; the
assembly runs on all cores), and writes doc/benchmarks/wear_runover_mesh_study.{md,png}. The
thesis' values are withheld, so the chart shows how mu_x moves with l_e and
with the increment, not an error against a reference.

Usage: wear_runover_mesh_study.py [--binary build/bin/wear_runover]"""
import argparse
import os
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from wear_runover_runs import run_first_passover

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/wear_runover/sinusoid_0deg_2d.prm")
ELEMENT_SIZES = (0.013, 0.010, 0.007)
DRAG_INCREMENTS = (0.5, 0.25, 0.125)


def run(binary, folder, element_size, drag_increment):
    return run_first_passover(binary, SCENE, folder, [f"sheet/element size={element_size}",
                                                      f"load/drag increment={drag_increment}"])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    options = parser.parse_args()

    cases = [(h, 0.25) for h in ELEMENT_SIZES] + [(0.010, d) for d in DRAG_INCREMENTS if d != 0.25]
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for h, d in cases:
            result = run(options.binary, os.path.join(tmp, f"{h}-{d}"), h, d)
            results[(h, d)] = result
            p = result["passover"]
            print(f"l_e = {1000 * h:.0f} um, drag increment {d} l_e: "
                  + (f"mu_x = {float(p['mu_x']):.4f}, {result['summary']['wall_time']:.1f} s, "
                     f"{p['newton']} Newton, {p['cutbacks']} cut-backs" if p else "failed: " + result["error"]),
                  flush=True)

    out = os.path.join(ROOT, "doc", "benchmarks")
    os.makedirs(out, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7, 5))
    for label, keys, marker in (("l_e = 13, 10, 7 um (drag increment 0.25 l_e)",
                                 [(h, 0.25) for h in ELEMENT_SIZES], "o"),
                                ("l_e = 10 um, drag increment 0.5, 0.25, 0.125 l_e",
                                 [(0.010, d) for d in DRAG_INCREMENTS], "s")):
        points = [(results[k]["summary"]["wall_time"], float(results[k]["passover"]["mu_x"]), k)
                  for k in keys if results[k]["passover"]]
        ax.plot([p[0] for p in points], [p[1] for p in points], marker=marker, label=label)
        for t, mu, (h, d) in points:
            ax.annotate(f"{1000 * h:.0f} um, {d}", (t, mu), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("wall time of the passover [s] (Release, threaded assembly on 2 cores)")
    ax.set_ylabel("mu_x of the first passover")
    ax.set_title("0 deg sinusoid, t_ext = 250 MPa, rigid tool, 2d")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "wear_runover_mesh_study.png"), dpi=120)

    with open(os.path.join(out, "wear_runover_mesh_study.md"), "w") as f:
        f.write("# 0 deg sinusoid runover: mu_x against cost\n\n")
        f.write("Written by `contrib/benchmarks/wear_runover_mesh_study.py`: the first passover of "
                "`parameter_files/wear_runover/sinusoid_0deg_2d.prm` (Release, the assembly threaded on the 2 cores of the machine).\n\n")
        f.write("| l_e [um] | drag increment [l_e] | cells | mu_x | increments | Newton | cut-backs | "
                "wall time [s] |\n|---|---|---|---|---|---|---|---|\n")
        for h, d in cases:
            r = results[(h, d)]
            p = r["passover"]
            if p:
                f.write(f"| {1000 * h:.0f} | {d} | {r['summary']['cells']} | {float(p['mu_x']):.4f} | "
                        f"{p['increments']} | {p['newton']} | {p['cutbacks']} | "
                        f"{r['summary']['wall_time']:.1f} |\n")
            else:
                f.write(f"| {1000 * h:.0f} | {d} | {r['summary']['cells']} | failed: {r['error']} | | | | |\n")
        f.write("\n![mu_x against cost](wear_runover_mesh_study.png)\n")


if __name__ == "__main__":
    main()
