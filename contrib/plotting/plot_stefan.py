#!/usr/bin/env python3
"""Chart the Stefan-problem test (tests/thermal/stefan_problem): the error of
the melting front at 100 s against the melt range Delta theta of the tanh melt
fraction (5.10), for both time discretisations of the melt rate. Reads the
table the test writes (melt_range_table.txt in its run folder under build/)
and writes doc/benchmarks/stefan_melt_range.png.

Usage: /usr/bin/python3 contrib/plotting/plot_stefan.py [TABLE [PNG]]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_table(path):
    ranges, quotient, tangent = [], [], []
    with open(path) as f:
        for line in f:
            parts = [p.split() for p in line.split("|")]
            if len(parts) == 3 and len(parts[1]) == 2:
                try:
                    ranges.append(float(parts[0][0]))
                    quotient.append(abs(float(parts[1][1])))
                    tangent.append(abs(float(parts[2][1])))
                except ValueError:
                    continue
    return ranges, quotient, tangent


def main(source, target):
    ranges, quotient, tangent = read_table(source)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.loglog(ranges, quotient, "o-", label="melt rate as difference quotient (default)")
    ax.loglog(ranges, tangent, "s--", label="melt rate as tangent (Algorithm 3)")
    ax.axhline(3.0, color="grey", lw=0.8, ls=":")
    ax.text(ranges[0], 3.2, "3 %", color="grey")
    ax.set_xlabel("melt range Delta theta (K)")
    ax.set_ylabel("|front error| at 100 s (%)")
    ax.set_title("Two-phase Stefan problem, 0.25 mm TRI3, dt = 0.2 s")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(target, dpi=120)
    print("wrote", target)


if __name__ == "__main__":
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    source = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        root, "build/tests/thermal/stefan_problem.release/melt_range_table.txt")
    target = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "doc/benchmarks/stefan_melt_range.png")
    main(source, target)
