#!/usr/bin/python3
"""Stability map of the asperity scene (thesis 4.5.2): the contact
stabilisation alpha_stab of (4.41) from 1e-3 to 1, for each element that can
run contact (TRI3, P1P1) and two state transfers (CPM, BTM-ISO2), on a
shortened scene (seeds of 1 mm, 600 ms = 2.4 mm of top displacement: contact
closure and the plastic plateau). Per run: whether it reached its end, the
largest penetration of an active contact element over all outputs (relative
to the seed size), Newton iterations per step, rollbacks, and the peak
horizontal reaction. Writes doc/benchmarks/asperity_stability_map.md and .png.

Usage: asperity_stability_map.py [--binary build/bin/asperity_shearing] [--jobs 2]
Build in Release first (contrib/build.sh)."""
import argparse
import csv
import glob
import json
import os
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/asperity_shearing/asperity_shearing.prm")
ALPHAS = [1e-3, 1e-2, 1e-1, 1.0]
COLUMNS = [("TRI3", "CPM"), ("TRI3", "BTM-ISO2"), ("P1P1", "CPM"), ("P1P1", "BTM-ISO2")]
SEED = 1.0


def run(binary, alpha, element, transfer, folder):
    args = [binary, SCENE, "--output", folder,
            "--set", f"asperity pair/seed size={SEED}",
            "--set", "asperity pair/top displacement=2.4", "--set", "time/end time=600",
            "--set", f"contact/alpha stab={alpha}",
            "--set", f"discretisation/element={element}", "--set", f"transfer/method={transfer}",
            "--set", "output/vtu every=0", "--set", "output/print timing=false"]
    env = dict(os.environ, DEAL_II_NUM_THREADS="1", OMP_NUM_THREADS="1")
    subprocess.run(args, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    penetration = 0.0
    for name in glob.glob(os.path.join(folder, "contact-elements-*.csv")):
        with open(name) as f:
            for row in csv.DictReader(f):
                if int(row["status"]) > 0:
                    penetration = max(penetration, -float(row["normal_gap"]))
    with open(os.path.join(folder, "history.csv")) as f:
        peak = max(float(r["reaction_force_x"]) for r in csv.DictReader(f))
    return {"completed": summary["completed"], "end": summary["final_time"],
            "penetration": penetration / SEED,
            "newton": summary["newton_iterations"] / max(summary["steps"], 1),
            "rollbacks": summary["rollbacks"], "peak": peak}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/asperity_shearing"))
    parser.add_argument("--jobs", type=int, default=2)
    options = parser.parse_args()
    tmp = tempfile.mkdtemp()
    cases = [(a, e, t) for a in ALPHAS for (e, t) in COLUMNS]
    with ThreadPoolExecutor(options.jobs) as pool:
        results = list(pool.map(
            lambda c: run(options.binary, *c, os.path.join(tmp, f"{c[0]}-{c[1]}-{c[2]}")), cases))
    table = {c: r for c, r in zip(cases, results)}

    fig, ax = plt.subplots(figsize=(8, 4.5))
    grid = np.array([[max(table[(a, e, t)]["penetration"], 1e-8) for (e, t) in COLUMNS] for a in ALPHAS])
    image = ax.imshow(np.log10(grid), cmap="viridis", aspect="auto")
    fig.colorbar(image, label="log10(largest penetration / seed)")
    for i, a in enumerate(ALPHAS):
        for j, (e, t) in enumerate(COLUMNS):
            r = table[(a, e, t)]
            text = (f"{r['newton']:.1f} it/step\n{r['rollbacks']} rollbacks" if r["completed"]
                    else f"FAILED at {r['end']:g} ms")
            ax.text(j, i, text, ha="center", va="center", fontsize=7,
                    color="white" if r["completed"] else "red")
    ax.set_xticks(range(len(COLUMNS)), [f"{e}\n{t}" for e, t in COLUMNS])
    ax.set_yticks(range(len(ALPHAS)), [f"{a:g}" for a in ALPHAS])
    ax.set_ylabel("alpha_stab")
    ax.set_title("Asperity scene, 1 mm seeds, 600 ms: penetration, Newton, rollbacks")
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "doc/benchmarks/asperity_stability_map.png"), dpi=120)

    with open(os.path.join(ROOT, "doc/benchmarks/asperity_stability_map.md"), "w") as out:
        out.write("# Stability map of the asperity scene\n\n"
                  "`contrib/benchmarks/asperity_stability_map.py`: `asperity_shearing.prm` with seeds "
                  "of 1 mm, 600 ms (2.4 mm of top displacement: contact closure and the plastic "
                  "plateau), mu = 0. Penetration: the largest -g_N of an active contact element "
                  "over all outputs, over the seed size.\n\n"
                  "| alpha_stab | element | transfer | reached 600 ms | penetration / seed | "
                  "Newton per step | rollbacks | peak F_x (N/mm) |\n|---|---|---|---|---|---|---|---|\n")
        for (a, e, t), r in table.items():
            out.write(f"| {a:g} | {e} | {t} | {'yes' if r['completed'] else 'no, ' + format(r['end'], 'g') + ' ms'} | "
                      f"{r['penetration']:.2e} | {r['newton']:.2f} | {r['rollbacks']} | {r['peak']:.0f} |\n")
        out.write("\n![stability map](asperity_stability_map.png)\n")
    print("wrote doc/benchmarks/asperity_stability_map.md")


if __name__ == "__main__":
    main()
