#!/usr/bin/python3
"""Surface stretches of a rectangle-block run (creasing check).

For each VTU given, prints along the top edge of the reference configuration
the tangential stretch of every surface segment (current / reference length)
and, for the cells of the top row of the seed grid that are compressed along
the surface (|F e_x| < 1), the largest ratio of the principal stretches of the
cell's F (linear triangles: F from the corner positions). A neo-Hookean surface creases in plane strain at a compressive
strain of 0.35, i.e. a tangential stretch of 0.65 or a principal stretch ratio
of about 2.4 (Hong, Zhao, Suo, Appl. Phys. Lett. 95, 111901, 2009).

Usage: surface_stretch.py HEIGHT ROW_HEIGHT solution-NNNNN.vtu [...]
(HEIGHT: the block's height, ROW_HEIGHT: the height of one seed row)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_mesh import read_vtu  # noqa: E402


def main(height, row_height, files):
    for name in files:
        arrays = read_vtu(name)
        x = arrays["points"].reshape(-1, 3)[:, :2].astype(float)
        u = arrays["displacement"].reshape(len(x), -1)[:, :2].astype(float)
        X = x - u
        tol = 1e-3 * row_height
        top = np.where(X[:, 1] > height - tol)[0]
        _, first = np.unique(np.round(X[top, 0] / tol), return_index=True)
        top = top[first]
        top = top[np.argsort(X[top, 0])]
        print(name)
        for a, b in zip(top[:-1], top[1:]):
            stretch = np.linalg.norm(x[b] - x[a]) / np.linalg.norm(X[b] - X[a])
            print(f"  surface X = {X[a, 0]:6.2f} .. {X[b, 0]:6.2f}: tangential stretch {stretch:.3f}")
        worst, where = 0.0, None
        for cell in arrays["connectivity"].reshape(-1, 3):
            if X[cell, 1].mean() < height - row_height:
                continue
            dx = np.column_stack([x[cell[1]] - x[cell[0]], x[cell[2]] - x[cell[0]]])
            dX = np.column_stack([X[cell[1]] - X[cell[0]], X[cell[2]] - X[cell[0]]])
            F = dx @ np.linalg.inv(dX)
            if np.linalg.norm(F[:, 0]) >= 1.0:
                continue
            s = np.linalg.svd(F, compute_uv=False)
            if s[0] / s[1] > worst:
                worst, where = s[0] / s[1], X[cell].mean(axis=0)
        if where is not None:
            print(f"  top-row cells compressed along the surface: largest principal stretch ratio "
                  f"{worst:.2f} at X = ({where[0]:.1f}, {where[1]:.1f})")


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(float(sys.argv[1]), float(sys.argv[2]), sys.argv[3:])
