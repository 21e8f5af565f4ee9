#!/usr/bin/python3
"""Mesh convergence of the highly constrained rubber block (thesis 4.1.3.1).

Grids 4x8, 8x16, 16x32, 32x64 (rows x columns, l_char = edge length * 0.8),
P1P1 (alpha_s = K/10) and TRI6; FEM, and PFEM with CPM and BTM-ISO2, each with
the scene's alpha = 1.1 and with the alpha test switched off inside the body
(alpha = 1000: no triangle enclosed by the previous boundary is ever removed).
For each run: whether it reaches u_pre = 0.2 mm (else where it stopped), the
reaction force at u_pre = 0.05, 0.1 and 0.2 mm, and the wall time of the time loop.
The mesh-converged force is extrapolated (Richardson, observed order) from
the three finest grids of each series that completes on all of them.
The transfer error (PFEM against FEM on the same grid, where both run) is
tabulated for CPM and BTM-ISO2. The independent reference is the mixed
Q2-P1disc quadrilateral element of tests/solid/mixed_quadrilateral_block.h
(plain deal.II): its forces on the same grids are listed in MIXED below, as
that class computes them (the test highly_constrained_block_reference prints
the 16 x 32 values).

Writes doc/benchmarks/highly_constrained_block_convergence.md and .png.

Usage: highly_constrained_block_convergence.py [--binary build/bin/asperity_shearing] [--jobs 2]
       [--grids 4,8,16,32]"""
import argparse
import concurrent.futures
import math
import os
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from rubber_block_studies import ROOT, run

SCENE = "highly_constrained_block"
FULL = 0.2  # mm
# Q2-P1disc (mixed_quadrilateral_block.h) on rows x 2 rows quadrilaterals: the
# force at u_pre = 0.05, 0.1, 0.2 mm (None: it inverts an element at the
# indenter corner first; on 32 rows at 0.1206 mm).
MIXED = {4: (1.8307658, 4.122938, 6.6559287), 8: (1.8109181, 3.6992906, 7.1905109),
         16: (1.8005144, 3.53114, 6.7492015), 32: (1.7545113, 3.5413604, None)}


def force_at(rows, u):
    """The reaction force (positive: pushing) at u_pre = u, or None if the run stopped before."""
    for row in rows:
        if abs(-float(row["monitor_uy"]) - u) < 1e-9:
            return -float(row["reaction_force_y"])
    return None


def richardson(h, f):
    """Extrapolated value and observed order from three values on grids halving h."""
    d1, d2 = f[0] - f[1], f[1] - f[2]
    if d1 * d2 <= 0 or abs(d2) >= abs(d1):
        return None, None
    order = math.log(d1 / d2) / math.log(h[0] / h[1])
    return f[2] - d2 / ((h[1] / h[2]) ** order - 1), order


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/asperity_shearing"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--grids", default="4,8,16,32")
    options = parser.parse_args()
    grids = [int(g) for g in options.grids.split(",")]

    series = []
    for element in ("P1P1", "TRI6"):
        series.append((f"{element} FEM", ["discretisation/method=FEM", f"discretisation/element={element}"]))
        for alpha, alpha_name in (("1.1", "alpha 1.1"), ("1000", "no alpha test")):
            for transfer in ("CPM", "BTM-ISO2"):
                series.append((f"{element} PFEM {transfer}, {alpha_name}",
                               ["discretisation/method=PFEM", f"discretisation/element={element}",
                                f"transfer/method={transfer}", f"remeshing/alpha={alpha}"]))

    cases = []
    for name, settings in series:
        for rows in grids:
            h = 1.0 / rows
            cases.append((name, rows, settings + [f"geometry/rows={rows}", f"geometry/columns={2 * rows}",
                                                  f"remeshing/l_char={0.8 * h}"]))

    results = {}
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ThreadPoolExecutor(options.jobs) as pool:
        futures = {}
        for k, (name, rows, settings) in enumerate(cases):
            futures[pool.submit(run, options.binary, SCENE, os.path.join(tmp, str(k)), settings)] = (name, rows)
        for future in concurrent.futures.as_completed(futures):
            name, rows = futures[future]
            summary, history = future.result()
            reached = -float(history[-1]["monitor_uy"]) if history else 0.0
            results[(name, rows)] = {
                "reached": reached,
                "f05": force_at(history, 0.05),
                "f10": force_at(history, 0.1),
                "f20": force_at(history, 0.2),
                "time": summary["wall_time_seconds"]["time_loop"],
                "rollbacks": summary["rollbacks"],
                "reason": summary.get("stop_reason", ""),
            }
            print(f"{name:40s} {rows:3d} rows: u reached {reached:.4f}, "
                  f"F(0.2) = {results[(name, rows)]['f20']}, {results[(name, rows)]['time']:.1f} s", flush=True)

    out = os.path.join(ROOT, "doc/benchmarks/highly_constrained_block_convergence")
    lines = ["# Highly constrained block: mesh convergence, transfer error, cost", "",
             "Generated by `contrib/benchmarks/highly_constrained_block_convergence.py` "
             f"({options.jobs} runs at a time on this 2-core machine; times are the time loop of one run). "
             "Grids rows x columns with edge length h = 1/rows mm, l_char = 0.8 h; P1P1 with alpha_s = K/10. "
             "'alpha 1.1' is the scene's alpha test; 'no alpha test' sets alpha = 1000, so that no triangle "
             "enclosed by the previous boundary is ever removed (see doc/benchmarks.md for why this matters "
             "here). F: vertical reaction force on the indenter in N/mm; '-' where the run stopped before.", "",
             "| series | grid | u_pre reached [mm] | F(0.05) | F(0.1) | F(0.2) | rollbacks | time [s] | stop reason |",
             "|---|---|---|---|---|---|---|---|---|"]
    for rows in grids:
        if rows in MIXED:
            values = " | ".join(f"{v:.4f}" if v is not None else "-" for v in MIXED[rows])
            lines.append(f"| Q2-P1disc FEM (reference) | {rows}x{2 * rows} | "
                         f"{0.2 if MIXED[rows][2] is not None else 0.1206} | {values} | | | |")
    for name, _ in series:
        for rows in grids:
            r = results[(name, rows)]
            f05, f10, f20 = (f"{r[k]:.4f}" if r[k] is not None else "-" for k in ("f05", "f10", "f20"))
            lines.append(f"| {name} | {rows}x{2 * rows} | {r['reached']:.4f} | {f05} | {f10} | {f20} | "
                         f"{r['rollbacks']} | {r['time']:.1f} | {r['reason']} |")

    lines += ["", "## Extrapolated mesh-converged force", "",
              "Richardson extrapolation F* = F_3 - (F_2 - F_3) / (2^p - 1) with the observed order "
              "p = log2((F_1 - F_2) / (F_2 - F_3)) from the three finest grids, for the series that reach "
              "the load on all three and converge monotonically.", "",
              "| series | load [mm] | F on the three finest grids | order p | F* |", "|---|---|---|---|---|"]
    finest = grids[-3:]
    h = [1.0 / g for g in finest]
    for name, _ in series if len(grids) >= 3 else []:
        for key, load in (("f05", 0.05), ("f10", 0.1), ("f20", 0.2)):
            values = [results[(name, g)][key] for g in finest]
            if None in values:
                continue
            value, order = richardson(h, values)
            listed = ", ".join(f"{v:.4f}" for v in values)
            if value is None:
                lines.append(f"| {name} | {load} | {listed} | not monotonic | - |")
            else:
                lines.append(f"| {name} | {load} | {listed} | {order:.2f} | {value:.4f} |")

    lines += ["", "## Transfer error: PFEM against FEM on the same grid", "",
              "|F_PFEM - F_FEM| / F_FEM at u_pre = 0.1 mm (and 0.2 mm where FEM gets there).", "",
              "| element | grid | CPM, 0.1 | BTM-ISO2, 0.1 | CPM, 0.2 | BTM-ISO2, 0.2 |", "|---|---|---|---|---|---|"]
    for element in ("P1P1", "TRI6"):
        for rows in grids:
            fem = results[(f"{element} FEM", rows)]
            cells = []
            for key in ("f10", "f20"):
                for transfer in ("CPM", "BTM-ISO2"):
                    pfem = results[(f"{element} PFEM {transfer}, alpha 1.1", rows)]
                    if fem[key] is None or pfem[key] is None:
                        cells.append("-")
                    else:
                        cells.append(f"{abs(pfem[key] - fem[key]) / fem[key] * 100:.2f} %")
            lines.append(f"| {element} | {rows}x{2 * rows} | " + " | ".join(cells) + " |")

    with open(out + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")

    fig, axes = plt.subplots(1, 3, figsize=(19, 6))
    reference = MIXED.get(grids[-1], (None, None, None))[1]
    for index, (key, title) in enumerate((("f10", "u_pre = 0.1 mm"), ("f20", "u_pre = 0.2 mm"))):
        ax = axes[index]
        rows_mixed = [g for g in grids if g in MIXED and MIXED[g][index + 1] is not None]
        ax.plot([1.0 / g for g in rows_mixed], [MIXED[g][index + 1] for g in rows_mixed], "k-",
                marker="D", linewidth=2, label="Q2-P1disc FEM (independent reference)")
        for name, _ in series:
            style = "--" if "FEM" in name and "PFEM" not in name else "-"
            marker = "o" if "P1P1" in name else "s"
            points = [(1.0 / g, results[(name, g)][key]) for g in grids if results[(name, g)][key] is not None]
            failed = [(g, results[(name, g)]["reached"]) for g in grids if results[(name, g)][key] is None]
            label = name + ("" if not failed else " (stops: " + ", ".join(f"{g} rows at {u:.3f}" for g, u in failed) + ")")
            if points:
                ax.plot(*zip(*points), style, marker=marker, label=label)
            else:
                ax.plot([], [], style, marker=marker, label=label)
        ax.set_xscale("log")
        ax.set_xlabel("edge length h [mm]")
        ax.set_ylabel("reaction force [N/mm]")
        ax.set_title(f"force at {title} (no point: the run stopped before)")
        ax.legend(fontsize=5.5)
    if reference:
        for name, _ in series:
            points = [(results[(name, g)]["time"], abs(results[(name, g)]["f10"] / reference - 1) * 100)
                      for g in grids if results[(name, g)]["f10"] is not None]
            style = "--" if "FEM" in name and "PFEM" not in name else "-"
            marker = "o" if "P1P1" in name else "s"
            if points:
                axes[2].plot(*zip(*points), style, marker=marker, label=name)
        axes[2].set_xscale("log")
        axes[2].set_yscale("log")
        axes[2].set_xlabel("wall time of the run to u_pre = 0.2 mm or its stop [s]")
        axes[2].set_ylabel(f"|F(0.1) / F_ref - 1| [%], F_ref = {reference:.4f} (Q2-P1disc, {grids[-1]} rows)")
        axes[2].set_title("speed against accuracy at u_pre = 0.1 mm")
        axes[2].legend(fontsize=5.5)
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=90)
    print("wrote", out + ".md", out + ".png")


if __name__ == "__main__":
    main()
