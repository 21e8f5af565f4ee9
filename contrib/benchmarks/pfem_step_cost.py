#!/usr/bin/python3
"""Cost of one PFEM step, split into remeshing, transfer, assembly and solve.

Moderately constrained rubber block (thesis 4.1.3.2) on 16x16, 32x32 and 64x64
grids, each element, PFEM with BTM-ISO2, one core, all runs side by side in one
invocation. Writes doc/benchmarks/pfem_step_cost.md and .png.

With --whole-path, P1P1 32x32 is also run over the whole load path (1000
steps). With --compare OTHER_BINARY (e.g. a build of the previous main), P1P1
32x32 runs alternately with both binaries, so that the comparison sees the
same machine state (this machine's speed changes by up to 50 % within
minutes).

Usage: pfem_step_cost.py [--binary build/bin/asperity_shearing] [--steps 20]
                         [--whole-path] [--compare OTHER_BINARY]
Build in Release first (contrib/build.sh)."""
import argparse
import json
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SECTIONS = ["remeshing", "transfer", "assembly", "solve"]


def run(binary, grid, element, steps, folder):
    """One run of the first @p steps steps; steps = 0: the whole load path."""
    scene = os.path.join(ROOT, "parameter_files/asperity_shearing/moderately_constrained_block.prm")
    args = [binary, scene, "--output", folder,
            "--set", f"geometry/columns={grid}", "--set", f"geometry/rows={grid}",
            "--set", f"point adaptivity/l_seed={50 / grid}",
            "--set", f"discretisation/element={element}",
            "--set", "transfer/method=BTM-ISO2",
            "--set", "output/vtu every=0", "--set", "output/print timing=false"]
    if steps > 0:
        args += ["--set", f"time/stop after steps={steps}"]
    env = dict(os.environ, DEAL_II_NUM_THREADS="1", OMP_NUM_THREADS="1")
    subprocess.run(["taskset", "-c", "0"] + args, check=True, env=env,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def per_step(summary):
    """Milliseconds per step of each section and of the time loop."""
    n = summary["steps_this_run"]
    wall = summary["wall_time_seconds"]
    row = {k: 1000.0 * wall[k] / n for k in SECTIONS}
    row["total"] = 1000.0 * wall["time_loop"] / n
    row["newton"] = summary["newton_iterations"] / n
    row["steps"] = n
    return row


def fastest(binaries, grid, element, steps, repeat, tmp):
    """Per binary the fastest of @p repeat runs; the binaries take turns."""
    best = [None] * len(binaries)
    for r in range(repeat):
        for b, binary in enumerate(binaries):
            s = run(binary, grid, element, steps, os.path.join(tmp, f"{element}-{grid}-{steps}-{b}-{r}"))
            if best[b] is None or s["wall_time_seconds"]["time_loop"] < best[b]["wall_time_seconds"]["time_loop"]:
                best[b] = s
    return [per_step(s) for s in best]


def table_row(label, r):
    share = 100.0 * (r["remeshing"] + r["transfer"]) / r["total"]
    return (f"| {label} | {r['newton']:.2f} | {r['remeshing']:.2f} | {r['transfer']:.2f} | "
            f"{r['assembly']:.2f} | {r['solve']:.2f} | {r['total']:.2f} | {share:.0f} % |\n")


COLUMNS = ["Newton", "remeshing", "transfer", "assembly", "solve", "total", "(remesh+transfer)/total"]


def table_head(labels):
    """Header of a table whose rows start with @p labels."""
    names = labels + COLUMNS
    return "| " + " | ".join(names) + " |\n" + "|---" * len(names) + "|\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/asperity_shearing"))
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--repeat", type=int, default=3,
                        help="runs per case; the fastest counts (the machine is shared and noisy)")
    parser.add_argument("--whole-path", action="store_true",
                        help="also run P1P1 32x32 over the whole load path")
    parser.add_argument("--compare", metavar="OTHER_BINARY",
                        help="also run P1P1 32x32 alternately with this binary")
    options = parser.parse_args()

    rows = []
    whole = compared = None
    with tempfile.TemporaryDirectory() as tmp:
        for grid in (16, 32, 64):
            for element in ("TRI3", "TRI6", "P1P1"):
                r = fastest([options.binary], grid, element, options.steps, options.repeat, tmp)[0]
                rows.append(dict(grid=grid, element=element, **r))
                print(f"{element} {grid}x{grid}: {r['total']:.1f} ms/step", flush=True)
        if options.whole_path:
            whole = fastest([options.binary], 32, "P1P1", 0, 1, tmp)[0]
            print(f"P1P1 32x32 whole path: {whole['total']:.1f} ms/step", flush=True)
        if options.compare:
            binaries = [options.binary, options.compare]
            compared = [fastest(binaries, 32, "P1P1", options.steps, options.repeat, tmp)]
            if options.whole_path:
                compared.append(fastest(binaries, 32, "P1P1", 0, 1, tmp))
            print("compared", [c[0]["total"] / c[1]["total"] for c in compared], flush=True)

    out_md = os.path.join(ROOT, "doc/benchmarks/pfem_step_cost.md")
    with open(out_md, "w") as f:
        f.write("# Cost of one PFEM step (measured by contrib/benchmarks/pfem_step_cost.py)\n\n")
        f.write(f"Moderately constrained block, PFEM, BTM-ISO2, first {options.steps} steps "
                f"(dt = 0.01 ms), Release, one core (taskset), all runs in one invocation, the fastest of {options.repeat} runs per case. "
                "Milliseconds per step; Newton = iterations per step. 'total' is the whole "
                "time loop (includes the history update, the point motion and bookkeeping).\n\n")
        f.write(table_head(["grid", "element"]))
        for r in rows:
            f.write(table_row(f"{r['grid']}x{r['grid']} | {r['element']}", r))
        if whole:
            f.write(f"\nP1P1 32x32 over the whole load path ({whole['steps']} steps to 30 MPa, one run, "
                    "right after the table):\n\n" + table_head([""]))
            f.write(table_row("whole path", whole))
        if compared:
            f.write(f"\nP1P1 32x32, this binary and `{options.compare}` taking turns "
                    "(the same machine state for both):\n\n" + table_head(["run", "binary"]))
            labels = [f"first {options.steps} steps", "whole path"]
            for label, pair in zip(labels, compared):
                f.write(table_row(f"{label} | this", pair[0]))
                f.write(table_row(f"{label} | other", pair[1]))
    print("wrote", out_md)

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), sharey=False)
    for ax, element in zip(axes, ("TRI3", "TRI6", "P1P1")):
        data = [r for r in rows if r["element"] == element]
        labels = [f"{r['grid']}x{r['grid']}" for r in data]
        bottom = [0.0] * len(data)
        for section in SECTIONS:
            values = [r[section] for r in data]
            ax.bar(labels, values, bottom=bottom, label=section)
            bottom = [b + v for b, v in zip(bottom, values)]
        ax.plot(labels, [r["total"] for r in data], "k_", markersize=30, label="total")
        ax.set_title(element)
        ax.set_ylabel("ms per PFEM step")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    out_png = os.path.join(ROOT, "doc/benchmarks/pfem_step_cost.png")
    fig.savefig(out_png, dpi=110)
    print("wrote", out_png)


if __name__ == "__main__":
    main()
