#!/usr/bin/python3
"""The whole asperity-shearing scene (thesis 4.5.2, asperity_shearing.prm):
wall time, steps, the share of each part of a step (contact meshing among
them) and the events, side by side in the same invocation: the scene as
shipped (material-separation breakpoints onset 0.3, failure 0.6), the same
at l_seed = 0.35 mm (about 4000 elements, the thesis' count), the same
stopped just after the self-contact (what the 5-minute target measures),
and the breakpoints of figure 4.20 (1.5, 3), with which the run does not
crack.
Writes doc/benchmarks/asperity_shearing.md and asperity_shearing_history.png
(the reaction against the displacement, figure 4.28, of the first two).

Usage: asperity_shearing_run.py [--binary build/bin/asperity_shearing]
Build in Release first (contrib/build.sh); one core per run."""
import argparse
import csv
import os
import shutil
import subprocess
import tempfile

from asperity_shearing_runs import ROOT, run_scene

FINE = ["asperity pair/seed size=0.35", "point adaptivity/l_seed=0.35"]
# (label, folder, the legend of history.png, settings)
VARIANTS = [("scene: onset 0.3, failure 0.6", "l_seed 0.5 mm", []),
            ("scene at l_seed = 0.35 mm", "l_seed 0.35 mm", FINE),
            # The measure: to complete separation and self-contact.
            # The same velocity (displacement / end time) and output times,
            # so that the run takes the same steps up to its end.
            ("l_seed = 0.35 mm to the self-contact (610 ms)", "l_seed 0.35 mm to 610 ms",
             FINE + ["time/end time=610", "asperity pair/top displacement=2.44"]),
            ("figure 4.20: onset 1.5, failure 3", "figure 4.20 breakpoints",
             ["remeshing/material separation/onset strain=1.5",
              "remeshing/material separation/failure strain=3"])]
SECTIONS = ["remeshing", "contact_mesh", "transfer", "assembly", "solve", "output"]
EVENTS = ["contact_closure", "crack_initiation", "separation", "self_contact"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/asperity_shearing"))
    binary = parser.parse_args().binary
    tmp = tempfile.mkdtemp()
    velocity = 4e-3
    rows, folders, elements = [], [], []
    for label, name, extra in VARIANTS:
        folder = os.path.join(tmp, name)
        summary = run_scene(binary, folder, extra, core=0)
        folders.append(folder)
        with open(os.path.join(folder, "history.csv")) as f:
            elements.append(next(csv.DictReader(f))["n_elements"])
        wall = summary["wall_time_seconds"]
        total = wall["time_loop"]
        shares = " | ".join(f"{100 * wall[s] / total:.1f} %" for s in SECTIONS)
        events = []
        for name in EVENTS:
            e = summary["events"][name]
            events.append("-" if e is None else f"{e['time']:g} ms (u = {velocity * e['time']:.2f} mm)")
        rows.append(f"| {label} | {elements[-1]} | {summary['final_time']:g} | {summary['stop_reason']} | "
                    f"{summary['steps']} | {summary['rollbacks']} | {total:.0f} s | {shares} | "
                    + " | ".join(events) + " |\n")
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "contrib/plotting/plot_history.py")]
                   + folders[:2], check=True, stdout=subprocess.DEVNULL)
    shutil.copy(os.path.join(folders[0], "history.png"),
                os.path.join(ROOT, "doc/benchmarks/asperity_shearing_history.png"))
    with open(os.path.join(ROOT, "doc/benchmarks/asperity_shearing.md"), "w") as out:
        out.write("# The asperity-shearing scene, whole run\n\n"
                  "`contrib/benchmarks/asperity_shearing_run.py`: `asperity_shearing.prm` (P1P1, "
                  "1250 ms at 4e-3 mm/ms), Release, one core per run, all rows in one invocation. "
                  "Shares are of the time loop; contact meshing is a part of remeshing.\n\n"
                  "| run | initial elements | end (ms) | stop | steps | rollbacks | wall | "
                  + " | ".join(SECTIONS) + " | " + " | ".join(e.replace("_", " ") for e in EVENTS)
                  + " |\n|" + "---|" * (7 + len(SECTIONS) + len(EVENTS)) + "\n")
        out.writelines(rows)
        out.write("\n![reaction of the first two rows](asperity_shearing_history.png)\n")
    print("wrote doc/benchmarks/asperity_shearing.md")


if __name__ == "__main__":
    main()
