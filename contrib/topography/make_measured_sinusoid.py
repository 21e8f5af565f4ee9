#!/usr/bin/python3
"""Writes parameter_files/wear_runover/measured_sinusoid_noise.csv: a
measured-style topography made, not measured. The 0 deg sinusoid of thesis
3.4.1 (lambda_0 = 200 um, amplitude 10 um) plus noise (a sum of random periodic
waves with 0.3 um rms and white noise of 0.1 um rms at the nodes), written as a
confocal microscope's height grid: heights in um, 5 um spacing in x and z, one
line per row of constant z, two periods along x (200 um) and one across
(100 um), each with the repeated end node, so that tool/measured surface with
the crop rule takes whole periods from it.

Usage: make_measured_sinusoid.py (deterministic: a fixed seed)."""
import os

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUT = os.path.join(ROOT, "parameter_files/wear_runover/measured_sinusoid_noise.csv")

SPACING, PERIOD_X, PERIOD_Z = 5.0, 200.0, 100.0
n_x, n_z = int(PERIOD_X / SPACING), int(PERIOD_Z / SPACING)
random = np.random.default_rng(15)
x = np.arange(n_x) * SPACING
z = np.arange(n_z) * SPACING
X, Z = np.meshgrid(x, z)
heights = 10.0 * np.cos(2 * np.pi * X / PERIOD_X)
waves = np.zeros_like(heights)
for _ in range(12):
    kx, kz = random.integers(1, 8), random.integers(-3, 4)
    phase = random.uniform(0, 2 * np.pi)
    waves += np.cos(2 * np.pi * (kx * X / PERIOD_X + kz * Z / PERIOD_Z) + phase)
heights += 0.3 * waves / np.sqrt(np.mean(waves ** 2)) + random.normal(0.0, 0.1, heights.shape)
# Two periods along x and one across, each with the repeated end node.
tiled = np.tile(heights, (1, 2))
tiled = np.hstack([tiled, tiled[:, :1]])
tiled = np.vstack([tiled, tiled[:1, :]])
with open(OUT, "w") as f:
    f.write("# Made, not measured (contrib/topography/make_measured_sinusoid.py): the 0 deg sinusoid\n"
            "# (lambda_0 = 200 um, amplitude 10 um) plus 0.3 um of periodic waves and 0.1 um of white noise.\n"
            "# Heights in um; rows z = 0, 5, ..., 100 um; columns x = 0, 5, ..., 400 um.\n")
    for row in tiled:
        f.write(", ".join(f"{h:.4f}" for h in row) + "\n")
print(f"wrote {OUT}: {tiled.shape[0]} rows x {tiled.shape[1]} columns")
