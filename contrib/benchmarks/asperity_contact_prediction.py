#!/usr/bin/python3
"""The active-set prediction (4.47) on the whole asperity-shearing scene
(asperity_shearing.prm, P1P1, l_seed = 0.5 mm): contact/active set
prediction = gaps and tractions (the thesis, the default), gaps (without the
change of the tractions) and none (the effective gaps at the start of the
step), side by side in one invocation. Per run: the contact statuses the
Newton iterations had to correct (the misses of the first iteration's active
set), steps, rollbacks, Newton iterations, wall time and the events. Writes
doc/benchmarks/asperity_contact_prediction.md.

Usage: asperity_contact_prediction.py [--binary build/bin/asperity_shearing]
       [--core 1]
Build in Release first (contrib/build.sh); one core per run."""
import argparse
import os
import tempfile

from asperity_shearing_runs import ROOT, run_scene

PREDICTIONS = ["gaps and tractions", "gaps", "none"]
EVENTS = ["contact_closure", "crack_initiation", "separation", "self_contact"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/asperity_shearing"))
    parser.add_argument("--core", default=1, type=int)
    arguments = parser.parse_args()
    tmp = tempfile.mkdtemp()
    rows = []
    for prediction in PREDICTIONS:
        s = run_scene(arguments.binary, os.path.join(tmp, prediction.replace(" ", "_")),
                      ["contact/active set prediction=" + prediction], core=arguments.core)
        events = " | ".join("-" if s["events"][e] is None else f"{s['events'][e]['time']:g}"
                            for e in EVENTS)
        rows.append(f"| {prediction} | {s['contact']['statuses_corrected_by_newton']} | "
                    f"{s['steps']} | {s['rollbacks']} | {s['newton_iterations']} | "
                    f"{s['wall_time_seconds']['time_loop']:.0f} s | {s['stop_reason']} | {events} |\n")
    with open(os.path.join(ROOT, "doc/benchmarks/asperity_contact_prediction.md"), "w") as out:
        out.write("# Active-set prediction (4.47) on the asperity scene\n\n"
                  "`contrib/benchmarks/asperity_contact_prediction.py`: `asperity_shearing.prm` "
                  "(P1P1, l_seed = 0.5 mm, 1250 ms), Release, one core per run, all rows in one "
                  "invocation. Corrected: contact statuses whose converged value differs from "
                  "the first Newton iteration's, summed over the steps. Events in ms.\n\n"
                  "| active set prediction | corrected | steps | rollbacks | Newton iterations | "
                  "wall | stop | " + " | ".join(e.replace("_", " ") for e in EVENTS)
                  + " |\n|" + "---|" * (7 + len(EVENTS)) + "\n")
        out.writelines(rows)
    print("wrote doc/benchmarks/asperity_contact_prediction.md")


if __name__ == "__main__":
    main()
