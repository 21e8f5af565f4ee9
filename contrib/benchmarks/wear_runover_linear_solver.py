#!/usr/bin/python3
"""KLU with reused pivots against UMFPACK for the Newton tangent of wear_runover.

The first passover of parameter_files/wear_runover/sinusoid_0deg_2d.prm at
l_e = 10 and 7 um and of sinusoid_45deg_3d.prm at l_e = 40 and 25 um, each with
'solver/linear solver' = KLU and = UMFPACK, the two alternated case by case and
repeated (Release; the assembly threaded on all cores; the solves serial).
Reports the wall time of the passover and of its linear solves (medians of the
repetitions), the Newton iterations and mu_x, and writes
doc/benchmarks/wear_runover_linear_solver.md. Both solvers are exact LU
factorisations; they differ in round-off only, which can move the perfectly
plastic path by some Newton iterations.

Usage: wear_runover_linear_solver.py [--binary build/bin/wear_runover] [--repeat 3]"""
import argparse
import os
import statistics
import tempfile

from wear_runover_runs import run_first_passover

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENES = os.path.join(ROOT, "parameter_files/wear_runover")
CASES = [("sinusoid_0deg_2d.prm", 0.010), ("sinusoid_0deg_2d.prm", 0.007),
         ("sinusoid_45deg_3d.prm", 0.040), ("sinusoid_45deg_3d.prm", 0.025)]
SOLVERS = ("KLU", "UMFPACK")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for scene, element_size in CASES:
            results = {solver: [] for solver in SOLVERS}
            repeat = args.repeat if "2d" in scene else 1
            for k in range(repeat):
                for solver in SOLVERS:
                    folder = os.path.join(tmp, f"{scene}-{element_size}-{solver}-{k}")
                    results[solver].append(run_first_passover(
                        args.binary, os.path.join(SCENES, scene), folder,
                        ["output/print timing=false", f"sheet/element size={element_size}",
                         f"solver/linear solver={solver}"]))
            for solver in SOLVERS:
                runs = results[solver]
                first = runs[0]
                passover = first["passover"]
                row = {"scene": scene, "l_e": element_size, "solver": solver,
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
        f.write("# wear_runover: KLU with reused pivots against UMFPACK\n\n"
                "Written by `contrib/benchmarks/wear_runover_linear_solver.py`: the first passover of the "
                "0 deg 2d and the 45 deg 3d sinusoid scenes with `solver/linear solver` = KLU (pivots of the "
                "passover's first factorisation reused while their growth stays within a factor of 100) and "
                "= UMFPACK (fresh pivots every factorisation), alternated case by case in one run (Release, "
                "the assembly threaded on the 2 cores, the solves serial). Times are medians over the "
                "repetitions.\n\n"
                "| scene | l_e [um] | unknowns | solver | runs | passover wall time [s] | of it linear solves [s] "
                "| Newton | mu_x |\n|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['scene']} | {1000 * r['l_e']:.0f} | {r['unknowns']} | {r['solver']} | {r['repeat']} "
                    f"| {r['wall']:.1f} | {r['solve']:.2f} | {r['newton']} | {r['mu_x']} |\n")
    print("wrote", os.path.relpath(out, ROOT))


if __name__ == "__main__":
    main()
