#!/usr/bin/env python3
"""Pressure of the fluid rows next to the floor and the left wall, against hydrostatic.

usage: wall_rows.py RUN_DIR DX [DEPTH]
Reads the last snapshot of a still_water run and prints, for the first five rows above the floor
(fluid within the middle 60% of the tank's width) and the first three columns next to the left
wall (fluid with 0.1 m < y < 0.4 m), the mean of p / (rho0 g (DEPTH - y)), rho0 = 1000 kg/m^3,
g = 9.81 m/s^2, DEPTH the still water's depth (default 0.6 m, the still_water app's).
"""
import glob
import sys

import h5py
import numpy as np


def main():
    run, dx = sys.argv[1], float(sys.argv[2])
    depth = float(sys.argv[3]) if len(sys.argv) > 3 else 0.6
    last = sorted(glob.glob(run + "/snapshots/*.h5"))[-1]
    with h5py.File(last, "r") as f:
        x, kind, p, t = f["position"][:], f["kind"][:], f["pressure"][:], f.attrs["time"]
    fluid = kind == 0
    lo, hi = x[fluid, 0].min(), x[fluid, 0].max()
    middle = fluid & (abs(x[:, 0] - (lo + hi) / 2) < 0.3 * (hi - lo))
    print(f"{run}: t = {t:.3f} s")
    for r in range(5):
        m = middle & (x[:, 1] > r * dx) & (x[:, 1] < (r + 1) * dx)
        ratio = p[m] / (1000 * 9.81 * (depth - x[m, 1]))
        print(f"  floor row {r}: y = {x[m, 1].mean():.4f} m, p / hydrostatic = {ratio.mean():.4f} (sd {ratio.std():.4f}, {m.sum()} particles)")
    for c in range(3):
        m = fluid & (abs(x[:, 0] - (lo + c * dx)) < dx / 2) & (x[:, 1] > 0.1) & (x[:, 1] < 0.4)
        ratio = p[m] / (1000 * 9.81 * (depth - x[m, 1]))
        print(f"  wall column {c}: x = {x[m, 0].mean():.4f} m, p / hydrostatic = {ratio.mean():.4f}")


if __name__ == "__main__":
    main()
