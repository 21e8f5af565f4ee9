#!/usr/bin/env python3
"""Speed against accuracy of a ded_deposition study: reads the table that
contrib/benchmarks/ded_deposition_studies.py wrote (doc/benchmarks/
ded_deposition_<name>.md) and charts, for every variant, the wall time
against the change of the bead half width and height relative to the last
variant of the table (the finest mesh of the mesh study). Writes
doc/benchmarks/ded_deposition_<name>_cost.png.

Usage: /usr/bin/python3 contrib/plotting/plot_study_cost.py NAME   (e.g. mesh_p1p1_100ms)
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_rows(path):
    rows = []
    with open(path) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) < 9 or cells[0] in ("variant", "") or cells[0].startswith("---"):
                continue
            try:
                rows.append((cells[0], float(cells[2]), float(cells[6]), float(cells[7])))
            except ValueError:
                continue
    return rows


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    folder = os.path.join(os.path.dirname(os.path.dirname(here)), "doc", "benchmarks")
    name = sys.argv[1]
    rows = read_rows(os.path.join(folder, f"ded_deposition_{name}.md"))
    label_ref, _, width_ref, height_ref = rows[-1]
    fig, ax = plt.subplots(figsize=(6.5, 4))
    walls = [r[1] for r in rows]
    ax.plot(walls, [100 * abs(r[2] / width_ref - 1) for r in rows], "o-", label="bead half width")
    ax.plot(walls, [100 * abs(r[3] / height_ref - 1) for r in rows], "s-", label="bead height")
    for label, wall, _, _ in rows:
        ax.annotate(label, (wall, 0), textcoords="offset points", xytext=(0, 8), fontsize=7,
                    rotation=90, ha="center")
    ax.set_xscale("log")
    ax.set_xlabel("wall time (s, 2 cores)")
    ax.set_ylabel(f"change against {label_ref} (%)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"ded_deposition {name}: cost against bead shape", fontsize=10)
    fig.tight_layout()
    png = os.path.join(folder, f"ded_deposition_{name}_cost.png")
    fig.savefig(png, dpi=120)
    print("wrote", png)


if __name__ == "__main__":
    main()
