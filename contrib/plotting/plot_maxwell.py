#!/usr/bin/env python3
"""Chart the start-up of simple shear of the melt (tests/materials/maxwell_melt)
against the upper-convected Maxwell model: shear stress and first normal
stress difference over time for each Weissenberg number Wi. Reads the test's
output table and writes doc/benchmarks/maxwell_weissenberg.png.

Usage: /usr/bin/python3 contrib/plotting/plot_maxwell.py [TEST_OUTPUT [PNG]]
"""
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_table(path):
    """{Wi: [(t, sigma, sigma_ucm, n1, n1_ucm), ...]} from the table rows."""
    rows = defaultdict(list)
    with open(path) as f:
        for line in f:
            parts = [p.split() for p in line.split("|")]
            if len(parts) != 3 or len(parts[0]) != 2:
                continue
            try:
                wi, t = map(float, parts[0])
                s, s_ucm = map(float, parts[1])
                n1, n1_ucm = map(float, parts[2])
            except ValueError:
                continue
            rows[wi].append((t, s, s_ucm, n1, n1_ucm))
    return rows


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    table = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        root, "tests", "materials", "maxwell_melt.output")
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
        root, "doc", "benchmarks", "maxwell_weissenberg.png")
    rows = read_table(table)
    fig, (ax_s, ax_n) = plt.subplots(1, 2, figsize=(10, 4))
    for wi, data in sorted(rows.items()):
        t = [r[0] for r in data]
        line, = ax_s.plot(t, [r[1] for r in data], "o-", ms=3,
                          label=f"Wi = {wi:g}")
        ax_n.plot(t, [r[3] for r in data], "o-", ms=3, color=line.get_color())
    for ax, column, label in ((ax_s, 2, r"$\sigma_{xy} / (\eta \dot\gamma)$"),
                              (ax_n, 4, r"$N_1 / (\eta \dot\gamma\, Wi)$")):
        data = next(iter(rows.values()))
        ax.plot([r[0] for r in data], [r[column] for r in data], "k--",
                label="upper-convected Maxwell (every Wi)")
        ax.set_xlabel(r"$t / \lambda$")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    ax_s.legend(fontsize=8)
    fig.suptitle("start-up of simple shear: the finite-strain melt against UCM")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote", png)


if __name__ == "__main__":
    main()
