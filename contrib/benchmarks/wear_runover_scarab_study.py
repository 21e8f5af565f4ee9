#!/usr/bin/python3
"""The scarab study of thesis 3.4.2 with parameter_files/wear_runover/scarab_honeycomb_3d.prm:
the honeycomb slid at 0 and 30 deg with the dissipation- and the pressure-based
Archard law, and the flat tool of the 0 deg cut-out with the dissipation law,
each to 10k cycles. A cycle wears so little (about 1e-9 mm) that delta_max
would let the first passover stand for all 10k cycles; 'wear/max cycles per
passover' (default here 5000) sets how often the friction of the wearing tool
is measured, and one last passover of one cycle measures it at 10k cycles.

Writes doc/benchmarks/wear_runover_scarab_study.md (m_bar and mu_bar at 0 and
10k cycles, the largest wear depth d_W^max of the structured and the flat
tool, the cost of each run) and three PNGs: the friction against the cycles
(figure 3.16), m_bar against the tool's total worn volume (figure 3.17) and
the wear-depth maps after 10k cycles (figure 3.18).

Usage: wear_runover_scarab_study.py [--binary build/bin/wear_runover]
       [--element-size 0.025] [--cycles-per-passover 5000] [--processes 1]
       [--tool-wear swept|periodic] [--directions 0 30 flat] [--output DIR]
With --tool-wear the files carry its name (the scene's setting otherwise).
With --output DIR the runs are kept in DIR, one folder each; a run that
completed there before is not run again, so a study at a fine mesh can be
run one direction at a time, and a run that was stopped (by a signal, or
killed) is resumed from the restart.bin of its last completed passover; its
wall time is then the sum of its parts, each up to its last completed
passover. The report covers every run found in DIR; --directions chooses
which of them to run now."""
import argparse
import glob
import json
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "contrib", "plotting"))
from plot_wear import before_each_passover, read_csv  # noqa: E402
from wear_runover_runs import completed, mpirun, run_scene, summary_of  # noqa: E402

SCENE = os.path.join(ROOT, "parameter_files/wear_runover/scarab_honeycomb_3d.prm")
# The flat tool with the cut-out of the 0 deg honeycomb (lambda = p, lambda_lat = sqrt(3) p).
FLAT = ["tool/shape=flat", "tool/wavelength=0.14", "tool/invariant width=0.242487113059643"]
RUNS = [("0 deg", "dissipation", ["tool/sliding angle=0"]),
        ("0 deg", "pressure", ["tool/sliding angle=0"]),
        ("30 deg", "dissipation", ["tool/sliding angle=30"]),
        ("30 deg", "pressure", ["tool/sliding angle=30"]),
        ("flat", "dissipation", FLAT)]


EARLIER_PARTS = "earlier_wall_times.json"


def earlier_wall_times(folder):
    """The wall times of the stopped parts of the run in @p folder."""
    path = os.path.join(folder, EARLIER_PARTS)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return json.load(f)


def time_to_last_passover(folder):
    """The time of the run in @p folder up to its last completed passover:
    from when it wrote its parameters to when it wrote restart.bin (0 for a
    resumed part that completed none)."""
    return max(0.0, os.path.getmtime(os.path.join(folder, "restart.bin"))
               - os.path.getmtime(os.path.join(folder, "parameters.prm")))


def tool_worn_volume(tool):
    """The worn volume of @p tool (read_csv of a tool CSV) as the program
    sums it: depth times the node's area, half at the ends in x."""
    xs, zs = sorted(set(tool["x"])), sorted(set(tool["z"]))
    area = (xs[1] - xs[0]) * (zs[1] - zs[0] if len(zs) > 1 else 1.0)
    return sum(w * area * (0.5 if x in (xs[0], xs[-1]) else 1.0) for x, w in zip(tool["x"], tool["wear_depth"]))


def run(args, folder, law, settings):
    """The study's run of @p law with the scene's @p settings, resumed where
    an earlier part of it was stopped; a run that stops keeps its completed
    passovers, and "failure" says where it stopped."""
    resume = []
    stopped = summary_of(folder)
    # Stopped by a signal or killed (no summary), not by a failure, which
    # would fail again.
    if os.path.exists(os.path.join(folder, "restart.bin")) and (
            stopped is None or stopped["stop_reason"].startswith("SIG")):
        parts = earlier_wall_times(folder) + [time_to_last_passover(folder)]
        with open(os.path.join(folder, EARLIER_PARTS), "w") as f:
            json.dump(parts, f)
        resume = ["restart/resume=true"]
    run = run_scene(args.binary, SCENE, folder,
                    settings + [f"sheet/element size={args.element_size}", f"wear/law={law}",
                                "wear/target cycles=10001",
                                f"wear/max cycles per passover={args.cycles_per_passover}",
                                "output/print timing=false"]
                    + ([f"wear/tool wear={args.tool_wear}"] if args.tool_wear else []) + resume,
                    mpirun(args.processes) if args.processes > 1 else ())
    with open(os.path.join(folder, "failure.txt"), "w") as f:
        f.write(run["error"])
    return collect(folder, run)


def kept(folder):
    """What run() returned for the run kept in @p folder (a run that was
    killed has no summary.json)."""
    error = ""
    if os.path.exists(os.path.join(folder, "failure.txt")):
        with open(os.path.join(folder, "failure.txt")) as f:
            error = f.read()
    history = os.path.exists(os.path.join(folder, "wear_history.csv"))
    return {"summary": summary_of(folder), "history": history, "error": error}


def collect(folder, run):
    """The passovers, the cycles and worn volume before each, and the last
    tool of the run in @p folder."""
    if not run["history"]:
        return {"history": None, "failure": run["error"]}
    history = read_csv(os.path.join(folder, "wear_history.csv"))
    before, worn = before_each_passover(history)
    tool = read_csv(sorted(glob.glob(os.path.join(folder, "tool-*.csv")))[-1])
    summary, failure = run["summary"], run["error"]
    if summary is None:
        summary = {"worn_volume": tool_worn_volume(tool), "wall_time": time_to_last_passover(folder)}
        failure = f"killed in passover {len(history['m']) + 1}; resumable"
    parts = earlier_wall_times(folder) + [summary["wall_time"]]
    return {"history": history, "before": before, "worn": worn, "tool": tool, "summary": summary,
            "failure": failure, "wall_time": sum(parts), "parts": len(parts)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/wear_runover"))
    parser.add_argument("--element-size", type=float, default=0.025)
    parser.add_argument("--cycles-per-passover", type=float, default=5000)
    parser.add_argument("--processes", type=int, default=1)
    parser.add_argument("--tool-wear", choices=["swept", "periodic"])
    parser.add_argument("--directions", nargs="+", choices=["0", "30", "flat"], default=["0", "30", "flat"])
    parser.add_argument("--output", default=None)
    args = parser.parse_args()

    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for k, (direction, law, settings) in enumerate(RUNS):
            folder = os.path.join(args.output or tmp, f"run{k}")
            chosen = direction.split()[0] in args.directions
            if completed(folder) or (not chosen and os.path.exists(os.path.join(folder, "wear_history.csv"))):
                results[(direction, law)] = collect(folder, kept(folder))
            elif chosen:
                results[(direction, law)] = run(args, folder, law, settings)
            else:
                continue
            r = results[(direction, law)]
            print(direction, law, r["history"] and r["history"]["m"], r["failure"], flush=True)
    finished = {key: r for key, r in results.items() if r["history"]}

    tag = f"{1000 * args.element_size:g}um" + (f"_{args.tool_wear}" if args.tool_wear else "")
    stem = os.path.join(ROOT, "doc", "benchmarks", "wear_runover_scarab_study")
    styles = {"0 deg": "o-", "30 deg": "s--", "flat": "^:"}
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    for (direction, law), r in finished.items():
        label = f"{direction}, {law}"
        axes[0 if law == "dissipation" else 1].plot(r["before"], r["history"]["m"], styles[direction], label=label)
        axes[2].plot(r["before"], r["history"]["mu_x"], styles[direction], label=label)
    for ax, title in zip(axes, ["m_bar, dissipation-based Archard", "m_bar, pressure-based Archard",
                                "mu_bar (mu_x)"]):
        ax.set_xlabel("cycles before the passover")
        ax.set_title(title)
        ax.legend()
    fig.tight_layout()
    fig.savefig(f"{stem}_{tag}_friction.png", dpi=120)

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, direction in zip(axes, ["0 deg", "30 deg"]):
        for law in ["dissipation", "pressure"]:
            r = finished.get((direction, law))
            if r is None:
                continue
            ax.plot(r["worn"], r["history"]["m"], "o-" if law == "dissipation" else "s--", label=law)
        ax.set_xlabel("total worn volume of the tool before the passover (mm^3)")
        ax.set_ylabel("m_bar")
        ax.set_title(direction)
        ax.legend()
    fig.tight_layout()
    fig.savefig(f"{stem}_{tag}_worn_volume.png", dpi=120)

    fig, axes = plt.subplots(3, 2, figsize=(12, 10))
    for ax, key in zip(axes.flat, [("0 deg", "dissipation"), ("0 deg", "pressure"), ("30 deg", "dissipation"),
                                   ("30 deg", "pressure"), ("flat", "dissipation")]):
        if key not in finished:
            ax.set_title(f"{key[0]}, {key[1]}: no passover completed")
            ax.axis("off")
            continue
        tool = finished[key]["tool"]
        im = ax.tricontourf(tool["x"], tool["z"], [1e6 * w for w in tool["wear_depth"]], 30)
        fig.colorbar(im, ax=ax, label="wear depth (nm)")
        cycles = finished[key]["history"]["cycles"][-1]
        ax.set_title(f"{key[0]}, {key[1]}: after {cycles:.0f} cycles")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("z (mm)")
        ax.set_aspect("equal")
    axes.flat[-1].axis("off")
    fig.tight_layout()
    fig.savefig(f"{stem}_{tag}_wear_depth.png", dpi=120)

    with open(f"{stem}_{tag}.md", "w") as f:
        f.write(f"# wear_runover: the scarab study of thesis 3.4.2 at l_e = {1000 * args.element_size:g} um\n\n"
                "Written by `contrib/benchmarks/wear_runover_scarab_study.py` from "
                "`parameter_files/wear_runover/scarab_honeycomb_3d.prm` (t_ext = 1250 MPa, DP600 Swift sheet, "
                "combined friction mu = 0.15, m = 0.34, K = 1e-9 mm^2/N), "
                f"`sheet/element size = {args.element_size}`, at most {args.cycles_per_passover:g} cycles per "
                f"passover, {args.processes} MPI process(es)"
                + (f", `wear/tool wear = {args.tool_wear}`" if args.tool_wear else "") + ". m_bar = F_x / (A k_f) with k_f = 89.75 MPa, "
                "mu_bar = mu_x = F_x / F_N, over the drag window [1, 2] lambda.\n\n"
                "| direction | Archard law | m_bar at 0 cycles | m_bar at the last passover | mu_bar at 0 | "
                "mu_bar at the last passover | "
                "cycles reached | d_W^max then (nm) | total worn volume (mm^3) | passovers | Newton iterations | "
                "wall time (s) | stopped |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for direction, law, _ in RUNS:
            r = results.get((direction, law))
            if r is None:
                f.write(f"| {direction} | {law} | | | | | | | | | | | not run |\n")
                continue
            h = r["history"]
            if h is None:
                f.write(f"| {direction} | {law} | | | | | 0 | | | | | | {r['failure']} |\n")
                continue
            wall_time = f"{r['wall_time']:.0f}" + (f" ({r['parts']} parts)" if r["parts"] > 1 else "")
            f.write(f"| {direction} | {law} | {h['m'][0]:.4f} | {h['m'][-1]:.4f} | {h['mu_x'][0]:.4f} | "
                    f"{h['mu_x'][-1]:.4f} | {h['cycles'][-1]:.0f} | {1e6 * h['max_wear_depth'][-1]:.2f} | "
                    f"{r['summary']['worn_volume']:.3e} | {len(h['m'])} | {int(sum(h['newton']))} | "
                    f"{wall_time} | {r['failure'] or 'no'} |\n")
        if ("flat", "dissipation") in finished:
            flat = finished[("flat", "dissipation")]["history"]["max_wear_depth"][-1]
            f.write("\nd_W^max of the structured tool against the flat one (dissipation law, each at the cycles "
                    "it reached): " + ", ".join(
                        f"{d} {finished[(d, 'dissipation')]['history']['max_wear_depth'][-1] / flat:.1f} times"
                        for d in ["0 deg", "30 deg"] if (d, "dissipation") in finished) + ".\n")
        f.write("\n"
                f"![friction against cycles](wear_runover_scarab_study_{tag}_friction.png)\n\n"
                f"![m_bar against worn volume](wear_runover_scarab_study_{tag}_worn_volume.png)\n\n"
                f"![wear depth](wear_runover_scarab_study_{tag}_wear_depth.png)\n")
    print("wrote", os.path.relpath(f"{stem}_{tag}.md", ROOT))


if __name__ == "__main__":
    main()
