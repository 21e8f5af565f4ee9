#!/usr/bin/python3
"""Plot history.csv of an asperity_shearing run into history.png.

Usage: plot_history.py OUTPUT_DIR [OUTPUT_DIR ...] (several runs are overlaid;
the PNG goes into the first folder)."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(folder):
    with open(os.path.join(folder, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else None


def parameter(folder, path, default):
    """A parameter (path of subsection names) of a run, from its parameters.json."""
    try:
        with open(os.path.join(folder, "parameters.json")) as f:
            entry = json.load(f)
        for name in path:
            entry = entry[name]
        return entry["value"]
    except (OSError, KeyError, ValueError):
        return default


def main(folders):
    cook = parameter(folders[0], ["scene", "type"], "") == "Cook's membrane"
    # The asperity scene: the horizontal reaction of the upper body against
    # the top displacement (figure 4.28).
    asperity = parameter(folders[0], ["scene", "type"], "") == "asperity pair"
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for folder in folders:
        data = read(folder)
        if data is None:
            continue
        label = os.path.basename(os.path.normpath(folder))
        axes[0].plot(data["load_factor"], [-f for f in data["reaction_force_y"]], label=label)
        if cook:
            total = float(parameter(folder, ["Cook's membrane", "total load"], "1"))
            axes[1].plot(data["monitor_uy"], [total * f for f in data["load_factor"]], label=label)
        elif asperity:
            top = float(parameter(folder, ["asperity pair", "top displacement"], "1"))
            axes[1].plot([top * f for f in data["load_factor"]], data["reaction_force_x"], label=label)
        else:
            axes[1].plot(data["time"], data["monitor_uy"], label=label)
        axes[2].plot(data["step"], data["newton_iterations"], ".", label=label)
    axes[0].set_xlabel("load factor")
    if cook:
        axes[0].set_ylabel("-F_y on the clamped edge [N/mm]")
        axes[1].set_xlabel("u_y of the tip (48, 60) [mm]")
        axes[1].set_ylabel("load on the right edge [N/mm]")
    elif asperity:
        axes[0].set_ylabel("-F_y on the top edge [N/mm]")
        axes[1].set_xlabel("displacement of the top edge u_pre [mm]")
        axes[1].set_ylabel("horizontal reaction F_x of the upper body [N/mm]")
    else:
        axes[0].set_ylabel("-F_y on the loaded edge [N/mm]")
        axes[1].set_xlabel("time")
        axes[1].set_ylabel("u_y of the top-left point [mm]")
    axes[2].set_xlabel("step")
    axes[2].set_ylabel("Newton iterations")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    out = os.path.join(folders[0], "history.png")
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
