#!/usr/bin/env python3
"""How far the still-water pool's interior has left its initial square lattice.

usage: lattice_order.py RUN_DIR [RUN_DIR ...] [--dx 0.02] [--box 0.1,0.5,0.06,0.22]

For every snapshot of each still_water run: the mean distance of the interior fluid particles
(inside the box x0,x1,y0,y1, away from the walls and the surface) to their 1st, 4th and 6th
nearest neighbours, in units of dx. On the square lattice they are 1, 1, 1.414; in a close-packed
(hexagonal) arrangement of the same density six neighbours sit at about 1.07. Used in
studies/still_water/results.md, "Where the fixed walls' residual energy comes from".
"""
import argparse
import glob
import os

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--dx", type=float, default=0.02)
    ap.add_argument("--box", default="0.1,0.5,0.06,0.22")
    a = ap.parse_args()
    x0, x1, y0, y1 = (float(v) for v in a.box.split(","))
    print("| run | t [s] | 1st [dx] | 4th [dx] | 6th [dx] | particles |")
    print("|---|---|---|---|---|---|")
    for run in a.runs:
        for f in sorted(glob.glob(os.path.join(run, "snapshots", "*.h5"))):
            with h5py.File(f, "r") as h:
                t = h.attrs["time"]
                x = h["position"][:][h["kind"][:] == 0]
            d = np.sqrt(((x[:, None, :] - x[None, :, :]) ** 2).sum(-1))
            np.fill_diagonal(d, np.inf)
            nn = np.sort(d, axis=1)
            inner = (x[:, 0] > x0) & (x[:, 0] < x1) & (x[:, 1] > y0) & (x[:, 1] < y1)
            m = nn[inner].mean(axis=0) / a.dx
            print(f"| {os.path.basename(run.rstrip('/'))} | {t:.1f} | {m[0]:.3f} | {m[3]:.3f} | {m[5]:.3f} | {inner.sum()} |")


if __name__ == "__main__":
    main()
