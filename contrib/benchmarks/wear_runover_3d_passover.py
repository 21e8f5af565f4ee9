#!/usr/bin/python3
"""One whole first passover of parameter_files/wear_runover/sinusoid_45deg_3d.prm
at the thesis' l_e = 10 um (the issue's 3d speed target: at most 10 minutes on
the 2-core machine), as shipped: 'solver/linear solver = automatic', which is
GMRES with AMG at this size (Release, the assembly threaded on all cores).
Reports the wall time, the share of assembly and linear solves, the Newton
iterations per stage (closing, loading, drag) and mu_x, and writes
doc/benchmarks/wear_runover_3d_passover.md. The solvers side by side over the
start of this passover: wear_runover_linear_solver.py.

Usage: wear_runover_3d_passover.py [--binary build/bin/wear_runover]"""
import argparse
import csv
import os
import tempfile

from wear_runover_runs import run_first_passover

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/wear_runover/sinusoid_45deg_3d.prm")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        folder = os.path.join(tmp, "passover")
        run = run_first_passover(args.binary, SCENE, folder, ["output/print timing=false"])
        stages = {}
        with open(os.path.join(folder, "passover-0001.csv")) as f:
            for row in csv.DictReader(f):
                increments, newton = stages.get(row["stage"], (0, 0))
                stages[row["stage"]] = (increments + 1, newton + int(row["newton"]))
    summary, passover = run["summary"], run["passover"]
    if passover is None:
        raise SystemExit("the passover failed: " + run["error"])
    print(summary, passover, stages, flush=True)

    out = os.path.join(ROOT, "doc", "benchmarks", "wear_runover_3d_passover.md")
    with open(out, "w") as f:
        f.write("# wear_runover: one 3d 45 deg passover at l_e = 10 um\n\n"
                "Written by `contrib/benchmarks/wear_runover_3d_passover.py`: the first passover of "
                "`parameter_files/wear_runover/sinusoid_45deg_3d.prm` as shipped (l_e = 10 um, "
                "`solver/linear solver = automatic`, here GMRES with AMG), one run, Release, the assembly "
                "threaded on the 2 cores.\n\n"
                f"- unknowns: {summary['unknowns']}\n"
                f"- wall time: {summary['wall_time']:.0f} s ({summary['wall_time'] / 60:.1f} min), of it "
                f"assembly {summary['wall_time_assembly']:.0f} s and linear solves "
                f"{summary['wall_time_solve']:.0f} s\n"
                f"- Newton iterations: {passover['newton']}, cut-backs: {passover['cutbacks']}\n"
                f"- mu_x = {float(passover['mu_x']):.4f}\n\n"
                "| stage | increments | Newton iterations |\n|---|---|---|\n")
        for stage, (increments, newton) in stages.items():
            f.write(f"| {stage} | {increments} | {newton} |\n")
    print("wrote", os.path.relpath(out, ROOT))


if __name__ == "__main__":
    main()
