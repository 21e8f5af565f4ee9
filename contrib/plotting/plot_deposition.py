#!/usr/bin/python3
"""Plots of a ded_deposition run: the last VTU file's mesh coloured by the melt
fraction and by the temperature (deposition.png), the history of the smallest
and largest temperature, the largest melt fraction, the fastest point and the
bead's extent (history.png), and the bead outlines of up to eight output times
(outlines.png, figure 5.8).

Usage: plot_deposition.py OUTPUT_FOLDER [xmin xmax ymin ymax]"""
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_mesh import read_vtu  # noqa: E402


def last_vtu(folder):
    with open(os.path.join(folder, "solution.pvd")) as pvd:
        records = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd.read())
    time, name = records[-1]
    return float(time), os.path.join(folder, name)


def plot_fields(folder, window):
    time, vtu = last_vtu(folder)
    arrays = read_vtu(vtu)
    points = arrays["points"].reshape(-1, 3)[:, :2]
    cells, start = [], 0
    for end in arrays["offsets"]:
        cells.append(arrays["connectivity"][start:end][:3])
        start = end
    cells = np.array(cells)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.5))
    for ax, field, cmap in zip(axes, ("melt_fraction", "temperature"), ("coolwarm", "inferno")):
        values = arrays[field][cells].mean(axis=1)
        mesh = PolyCollection(points[cells], array=values, cmap=cmap, edgecolors="k", linewidths=0.1)
        # Fixed scales where the field is (nearly) uniform, as in the cooled bead: the melt fraction
        # over [0, 1], the temperature over at least 10 K.
        if field == "melt_fraction":
            mesh.set_clim(0.0, 1.0)
        else:
            mesh.set_clim(values.min(), max(values.max(), values.min() + 10.0))
        ax.add_collection(mesh)
        ax.autoscale()
        if window:
            ax.set_xlim(window[0], window[1])
            ax.set_ylim(window[2], window[3])
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        fig.colorbar(mesh, ax=ax, label=field.replace("_", " ") + (" (C)" if field == "temperature" else ""))
    fig.suptitle(f"{os.path.basename(vtu)}: t = {time:.5g} ms")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "deposition.png"), dpi=100)


def plot_outlines(folder):
    with open(os.path.join(folder, "solution.pvd")) as pvd:
        records = re.findall(r'timestep="([^"]+)"[^>]*file="solution-(\d+)\.vtu"', pvd.read())
    records = [r for r in records if os.path.exists(os.path.join(folder, f"outline-{r[1]}.csv"))]
    if not records:
        return
    chosen = records[:: max(1, len(records) // 8)][-8:]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for k, (time, index) in enumerate(chosen):
        segments = {}
        with open(os.path.join(folder, f"outline-{index}.csv")) as file:
            for row in csv.DictReader(file):
                segments.setdefault(row["segment"], []).append((float(row["x"]), float(row["y"])))
        for s, segment in enumerate(segments.values()):
            xs, ys = zip(*segment)
            ax.plot(xs, ys, color=plt.cm.viridis(k / max(1, len(chosen) - 1)), lw=1,
                    label=f"t = {float(time):.4g} ms" if s == 0 else None)
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "outlines.png"), dpi=100)


def plot_history(folder):
    with open(os.path.join(folder, "history.csv")) as file:
        rows = list(csv.DictReader(file))
    if not rows:
        return
    t = np.array([float(r["time"]) for r in rows])
    column = lambda name: np.array([float(r[name]) for r in rows])
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    axes[0, 0].plot(t, column("max_temperature"), label="max")
    axes[0, 0].plot(t, column("min_temperature"), label="min")
    axes[0, 0].legend()
    axes[0, 0].set_ylabel("temperature (C)")
    axes[0, 1].semilogy(t, np.maximum(column("max_melt_fraction"), 1e-16))
    axes[0, 1].set_ylabel("max melt fraction")
    axes[1, 0].semilogy(t, np.maximum(column("max_speed"), 1e-16))
    axes[1, 0].set_ylabel("max speed (mm/ms)")
    axes[1, 1].plot(t, column("bead_half_width"), label="half width")
    axes[1, 1].plot(t, column("bead_height"), label="height")
    axes[1, 1].set_ylabel("bead extent (mm)")
    axes[1, 1].legend()
    for ax in axes[1]:
        ax.set_xlabel("t (ms)")
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "history.png"), dpi=100)


if __name__ == "__main__":
    if len(sys.argv) not in (2, 6):
        sys.exit(__doc__)
    window = [float(v) for v in sys.argv[2:6]] if len(sys.argv) == 6 else None
    plot_fields(sys.argv[1], window)
    plot_history(sys.argv[1])
    plot_outlines(sys.argv[1])
    print("wrote", os.path.join(sys.argv[1], "deposition.png"), "history.png and outlines.png")
