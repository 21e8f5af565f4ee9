#!/usr/bin/env python3
"""Plot a wear_runover output folder: wear_history.png (mu_x, mu_res, m of each
passover against the cycles before it, mu_x and m against the tool's total
worn volume before it (figure 3.17), and the largest wear depth against the
cycles after it) and wear_depth.png (the tool's wear depth
after the last passover, against x in 2d, as a map over x and z in 3d); on a
measured tool also measured_surface.png (the periodic cut-out made of the
measurement, drawn over 2 x 2 periods so that its seams show, and the weight
of the measurement in it: below 1 in the blending strips of the
detrend-and-blend rule).

Usage: /usr/bin/python3 contrib/plotting/plot_wear.py OUTPUT_DIR
"""
import csv
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def before_each_passover(history):
    """The cycles and the tool's total worn volume before each passover of
    @p history (read_csv of wear_history.csv). A passover measures the
    friction of the tool it ran on, before its wear was upscaled onto it
    ("cycles" counts them after); figure 3.17 draws the friction against the
    worn volume, the upscaled volumes of the passovers before."""
    cycles = [c - m for c, m in zip(history["cycles"], history["upscaling"])]
    worn = [0.0]
    for M, volume in zip(history["upscaling"][:-1], history["worn_volume_per_cycle"][:-1]):
        worn.append(worn[-1] + M * volume)
    return cycles, worn


def main(folder):
    history = read_csv(os.path.join(folder, "wear_history.csv"))
    before, worn = before_each_passover(history)
    fig, (a, c, b) = plt.subplots(1, 3, figsize=(15, 4))
    a.plot(before, history["mu_x"], "o-", label="mu_x")
    a.plot(before, history["mu_res"], "s--", label="mu_res")
    a.plot(before, history["m"], "^:", label="m")
    a.set_xlabel("cycles before the passover")
    a.set_ylabel("effective friction")
    a.legend()
    c.plot(worn, history["mu_x"], "o-", label="mu_x")
    c.plot(worn, history["m"], "^:", label="m")
    c.set_xlabel("worn volume of the tool before the passover\n(mm^3; in 2d mm^2 per mm of width)")
    c.set_ylabel("effective friction")
    c.legend()
    b.plot(history["cycles"], [1e3 * d for d in history["max_wear_depth"]], "o-")
    b.set_xlabel("cycles")
    b.set_ylabel("largest wear depth (um)")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "wear_history.png"), dpi=120)

    tools = sorted(glob.glob(os.path.join(folder, "tool-*.csv")))
    tool = read_csv(tools[-1])
    fig, ax = plt.subplots(figsize=(8, 3.5))
    if "z" in tool:
        im = ax.tricontourf(tool["x"], tool["z"], [1e3 * w for w in tool["wear_depth"]], 30)
        fig.colorbar(im, ax=ax, label="wear depth (um)")
        ax.set_ylabel("z (mm)")
    else:
        ax.plot(tool["x"], [1e3 * w for w in tool["wear_depth"]])
        ax.set_ylabel("wear depth (um)")
    ax.set_xlabel("x (mm)")
    ax.set_title(os.path.basename(tools[-1]))
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "wear_depth.png"), dpi=120)

    if os.path.exists(os.path.join(folder, "measured_surface.csv")):
        plot_measured_surface(folder)


def plot_measured_surface(folder):
    surface = read_csv(os.path.join(folder, "measured_surface.csv"))
    xs, zs = sorted(set(surface["x"])), sorted(set(surface["z"]))
    period_x = xs[-1] + (xs[1] - xs[0])
    period_z = zs[-1] + (zs[1] - zs[0])
    x, z, h = [], [], []
    for i in range(2):
        for k in range(2):
            x += [1e3 * (v + i * period_x) for v in surface["x"]]
            z += [1e3 * (v + k * period_z) for v in surface["z"]]
            h += [1e3 * v for v in surface["height"]]
    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 4.2))
    im = a.tricontourf(x, z, h, 30)
    fig.colorbar(im, ax=a, label="height (um)")
    for i in range(1, 2):
        a.axvline(1e3 * i * period_x, color="w", lw=0.8, ls=":")
        a.axhline(1e3 * i * period_z, color="w", lw=0.8, ls=":")
    a.set_title("periodic cut-out, 2 x 2 periods (seams dotted)")
    a.set_xlabel("x (um)")
    a.set_ylabel("z (um)")
    im = b.tricontourf([1e3 * v for v in surface["x"]], [1e3 * v for v in surface["z"]],
                       surface["measured_weight"], levels=[i / 10 for i in range(10)] + [1.0001])
    fig.colorbar(im, ax=b, label="weight of the node's own measurement")
    b.set_title("blending strips (weight < 1)")
    b.set_xlabel("x (um)")
    b.set_ylabel("z (um)")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "measured_surface.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv[1])
