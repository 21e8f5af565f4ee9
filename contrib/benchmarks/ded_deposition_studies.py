#!/usr/bin/python3
"""Studies of the elliptical-stream deposition (thesis 5.3.3, 5.3.4 and
appendices B, C): variants of parameter_files/ded_deposition/elliptical_stream.prm
run one after the other (Release, both cores in the assembly) to a common end
time; the bead outlines at that time overlaid in one PNG and the cost of every
run, written to doc/benchmarks/ded_deposition_<study>.{md,png}.

Studies:
  connection   the connection-zone methods of figure 5.5 (reduced alpha 0.7,
               threshold, progression) at t = 0.4375 ms
  adaptivity   point insertion and removal on / off (figure 5.6) at t = 0.875 ms
  mesh         stream seeds 18.75 / 12.5 / 10 um (figure 5.14)
  viscosity    melt viscosity x0.1, x1, x10 (figures 5.10-5.11)
  velocity     impact velocity x0.5, x1, x2, x5, x10 (figures 5.12-5.13; x5 and x10
               on an 8 mm plate section)
  element      the thesis' TRI3 against the P1P1 (u-phi-theta) element, which
               does not lock under the melt's isochoric flow

Usage: ded_deposition_studies.py STUDY [--end-time T] [--set "section/name=value" ...]
                                 [--suffix NAME] [--binary build/bin/ded_deposition]
(--set applies to every run of the study, e.g. --set discretisation/element=P1P1; --suffix names
the output files ded_deposition_<study>_<suffix>.*)"""
import argparse
import csv
import json
import os
import re
import subprocess
import tempfile
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "parameter_files/ded_deposition/elliptical_stream.prm")

STUDIES = {
    "connection": (0.4375, [
        ("reduced alpha 0.7", ["remeshing/connection zone/method=reduced alpha",
                               "remeshing/connection zone/reduced alpha=0.7"]),
        ("threshold", ["remeshing/connection zone/method=threshold"]),
        ("progression (default)", []),
    ]),
    "adaptivity": (0.875, [
        ("no point adaptivity", ["remeshing/point adaptivity/enable=false"]),
        ("insertion and removal (default)", []),
    ]),
    "mesh": (0.875, [
        (f"stream seed {1000 * s:g} um", [f"scene/geometry/stream seed={s}",
                                          f"remeshing/point adaptivity/l_seed={s}",
                                          f"remeshing/connection zone/gap height={s}"])
        for s in (0.01875, 0.0125, 0.01)
    ]),
    "viscosity": (0.875, [
        (f"viscosity x{f:g}", [f"material/melt/viscosity={800e-6 * f:g}"]) for f in (0.1, 1.0, 10.0)
    ]),
    "element": (0.875, [
        ("TRI3 (the thesis' element)", ["discretisation/element=TRI3"]),
        ("P1P1 (u-phi-theta)", ["discretisation/element=P1P1"]),
    ]),
    # From x5 on the melt spreads as a sheet to a half width of 3-4 mm: those runs take an 8 mm
    # plate section, so that the sheet does not reach its edge.
    "velocity": (0.875, [
        (f"impact velocity x{f:g}" + (" (8 mm plate)" if f >= 5 else ""),
         [f"scene/process/beam velocity={3.58 * f:g}"] + (["scene/geometry/plate width=8"] if f >= 5 else []))
        for f in (0.5, 1.0, 2.0, 5.0, 10.0)
    ]),
}


def outline_at(folder, when):
    """The outline CSV of the output closest to @p when, as segments of (x, y)."""
    with open(os.path.join(folder, "solution.pvd")) as pvd:
        records = re.findall(r'timestep="([^"]+)"[^>]*file="solution-(\d+)\.vtu"', pvd.read())
    t, index = min(records, key=lambda r: abs(float(r[0]) - when))
    segments = {}
    with open(os.path.join(folder, f"outline-{index}.csv")) as file:
        for row in csv.DictReader(file):
            segments.setdefault(row["segment"], []).append((float(row["x"]), float(row["y"])))
    return float(t), list(segments.values())


def energy_balance_error(summary):
    """|change of the internal energy - heat crossed| relative to the heat that left (remeshing
    and the mechanical heat source make it inexact in a flowing run), as text."""
    try:
        change = summary["internal_energy"] - summary["initial_internal_energy"]
        left = summary["surface_heat_loss"] + summary["sink_heat"]
        crossed = summary["external_heat"] - left
        return f"{abs(change - crossed) / abs(left):.2e}"
    except (KeyError, ZeroDivisionError):
        return "-"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", choices=sorted(STUDIES))
    parser.add_argument("--end-time", type=float)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build/bin/ded_deposition"))
    parser.add_argument("--set", action="append", default=[], dest="common",
                        help="a setting for every run of the study")
    parser.add_argument("--suffix", help="appended to the names of the output files")
    options = parser.parse_args()
    name = options.study + (f"_{options.suffix}" if options.suffix else "")
    default_end, cases = STUDIES[options.study]
    end = options.end_time or default_end

    rows = []
    extent = height = 0.0
    # The whole bead above, and below the contact with the plate with y stretched: the holes of
    # the connection zone (figure 5.5) and the wetting angle are decided there.
    fig, (ax, ax_contact) = plt.subplots(2, 1, figsize=(8, 7), gridspec_kw={"height_ratios": [2, 1]})
    with tempfile.TemporaryDirectory() as tmp:
        for k, (label, settings) in enumerate(cases):
            folder = os.path.join(tmp, str(k))
            command = [options.binary, SCENE, "--output", folder, "--set", f"time/end time={end}",
                       "--set", "output/print timing=false"]
            for setting in options.common + settings:
                command += ["--set", setting]
            start = time.time()
            process = subprocess.run(command, capture_output=True, text=True)
            wall = time.time() - start
            summary = {}
            if os.path.exists(os.path.join(folder, "summary.json")):
                with open(os.path.join(folder, "summary.json")) as file:
                    summary = json.load(file)
            reached = summary.get("final_time", 0.0)
            rows.append((label, wall, summary, process.returncode == 0))
            reason = "" if process.returncode == 0 else f" ({summary.get('stop_reason', 'no summary')})"
            print(f"{label}: {'reached' if process.returncode == 0 else 'stopped at'} t = {reached:g} ms{reason}, "
                  f"{wall:.0f} s, {summary.get('steps', 0)} steps, {summary.get('rollbacks', 0)} rollbacks",
                  flush=True)
            if os.path.exists(os.path.join(folder, "solution.pvd")):
                t, segments = outline_at(folder, end)
                extent = max([extent] + [x for segment in segments for x, _ in segment])
                height = max([height] + [y for segment in segments for _, y in segment])
                for s, segment in enumerate(segments):
                    xs, ys = zip(*segment)
                    ax.plot(xs, ys, color=f"C{k}", lw=1, label=f"{label} (t = {t:g} ms)" if s == 0 else None)
                    ax_contact.plot(xs, ys, color=f"C{k}", lw=1)
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_aspect("equal")
    # The plate section's default half width, or the widest bead; the tallest bead.
    ax.set_xlim(0, max(2.0, 1.05 * extent))
    ax.set_ylim(-0.05, max(1.1, 1.05 * height))
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.legend(fontsize=8)
    ax_contact.axhline(0.0, color="k", lw=0.5)
    ax_contact.set_xlim(ax.get_xlim())
    ax_contact.set_ylim(-0.02, 0.15)
    ax_contact.set_xlabel("x (mm)")
    ax_contact.set_ylabel("y (mm), stretched")
    ax_contact.set_title("at the plate", fontsize=9)
    common = f" ({', '.join(options.common)})" if options.common else ""
    ax.set_title(f"elliptical stream, {options.study} study{common}: bead outlines", fontsize=10)
    fig.tight_layout()
    out = os.path.join(ROOT, "doc", "benchmarks")
    os.makedirs(out, exist_ok=True)
    fig.savefig(os.path.join(out, f"ded_deposition_{name}.png"), dpi=110)

    arguments = " ".join([options.study] + [f'--set "{c}"' for c in options.common] +
                         ([f"--suffix {options.suffix}"] if options.suffix else []))
    with open(os.path.join(out, f"ded_deposition_{name}.md"), "w") as md:
        md.write(f"# ded_deposition {options.study} study (generated by "
                 f"contrib/benchmarks/ded_deposition_studies.py {arguments})\n\n"
                 f"Elliptical stream to t = {end:g} ms{common}, one run after the other, Release, 2 cores.\n\n"
                 "| variant | reached t (ms) | wall time (s) | steps | rollbacks | Newton | bead half width (mm) "
                 "| bead height (mm) | wetting angle (deg) | stream mass / initial | connection mass / initial "
                 "| energy balance error |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n")
        for label, wall, summary, completed in rows:
            md.write(f"| {label} | {summary.get('final_time', 0):g}{'' if completed else ' (stopped)'} | {wall:.0f} "
                     f"| {summary.get('steps', 0)} | {summary.get('rollbacks', 0)} "
                     f"| {summary.get('newton_iterations', 0)} | {summary.get('bead_half_width', 0):.4f} "
                     f"| {summary.get('bead_height', 0):.4f} | {summary.get('wetting_angle_degrees', -1):.1f} "
                     f"| {summary.get('stream_mass', 0) / summary.get('initial_stream_mass', 1):.4f} "
                     f"| {summary.get('connection_mass', 0) / summary.get('initial_stream_mass', 1):.4f} "
                     f"| {energy_balance_error(summary)} |\n")
        md.write(f"\n![outlines](ded_deposition_{name}.png)\n")


if __name__ == "__main__":
    main()
