#!/usr/bin/python3
"""The solvers of the Newton tangent of wear_runover, side by side.

The first passover of parameter_files/wear_runover/sinusoid_0deg_2d.prm at
l_e = 10 and 7 um and of sinusoid_45deg_3d.prm at l_e = 40 and 25 um, and the
start of the 45 deg passover at l_e = 10 um (closing, loading and a drag of
0.05 periods, averaged over that drag), each with 'solver/linear solver' =
KLU, UMFPACK, GMRES with reused UMFPACK and GMRES with AMG, alternated case
by case and repeated (Release; the assembly threaded on all cores; the solves serial).
Reports the wall time of the run and of its linear solves (medians of the
repetitions), the Newton iterations and mu_x, and writes
doc/benchmarks/wear_runover_linear_solver.md. KLU and UMFPACK are exact LU
factorisations, GMRES solves to 1e-8 of the Newton residual; they differ in
round-off, which can move the perfectly plastic path by some Newton
iterations. KLU is left out where it takes minutes per case (3d at 25 and 10
um; measured at 25 um before: 144 s against UMFPACK's 35 s), and UMFPACK at
10 um (643 s there on 2026-12-24, against 397 s with reused factors).

Usage: wear_runover_linear_solver.py [--binary build/bin/wear_runover] [--repeat 3]"""
import argparse
import os
import statistics
import tempfile

from wear_runover_runs import run_first_passover

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENES = os.path.join(ROOT, "parameter_files/wear_runover")
ALL = ("KLU", "UMFPACK", "GMRES with reused UMFPACK", "GMRES with AMG")
START_OF_DRAG = ["load/drag periods=0.05", "load/average from=0", "load/average to=0.05"]
# (scene, l_e, solvers, extra settings, what is run)
CASES = [("sinusoid_0deg_2d.prm", 0.010, ALL, [], "passover"),
         ("sinusoid_0deg_2d.prm", 0.007, ALL, [], "passover"),
         ("sinusoid_45deg_3d.prm", 0.040, ALL, [], "passover"),
         ("sinusoid_45deg_3d.prm", 0.025, ALL[1:], [], "passover"),
         ("sinusoid_45deg_3d.prm", 0.010, ALL[2:], START_OF_DRAG, "drag of 0.05 periods")]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for scene, element_size, solvers, settings, extent in CASES:
            results = {solver: [] for solver in solvers}
            repeat = args.repeat if "2d" in scene else 1
            for k in range(repeat):
                for n, solver in enumerate(solvers):
                    folder = os.path.join(tmp, f"{scene}-{element_size}-{n}-{k}")
                    results[solver].append(run_first_passover(
                        args.binary, os.path.join(SCENES, scene), folder,
                        ["output/print timing=false", f"sheet/element size={element_size}",
                         f"solver/linear solver={solver}"] + settings))
            for solver in solvers:
                runs = results[solver]
                first = runs[0]
                passover = first["passover"]
                row = {"scene": scene, "l_e": element_size, "solver": solver, "extent": extent,
                       "unknowns": first["summary"]["unknowns"],
                       "wall": statistics.median(r["summary"]["wall_time"] for r in runs),
                       "solve": statistics.median(r["summary"]["wall_time_solve"] for r in runs),
                       "newton": passover["newton"] if passover else "-",
                       "mu_x": f"{float(passover['mu_x']):.4f}" if passover else first["error"],
                       "repeat": repeat}
                rows.append(row)
                print(row, flush=True)

    out = os.path.join(ROOT, "doc", "benchmarks", "wear_runover_linear_solver.md")
    with open(out, "w") as f:
        f.write("# wear_runover: the solvers of the Newton tangent side by side\n\n"
                "Written by `contrib/benchmarks/wear_runover_linear_solver.py`: the first passover of the "
                "0 deg 2d and the 45 deg 3d sinusoid scenes, and at l_e = 10 um in 3d its start (closing, "
                "loading, a drag of 0.05 periods), with `solver/linear solver` = KLU (pivots of the "
                "passover's first factorisation reused while their growth stays within a factor of 100), "
                "UMFPACK (METIS ordering, factorised afresh at every Newton iteration), GMRES with reused "
                "UMFPACK (the factors of an earlier tangent precondition GMRES; refactorised when GMRES needs "
                "more than 20 iterations or its true residual misses the tolerance) and GMRES with AMG "
                "(Trilinos ML smoothed aggregation, the translations as near null space, the hierarchy of "
                "an earlier tangent rebuilt when GMRES needs more than 100 iterations), alternated case by case "
                "in one run (Release, the assembly threaded on the 2 cores, the solves serial). Times are "
                "medians over the repetitions.\n\n"
                "| scene | l_e [um] | unknowns | run | solver | runs | wall time [s] | of it linear solves [s] "
                "| Newton | mu_x |\n|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['scene']} | {1000 * r['l_e']:.0f} | {r['unknowns']} | {r['extent']} | {r['solver']} "
                    f"| {r['repeat']} "
                    f"| {r['wall']:.1f} | {r['solve']:.2f} | {r['newton']} | {r['mu_x']} |\n")
    print("wrote", os.path.relpath(out, ROOT))


if __name__ == "__main__":
    main()
