#!/usr/bin/python3
"""Stability map of the asperity scene (thesis 4.5.2): the contact
stabilisation alpha_stab of (4.41) from 1e-5 to 100 (far enough to look for
where the method fails), for TRI3, P1P1 and TRI6 with the closest-point
transfer CPM and P1P1 with BTM-ISO2 too, on a shortened scene (seeds of 1 mm,
600 ms = 2.4 mm of top displacement: contact closure and the plastic
plateau). Per run: whether it reached its end, the
largest penetration of an active contact element over all outputs (relative
to the seed size), Newton iterations per step, rollbacks, and the peak
horizontal reaction. Writes doc/benchmarks/asperity_stability_map.md and .png.

Usage: asperity_stability_map.py [--binary build/bin/asperity_shearing] [--jobs 2]
                                 [--folder DIR]
Build in Release first (contrib/build.sh)."""
import argparse
import csv
import glob
import json
import os
import tempfile
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from asperity_shearing_runs import ROOT, run_scene

ALPHAS = [1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0, 100.0]
COLUMNS = [("TRI3", "CPM"), ("P1P1", "CPM"), ("P1P1", "BTM-ISO2"), ("TRI6", "CPM")]
SEED = 1.0


def run(binary, alpha, element, transfer, folder, time_limit):
    # A run of an earlier invocation with the same --folder is taken as it is;
    # one whose dt collapsed is stopped at the time limit and counts as failed.
    summary_file = os.path.join(folder, "summary.json")
    if os.path.exists(summary_file):
        with open(summary_file) as f:
            summary = json.load(f)
    else:
        summary = run_scene(binary, folder,
                            [f"asperity pair/seed size={SEED}",
                             "asperity pair/top displacement=2.4", "time/end time=600",
                             f"contact/alpha stab={alpha}",
                             f"discretisation/element={element}", f"transfer/method={transfer}"],
                            time_limit=time_limit)
    penetration = 0.0
    for name in glob.glob(os.path.join(folder, "contact-elements-*.csv")):
        with open(name) as f:
            for row in csv.DictReader(f):
                if int(row["status"]) > 0:
                    penetration = max(penetration, -float(row["normal_gap"]))
    with open(os.path.join(folder, "history.csv")) as f:
        peak = max((float(r["reaction_force_x"]) for r in csv.DictReader(f)), default=0.0)
    return {"completed": summary["completed"], "end": summary["final_time"],
            "stopped": summary["stop_reason"] == "SIGTERM",
            "penetration": penetration / SEED,
            "newton": summary["newton_iterations"] / max(summary["steps"], 1),
            "rollbacks": summary["rollbacks"], "peak": peak}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/asperity_shearing"))
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--time-limit", type=float, default=300.0,
                        help="wall time (s) after which a run is stopped and counts as failed")
    parser.add_argument("--folder", help="where the runs go (default: a new temporary folder); "
                        "runs already there are not repeated, so an interrupted map can be finished")
    options = parser.parse_args()
    tmp = options.folder or tempfile.mkdtemp()
    cases = [(a, e, t) for a in ALPHAS for (e, t) in COLUMNS]
    with ThreadPoolExecutor(options.jobs) as pool:
        results = list(pool.map(
            lambda c: run(options.binary, *c, os.path.join(tmp, f"{c[0]}-{c[1]}-{c[2]}"),
                          options.time_limit), cases))
    table = {c: r for c, r in zip(cases, results)}

    fig, ax = plt.subplots(figsize=(8, 8))
    grid = np.array([[max(table[(a, e, t)]["penetration"], 1e-8) for (e, t) in COLUMNS] for a in ALPHAS])
    image = ax.imshow(np.log10(grid), cmap="viridis", aspect="auto")
    fig.colorbar(image, label="log10(largest penetration / seed)")
    for i, a in enumerate(ALPHAS):
        for j, (e, t) in enumerate(COLUMNS):
            r = table[(a, e, t)]
            text = (f"{r['newton']:.1f} it/step\n{r['rollbacks']} rollbacks" if r["completed"]
                    else f"{'STOPPED' if r['stopped'] else 'FAILED'} at {r['end']:.0f} ms")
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
                  "over all outputs, over the seed size. A run still going after "
                  f"{options.time_limit:g} s of wall time (one core) is stopped and counts as failed: its "
                  "dt has collapsed.\n\n"
                  "| alpha_stab | element | transfer | reached 600 ms | penetration / seed | "
                  "Newton per step | rollbacks | peak F_x (N/mm) |\n|---|---|---|---|---|---|---|---|\n")
        for (a, e, t), r in table.items():
            reached = ("yes" if r["completed"] else f"no, {r['end']:.0f} ms"
                       + (" (stopped by the time limit)" if r["stopped"] else ""))
            out.write(f"| {a:g} | {e} | {t} | {reached} | "
                      f"{r['penetration']:.2e} | {r['newton']:.2f} | {r['rollbacks']} | {r['peak']:.0f} |\n")
        out.write("\n![stability map](asperity_stability_map.png)\n")
    print("wrote doc/benchmarks/asperity_stability_map.md")


if __name__ == "__main__":
    main()
