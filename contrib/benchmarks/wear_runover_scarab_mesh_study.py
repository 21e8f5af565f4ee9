#!/usr/bin/python3
"""Accuracy against cost of the scarab drag (thesis 3.4.2): the first passover
of parameter_files/wear_runover/scarab_honeycomb_3d.prm at 0 and 30 deg for
several element sizes l_e, with the honeycomb's edges rounded to the given
radii ('tool/honeycomb/edge radius'; 0 is the sharp construction, whose h_0 is
sampled at l_e / 2 and so changes with the mesh), one case after the other
(Release, the assembly threaded on all cores). Reports m_bar = F_x / (A k_f)
and mu_bar = mu_x of the passover (averaged over the drag from 1 to 2 lambda),
the Newton iterations, cut-backs and the wall time, and writes
doc/benchmarks/wear_runover_scarab_mesh_study.{md,png}. The thesis' values are
withheld, so the chart shows how m_bar moves with l_e, not an error against a
reference.

On a single element size with several radii the chart draws m_bar against the
radius. Usage: wear_runover_scarab_mesh_study.py [--binary build/bin/wear_runover]
       [--element-sizes 0.025 0.02 0.015] [--edge-radii 0.01] [--report NAME]
--report names the files in doc/benchmarks (default wear_runover_scarab_mesh_study),
so that a study over the edge radius keeps the mesh study."""
import argparse
import os
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from wear_runover_runs import run_first_passover

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/wear_runover/scarab_honeycomb_3d.prm")
ANGLES = (0, 30)
# k_f = K_s eps_0^n / sqrt(3) of the scene's Swift law, and its t_ext.
K_F = 619 * 0.00939 ** 0.296 / 3 ** 0.5
T_EXT = 1250.0


def edges(radius):
    return f"edge radius {1000 * radius:g} um" if radius > 0 else "sharp edges, h_0 sampled at l_e / 2"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    parser.add_argument("--element-sizes", type=float, nargs="+", default=[0.025, 0.02, 0.015])
    parser.add_argument("--edge-radii", type=float, nargs="+", default=[0.01])
    parser.add_argument("--report", default="wear_runover_scarab_mesh_study")
    options = parser.parse_args()

    cases = [(angle, radius, h) for angle in ANGLES for radius in options.edge_radii for h in options.element_sizes]
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for angle, radius, h in cases:
            result = run_first_passover(options.binary, SCENE, os.path.join(tmp, f"{angle}-{radius}-{h}"),
                                        [f"tool/sliding angle={angle}", f"tool/honeycomb/edge radius={radius}",
                                         f"sheet/element size={h}", "output/print timing=false"])
            results[(angle, radius, h)] = result
            p = result["passover"]
            print(f"{angle} deg, {edges(radius)}, l_e = {1000 * h:g} um: "
                  + (f"m_bar = {float(p['m']):.4f}, {result['summary']['wall_time']:.1f} s, "
                     f"{p['newton']} Newton, {p['cutbacks']} cut-backs" if p else "failed: " + result["error"]),
                  flush=True)

    out = os.path.join(ROOT, "doc", "benchmarks")
    os.makedirs(out, exist_ok=True)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
    # On one mesh the left panel draws m_bar against the edge radius instead.
    against_radius = len(options.element_sizes) == 1 and len(options.edge_radii) > 1
    for angle, marker in zip(ANGLES, ("o", "s")):
        if against_radius:
            h = options.element_sizes[0]
            done = [(radius, results[(angle, radius, h)]) for radius in options.edge_radii
                    if results[(angle, radius, h)]["passover"]]
            axes[0].plot([1000 * radius for radius, _ in done], [float(r["passover"]["m"]) for _, r in done],
                         marker=marker, label=f"{angle} deg, l_e = {1000 * h:g} um")
        for radius, line in zip(options.edge_radii, ("-", "--", ":", "-.")):
            done = [(h, results[(angle, radius, h)]) for h in options.element_sizes
                    if results[(angle, radius, h)]["passover"]]
            label = f"{angle} deg, {edges(radius)}"
            if not against_radius:
                axes[0].plot([1000 * h for h, _ in done], [float(r["passover"]["m"]) for _, r in done],
                             marker=marker, linestyle=line, label=label)
            axes[1].plot([r["summary"]["wall_time"] for _, r in done], [float(r["passover"]["m"]) for _, r in done],
                         marker=marker, linestyle=line, label=label)
            for h, r in done:
                axes[1].annotate(f"{1000 * h:g} um", (r["summary"]["wall_time"], float(r["passover"]["m"])),
                                 textcoords="offset points", xytext=(4, 4), fontsize=8)
            failed = [h for h in options.element_sizes if not results[(angle, radius, h)]["passover"]]
            for h in failed if not against_radius else ():
                axes[0].axvline(1000 * h, color="grey", alpha=0.3)
                axes[0].annotate(f"{angle} deg fails", (1000 * h, 0.02), xycoords=("data", "axes fraction"),
                                 rotation=90, fontsize=8)
    if against_radius:
        axes[0].set_xlabel("edge radius rho of the honeycomb [um]")
    else:
        axes[0].set_xlabel("element size l_e at the contact [um]")
        axes[0].invert_xaxis()
    axes[1].set_xscale("log")
    axes[1].set_xlabel("wall time of the passover [s] (Release, threaded assembly on 2 cores)")
    for ax in axes:
        ax.set_ylabel("m_bar of the first passover")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("scarab honeycomb, t_ext = 1250 MPa, DP600, combined friction")
    fig.tight_layout()
    fig.savefig(os.path.join(out, options.report + ".png"), dpi=120)

    with open(os.path.join(out, options.report + ".md"), "w") as f:
        f.write("# Scarab drag: m_bar against the element size and the cost\n\n")
        f.write("Written by `contrib/benchmarks/wear_runover_scarab_mesh_study.py`: the first passover of "
                "`parameter_files/wear_runover/scarab_honeycomb_3d.prm` (Release, the assembly threaded on the 2 "
                "cores of the machine), one case after the other in one run. m_bar = F_x / (A k_f) with k_f = "
                f"{K_F:.2f} MPa; mu_bar = mu_x = m_bar k_f / t_ext.\n\n")
        f.write("| sliding angle | edges | l_e [um] | cells | m_bar | mu_bar | increments | Newton | cut-backs "
                "| wall time [s] |\n|---|---|---|---|---|---|---|---|---|---|\n")
        for angle, radius, h in cases:
            r = results[(angle, radius, h)]
            p = r["passover"]
            head = f"| {angle} deg | {edges(radius)} | {1000 * h:g} | {r['summary']['cells']} |"
            if p:
                f.write(f"{head} {float(p['m']):.4f} | {float(p['mu_x']):.4f} | {p['increments']} | {p['newton']} | "
                        f"{p['cutbacks']} | {r['summary']['wall_time']:.1f} |\n")
            else:
                f.write(f"{head} failed: {r['error']} | | | | | |\n")
        f.write(f"\n![m_bar against l_e and cost]({options.report}.png)\n")


if __name__ == "__main__":
    main()
