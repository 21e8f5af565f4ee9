#!/usr/bin/python3
"""Speed-accuracy frontier of the elements on the elastoplastic Cook's membrane.

TRI3, TRI6 and P1P1 (alpha_s^phi = K/10), FEM, on 4, 8, 16 and 32 elements per
side, against the finite-strain reference of Simo & Armero (1992): tip
displacement 6.93-7.00 (code_aster ssnp179a 7.00031, FinEALE 6.92-6.93); the
error is measured from the middle of that interval, 6.965, whose half width
(0.5 %) is the resolution of the reference. Runs one case at a time (timings
are wall times of the time loop, Release build, one core) and writes
doc/benchmarks/cooks_membrane_frontier.{md,png}.

Usage: cooks_membrane_frontier.py [--binary build/bin/asperity_shearing]"""
import argparse
import json
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REFERENCE = 6.965
REFERENCE_HALF_WIDTH = 0.035
MESHES = (4, 8, 16, 32)
ELEMENTS = ("TRI3", "TRI6", "P1P1")


def run(binary, folder, element, n):
    args = [binary, os.path.join(ROOT, "parameter_files/asperity_shearing/cooks_membrane_elastoplastic.prm"),
            "--output", folder, "--set", "output/vtu every=0", "--set", "output/print timing=false",
            "--set", f"discretisation/element={element}", "--set", "discretisation/method=FEM",
            "--set", f"Cook's membrane/elements per side={n}"]
    subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/asperity_shearing"))
    options = parser.parse_args()

    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for element in ELEMENTS:
            for n in MESHES:
                summary = run(options.binary, os.path.join(tmp, f"{element}-{n}"), element, n)
                results[(element, n)] = summary
                print(f"{element} {n:2d}: u_tip = {summary['final_monitor_uy']:.4f}, "
                      f"{summary['wall_time_seconds']['time_loop']:.2f} s", flush=True)

    out = os.path.join(ROOT, "doc", "benchmarks")
    os.makedirs(out, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7, 5))
    for element, marker in zip(ELEMENTS, ("o", "s", "^")):
        times = [results[(element, n)]["wall_time_seconds"]["time_loop"] for n in MESHES]
        errors = [abs(results[(element, n)]["final_monitor_uy"] - REFERENCE) / REFERENCE for n in MESHES]
        ax.loglog(times, errors, marker=marker, label=element)
        for n, t, e in zip(MESHES, times, errors):
            ax.annotate(str(n), (t, e), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.axhline(REFERENCE_HALF_WIDTH / REFERENCE, color="gray", ls="--", lw=1,
               label="spread of the published values")
    ax.axhline(0.03, color="red", ls=":", lw=1, label="3 % (test tolerance)")
    ax.set_xlabel("wall time of the run [s] (one core, Release)")
    ax.set_ylabel("|u_tip - 6.965| / 6.965")
    ax.set_title("Elastoplastic Cook's membrane, FEM (labels: elements per side)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cooks_membrane_frontier.png"), dpi=120)

    with open(os.path.join(out, "cooks_membrane_frontier.md"), "w") as f:
        f.write("# Elastoplastic Cook's membrane: accuracy against cost\n\n")
        f.write("Written by `contrib/benchmarks/cooks_membrane_frontier.py` (FEM, 50 load steps, "
                "Release, one core). Reference: Simo & Armero (1992), tip displacement 6.93-7.00; "
                "error measured from 6.965.\n\n")
        f.write("| element | per side | cells | tip u_y | error | Newton its | wall time [s] |\n")
        f.write("|---|---|---|---|---|---|---|\n")
        for element in ELEMENTS:
            for n in MESHES:
                s = results[(element, n)]
                error = abs(s["final_monitor_uy"] - REFERENCE) / REFERENCE
                f.write(f"| {element} | {n} | {2 * n * n} | {s['final_monitor_uy']:.4f} | {100 * error:.2f} % | "
                        f"{s['newton_iterations']} | {s['wall_time_seconds']['time_loop']:.2f} |\n")
        f.write("\n![frontier](cooks_membrane_frontier.png)\n")


if __name__ == "__main__":
    main()
