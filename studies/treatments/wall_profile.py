#!/usr/bin/env python3
"""Pressure along a vertical wall from a run's snapshots: a diagnosis of wall-pressure readings.

usage: wall_profile.py OUT_DIR [--wall 3.22] [--band 0.02] [--heights 0.02 0.06 0.1 0.16 0.25 0.4]
         [--upstream 2.9 3.0] [--times 0.65 0.7 0.75 0.8 0.9 1.0 1.2] [--H 0.6]
For each time (the snapshot nearest to it) prints p / (rho g H), the mean over fluid particles
within `band` of the wall and 0.01 m of each height; the depth and mean
horizontal velocity of the surge between the two `upstream` abscissae; and how high the fluid
reaches at the wall. The depth is the 95th percentile of the fluid's heights there, so that a
few drops of splash above the surge do not count. Defaults: the right wall of the Buchner dam break.
"""
import argparse
import math
import os

import h5py
import numpy as np

import sys

# The per-run figure scripts' shared helpers (apps/scripts).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from plot_fields import snapshots


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--wall", type=float, default=3.22)
    ap.add_argument("--band", type=float, default=0.02)
    ap.add_argument("--heights", type=float, nargs="+", default=[0.02, 0.06, 0.1, 0.16, 0.25, 0.4])
    ap.add_argument("--upstream", type=float, nargs=2, default=[2.9, 3.0])
    ap.add_argument("--times", type=float, nargs="+", default=[0.65, 0.7, 0.75, 0.8, 0.9, 1.0, 1.2])
    ap.add_argument("--H", type=float, default=0.6)
    a = ap.parse_args()
    snaps = snapshots(a.out)
    if not snaps:
        raise SystemExit(f"no snapshots listed in {a.out}/particles.xdmf")
    scale = 1000 * 9.81 * a.H
    print("| t [s] | t* | " + " | ".join(f"p* at y = {y:g}" for y in a.heights) +
          " | surge depth [m] | surge u [m/s] | top of the fluid at the wall [m] |")
    print("|---" * (len(a.heights) + 5) + "|")
    for want in a.times:
        t, f = min(snaps, key=lambda s: abs(s[0] - want))
        with h5py.File(os.path.join(a.out, f), "r") as h:
            pos, vel, p, kind = h["position"][:], h["velocity"][:], h["pressure"][:], h["kind"][:]
        fluid = kind == 0
        at_wall = fluid & (abs(pos[:, 0] - a.wall) < a.band)
        cells = []
        for y in a.heights:
            sel = at_wall & (abs(pos[:, 1] - y) < 0.01)
            cells.append(f"{p[sel].mean() / scale:.2f}" if sel.any() else "-")
        up = fluid & (pos[:, 0] > a.upstream[0]) & (pos[:, 0] < a.upstream[1])
        depth = f"{np.percentile(pos[up, 1], 95):.3f}" if up.any() else "-"
        u = f"{vel[up, 0].mean():.2f}" if up.any() else "-"
        top = f"{pos[at_wall, 1].max():.2f}" if at_wall.any() else "-"
        print(f"| {t:.2f} | {t * math.sqrt(9.81 / a.H):.2f} | " + " | ".join(cells) + f" | {depth} | {u} | {top} |")


if __name__ == "__main__":
    main()
