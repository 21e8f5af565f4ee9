#!/usr/bin/python3
"""Parameter studies of the two rubber blocks of thesis section 4.1.3.

- Highly constrained block: P1P1 with alpha_s^phi in {1, 100, 1e3, K/10, K},
  PFEM and FEM; TRI3 and TRI6, PFEM and FEM (cf. Figures 4.4 and 4.6).
- Moderately constrained block: P1P1 and TRI6 with CPM, BTM-ISO0/1/2 on
  16x16 and 32x32 grids (cf. Figure 4.13).
Writes doc/benchmarks/rubber_blocks.md and two PNG charts.

Usage: rubber_block_studies.py [--binary build/bin/asperity_shearing] [--jobs 2]"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(binary, scene, folder, settings):
    args = [binary, os.path.join(ROOT, "parameter_files/asperity_shearing", scene + ".prm"),
            "--output", folder, "--set", "output/vtu every=0", "--set", "output/print timing=false"]
    for s in settings:
        args += ["--set", s]
    subprocess.run(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(folder, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    return summary, rows


def plot_run(ax, x, y, label, reached, full, unit, style="-"):
    """One run's curve; a run that stopped before the full load ends in a cross, and its label says where."""
    stopped = reached < full * (1 - 1e-9)
    if stopped:
        label += f" (stopped at {reached:.3g} {unit})"
    line, = ax.plot(x, y, style, label=label)
    if stopped:
        ax.plot(x[-1:], y[-1:], "x", color=line.get_color(), markersize=9, markeredgewidth=2)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/asperity_shearing"))
    parser.add_argument("--jobs", type=int, default=2)
    options = parser.parse_args()

    cases = []
    for method in ("PFEM", "FEM"):
        for alpha in ("1", "100", "1000", "K/10", "100000"):
            cases.append(("highly_constrained_block", f"P1P1 alpha={alpha} {method}",
                          [f"discretisation/method={method}", f"discretisation/stabilisation factor={alpha}"]))
        for element in ("TRI3", "TRI6"):
            cases.append(("highly_constrained_block", f"{element} {method}",
                          [f"discretisation/method={method}", f"discretisation/element={element}"]))
    for grid in (16, 32):
        # l_seed of the point adaptivity is the seed spacing.
        grid_settings = [f"geometry/columns={grid}", f"geometry/rows={grid}", f"point adaptivity/l_seed={50 / grid}"]
        for element in ("P1P1", "TRI6"):
            for transfer in ("CPM", "BTM-ISO0", "BTM-ISO1", "BTM-ISO2"):
                cases.append(("moderately_constrained_block", f"{element} {grid}x{grid} {transfer}",
                              grid_settings + [f"discretisation/element={element}", f"transfer/method={transfer}"]))
    # What the scene's two choices do (where the method fails without them).
    grid_settings = ["geometry/columns=16", "geometry/rows=16", "point adaptivity/l_seed=3.125"]
    cases.append(("moderately_constrained_block", "P1P1 16x16 BTM-ISO2, no point adaptivity",
                  grid_settings + ["point adaptivity/enable=false"]))
    cases.append(("moderately_constrained_block", "P1P1 16x16 BTM-ISO2, top u_x free, no point adaptivity",
                  grid_settings + ["point adaptivity/enable=false", "boundary conditions/top=none"]))

    results = {}
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ThreadPoolExecutor(options.jobs) as pool:
        futures = {pool.submit(run, options.binary, scene, os.path.join(tmp, str(i)), settings): (scene, label)
                   for i, (scene, label, settings) in enumerate(cases)}
        for future in concurrent.futures.as_completed(futures):
            results[futures[future]] = future.result()
            print("done", futures[future][1])

    out = os.path.join(ROOT, "doc/benchmarks/rubber_blocks.md")
    with open(out, "w") as f:
        f.write("# Rubber-block studies (measured by contrib/benchmarks/rubber_block_studies.py)\n\n")
        f.write("## Highly constrained block (4.1.3.1): final indenter force\n\n")
        f.write("| run | reached u_pre [mm] | F_y at the end [N/mm] | steps | rollbacks | first connectivity change at u_pre [mm] |\n")
        f.write("|---|---|---|---|---|---|\n")
        for scene, label, _ in cases:
            if scene != "highly_constrained_block":
                continue
            summary, rows = results[(scene, label)]
            first = next((-float(r["monitor_uy"]) for r in rows if float(r["n_changed_elements"]) > 0), None)
            f.write(f"| {label} | {-summary['final_monitor_uy']:.3f} | {summary['final_reaction_force_y']:.4f} | "
                    f"{summary['steps']} | {summary['rollbacks']} | {'-' if first is None else f'{first:.3f}'} |\n")
        f.write("\n## Moderately constrained block (4.1.3.2): u_y^mid\n\n")
        f.write("| run | reached load [MPa] | u_y^mid at t = 2 ms (6 MPa) [mm] | u_y^mid at the end [mm] | steps | rollbacks | changed cells (sum) |\n")
        f.write("|---|---|---|---|---|---|---|\n")
        for scene, label, _ in cases:
            if scene != "moderately_constrained_block":
                continue
            summary, rows = results[(scene, label)]
            at2 = next((float(r["monitor_uy"]) for r in rows if abs(float(r["time"]) - 2.0) < 1e-9), float("nan"))
            changed = sum(float(r["n_changed_elements"]) for r in rows)
            f.write(f"| {label} | {30 * summary['final_time'] / 10:.2f} | {at2:.4f} | {summary['final_monitor_uy']:.4f} | "
                    f"{summary['steps']} | {summary['rollbacks']} | {changed:.0f} |\n")
    print("wrote", out)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for scene, label, _ in cases:
        if scene == "highly_constrained_block" and not label.startswith("TRI3"):
            summary, rows = results[(scene, label)]
            plot_run(ax, [-float(r["monitor_uy"]) for r in rows], [-float(r["reaction_force_y"]) for r in rows],
                     label, -summary["final_monitor_uy"], 0.2, "mm",
                     "--" if label.endswith(" FEM") else "-")
    ax.set_xlabel("indenter displacement u_pre [mm]")
    ax.set_ylabel("indenter force -F_y [N/mm]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "doc/benchmarks/highly_constrained_block.png"), dpi=110)

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    for ax, grid in zip(axes, (16, 32)):
        for scene, label, _ in cases:
            if scene == "moderately_constrained_block" and f"{grid}x{grid}" in label and "," not in label:
                summary, rows = results[(scene, label)]
                # Against the load, not the step count: rollbacks add steps.
                plot_run(ax, [30 * float(r["time"]) / 10 for r in rows], [float(r["monitor_uy"]) for r in rows],
                         label, 30 * summary["final_time"] / 10, 30.0, "MPa")
        ax.set_xlabel("dead-load traction t_0 [MPa] (= time step x 0.03)")
        ax.set_ylabel("u_y^mid [mm]")
        ax.set_title(f"{grid}x{grid}")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "doc/benchmarks/moderately_constrained_block.png"), dpi=110)


if __name__ == "__main__":
    main()
