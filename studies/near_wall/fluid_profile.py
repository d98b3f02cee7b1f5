#!/usr/bin/env python3
"""The fluid's own pressure next to the dam break's right wall, binned by height.

usage: fluid_profile.py RUN_DIR [RUN_DIR ...] [--from 4.0 --to 5.0] [--band 0.04] [--H 0.6] [--L 3.22]

Mean p* = p / (rho g H) of the fluid particles within `band` m of the right wall (x > L - band)
in height bins from the floor, over the snapshots with t* = t sqrt(g/H) in [from, to], and the
number of particles behind each bin. The probes read a Shepard mean 1.5 dx from the wall; this
reads the particles themselves. Used in studies/resolution/results.md, "The coupled treatment near
the floor".
"""
import argparse
import glob
import math
import os

import h5py
import numpy as np

G, RHO = 9.81, 1000.0
EDGES = np.array([0, 0.01, 0.02, 0.03, 0.045, 0.06, 0.08, 0.1, 0.13, 0.16, 0.2])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--from", dest="t0", type=float, default=4.0)
    ap.add_argument("--to", dest="t1", type=float, default=5.0)
    ap.add_argument("--band", type=float, default=0.04)
    ap.add_argument("--H", type=float, default=0.6)
    ap.add_argument("--L", type=float, default=3.22)
    a = ap.parse_args()
    mids = [f"{(lo + hi) / 2 * 1000:.0f} mm" for lo, hi in zip(EDGES[:-1], EDGES[1:])]
    print("| run | " + " | ".join(mids) + " | particles per bin |")
    print("|---" * (len(mids) + 2) + "|")
    for run in a.runs:
        acc = np.zeros(len(EDGES) - 1)
        cnt = np.zeros(len(EDGES) - 1)
        for f in sorted(glob.glob(os.path.join(run, "snapshots", "*.h5"))):
            with h5py.File(f, "r") as h:
                ts = h.attrs["time"] * math.sqrt(G / a.H)
                if not (a.t0 <= ts <= a.t1):
                    continue
                x, k, p = h["position"][:], h["kind"][:], h["pressure"][:]
            sel = (k == 0) & (x[:, 0] > a.L - a.band)
            b = np.digitize(x[sel, 1], EDGES) - 1
            ok = (b >= 0) & (b < len(acc))
            np.add.at(acc, b[ok], p[sel][ok] / (RHO * G * a.H))
            np.add.at(cnt, b[ok], 1)
        means = " | ".join(f"{s / c:.2f}" if c else "-" for s, c in zip(acc, cnt))
        print(f"| {os.path.basename(run.rstrip('/'))} | {means} | {' '.join(str(int(c)) for c in cnt)} |")


if __name__ == "__main__":
    main()
