#!/usr/bin/python3
"""Writes parameter_files/wear_runover/measured_sinusoid_tilted.csv: a
measured-style topography made, not measured, with what a real measurement
brings: a field of view that is not a whole number of periods, a tilt and an
offset, and roughness that is not periodic at the cut-out's lengths.

The 0 deg sinusoid of thesis 3.4.1 (lambda_0 = 200 um, amplitude 10 um), plus
a sum of random waves (0.3 um rms, wavelengths 20-150 um that do not fit the
cut-out), white noise of 0.1 um rms at the nodes, a tilt of 0.5 deg along x
and 0.3 deg along z and an offset of 3 um; written as a confocal microscope's
height grid: heights in um, 5 um spacing in x and z, one line per row of
constant z, 700 um along x (3.5 periods) and 300 um across. tool/measured
surface with the detrend-and-blend rule makes a periodic 200 x 100 um cut-out
of it (scene measured_topography_3d.prm).

Usage: make_measured_sinusoid.py (deterministic: a fixed seed)."""
import os

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUT = os.path.join(ROOT, "parameter_files/wear_runover/measured_sinusoid_tilted.csv")

SPACING, LENGTH_X, LENGTH_Z, WAVELENGTH = 5.0, 700.0, 300.0, 200.0
TILT_X, TILT_Z, OFFSET = 0.5, 0.3, 3.0  # degrees, degrees, um
random = np.random.default_rng(15)
x = np.arange(int(LENGTH_X / SPACING) + 1) * SPACING
z = np.arange(int(LENGTH_Z / SPACING) + 1) * SPACING
X, Z = np.meshgrid(x, z)
heights = 10.0 * np.cos(2 * np.pi * X / WAVELENGTH)
waves = np.zeros_like(heights)
for _ in range(12):
    wavelength = random.uniform(20.0, 150.0)
    direction = random.uniform(0.0, np.pi)
    phase = random.uniform(0, 2 * np.pi)
    waves += np.cos(2 * np.pi * (X * np.cos(direction) + Z * np.sin(direction)) / wavelength
                    + phase)
heights += 0.3 * waves / np.sqrt(np.mean(waves ** 2)) + random.normal(0.0, 0.1, heights.shape)
heights += (OFFSET + np.tan(np.radians(TILT_X)) * X + np.tan(np.radians(TILT_Z)) * Z)
with open(OUT, "w") as f:
    f.write("# Made, not measured (contrib/topography/make_measured_sinusoid.py): the 0 deg sinusoid\n"
            "# (lambda_0 = 200 um, amplitude 10 um) plus 0.3 um of waves and 0.1 um of white noise,\n"
            f"# tilted by {TILT_X} deg in x and {TILT_Z} deg in z, offset by {OFFSET} um.\n"
            f"# Heights in um; rows z = 0, 5, ..., {LENGTH_Z:g} um; columns x = 0, 5, ..., "
            f"{LENGTH_X:g} um.\n")
    for row in heights:
        f.write(", ".join(f"{h:.4f}" for h in row) + "\n")
print(f"wrote {OUT}: {heights.shape[0]} rows x {heights.shape[1]} columns")
