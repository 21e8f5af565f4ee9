#!/usr/bin/python3
"""One whole first passover of a 3d wear_runover scene on one and on several
MPI processes, side by side in one run (Release): one process with one
thread, one process with a thread per core (the assembly threaded), and N
processes with one thread each. The distributed runs solve with GMRES and
AMG; the one-process runs use the scene's automatic choice (GMRES with AMG
at l_e = 10 um as well). Reports the wall time, the assembly and
linear-solve shares, the Newton iterations, mu_x, the peak memory of all
processes per unknown, and the projected cost of 10k cycles (passovers from
the first passover's upscaling M times its wall time), and writes
doc/benchmarks/wear_runover_mpi.md (or the --report file). The scarab
passover of issue 15:
  wear_runover_mpi.py --scene parameter_files/wear_runover/scarab_honeycomb_3d.prm \
    --report doc/benchmarks/wear_runover_mpi_scarab.md

Usage: wear_runover_mpi.py [--binary build/bin/wear_runover] [--scene FILE]
       [--processes 2] [--set "subsection/name=value" ...] [--report FILE]"""
import argparse
import math
import os
import tempfile

from wear_runover_runs import mpirun, run_first_passover

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/wear_runover/sinusoid_45deg_3d.prm")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    parser.add_argument("--scene", default=SCENE)
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument("--set", action="append", default=[], dest="settings")
    parser.add_argument("--report", default=os.path.join(ROOT, "doc", "benchmarks", "wear_runover_mpi.md"))
    args = parser.parse_args()

    cores = os.cpu_count()
    configurations = [
        ("1 process, 1 thread", [], {"DEAL_II_NUM_THREADS": "1"}),
        (f"1 process, {cores} threads", [], {}),
        (f"{args.processes} processes, 1 thread each", mpirun(args.processes), {}),
    ]
    settings = ["output/print timing=false"] + args.settings
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, launcher, environment) in enumerate(configurations):
            folder = os.path.join(tmp, f"run{k}")
            run = run_first_passover(args.binary, args.scene, folder, settings, launcher, environment)
            if run["passover"] is None:
                raise SystemExit(f"{name}: the passover failed: {run['error']}")
            rows.append((name, run["summary"], run["passover"]))
            print(name, run["summary"]["wall_time"], run["passover"]["mu_x"], flush=True)

    base_single, base_threaded = rows[0][1]["wall_time"], rows[1][1]["wall_time"]
    scene = os.path.relpath(os.path.abspath(args.scene), ROOT)
    out = os.path.abspath(args.report)
    with open(out, "w") as f:
        f.write("# wear_runover: one 3d passover on one and on several MPI processes\n\n"
                "Written by `contrib/benchmarks/wear_runover_mpi.py`: the first passover of "
                f"`{scene}`" + (f" with {', '.join(args.settings)}" if args.settings else "") +
                f", one run per configuration, one after the other on this machine ({cores} cores), "
                "Release. Memory: the peak resident memory of all processes together.\n\n"
                f"- unknowns: {rows[0][1]['unknowns']}, cells: {rows[0][1]['cells']}\n\n"
                "| configuration | wall time (s) | assembly (s) | linear solves (s) | Newton iterations | "
                "cut-backs | mu_x | speed-up against 1 process, 1 thread | against 1 process, threaded | "
                "memory (MB) | memory per unknown (kB) | projected 10k cycles |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for name, summary, passover in rows:
            wall = summary["wall_time"]
            upscaling = float(passover["upscaling"])
            passovers = math.ceil(10000 / upscaling)
            f.write(f"| {name} | {wall:.0f} | {summary['wall_time_assembly']:.0f} | "
                    f"{summary['wall_time_solve']:.0f} | {passover['newton']} | {passover['cutbacks']} | "
                    f"{float(passover['mu_x']):.5f} | {base_single / wall:.2f} | {base_threaded / wall:.2f} | "
                    f"{summary['peak_memory_MB']:.0f} | "
                    f"{1024 * summary['peak_memory_MB'] / summary['unknowns']:.1f} | "
                    f"{passovers} passover{'s' if passovers > 1 else ''}, {passovers * wall / 60:.0f} min |\n")
        f.write("\nThe projection assumes that every passover costs what the first one did and that the "
                "upscaling M stays that of the first passover; in a longer run M follows the wear rate "
                "of each passover.\n")
    print("wrote", os.path.relpath(out, ROOT))


if __name__ == "__main__":
    main()
