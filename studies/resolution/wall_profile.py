#!/usr/bin/env python3
"""Pressure along the dam break's right wall, p(y), from snapshots (issue 16, item 4).

usage: wall_profile.py RUN_DIR [RUN_DIR ...] [--times 0.99 1.24] [--png FILE]
For each run and each time, the snapshot nearest that time; the fluid particles within 3 dx of
the wall (x > L - 3 dx, L = tank.length, dx from the run's case.toml), binned in y by dx: the
mean pressure of each bin, as p* = p / (rho g H) against y. Marks y = 0.16 m, where De Courcy et
al.'s converged curve is read, with its value at that t*. Prints the table and writes the figure.
"""
import argparse
import glob
import math
import os
import sys

import h5py
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "apps", "scripts"))
from sph_data import DATA, G, RHO, read_csv  # noqa: E402


def case_value(run, key, default):
    for line in open(os.path.join(run, "case.toml")):
        line = line.split("#")[0].strip()
        if line.startswith(key + " ") or line.startswith(key + "="):
            return float(line.split("=")[1])
    return default


def tank_length(run):
    # the [tank] table's length
    section = None
    for line in open(os.path.join(run, "case.toml")):
        line = line.split("#")[0].strip()
        if line.startswith("["):
            section = line.strip("[]")
        elif section == "tank" and line.startswith("length"):
            return float(line.split("=")[1])
    return 3.22


def nearest_snapshot(run, t):
    best = None
    for f in glob.glob(os.path.join(run, "snapshots", "step_*.h5")):
        with h5py.File(f, "r") as h:
            ts = float(h.attrs["time"])
        if best is None or abs(ts - t) < abs(best[0] - t):
            best = (ts, f)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--times", type=float, nargs="+", default=[0.9897, 1.2372])  # t* = 4, 5
    ap.add_argument("--H", type=float, default=0.6)
    ap.add_argument("--png", default=None)
    a = ap.parse_args()
    scale, tscale = RHO * G * a.H, math.sqrt(G / a.H)
    dc = read_csv(os.path.join(DATA, "damb_decourcy2024_dsph_h400_y160mm.csv"))
    curves = []
    for run in a.runs:
        dx, L = case_value(run, "dx", 0.01), tank_length(run)
        for t in a.times:
            ts, f = nearest_snapshot(run, t)
            with h5py.File(f, "r") as h:
                x = np.array(h["position"])
                p = np.array(h["pressure"])
                kind = np.array(h["kind"])
            near = (kind == 0) & (x[:, 0] > L - 3 * dx)
            bins = np.floor(x[near, 1] / dx).astype(int)
            ys, ps = [], []
            for b in sorted(set(bins)):
                sel = bins == b
                ys.append((b + 0.5) * dx)
                ps.append(float(np.mean(p[near][sel])) / scale)
            tstar = ts * tscale
            ref = float(np.interp(tstar, dc["t_star"], dc["p_star"]))
            curves.append((os.path.basename(run.rstrip("/")), tstar, ys, ps, ref))
            low = [f"{y:.3f}:{q:.3f}" for y, q in zip(ys, ps) if y < 0.25]
            print(f"{os.path.basename(run.rstrip('/'))} t* = {tstar:.2f} (snapshot t = {ts:.4f} s): "
                  f"De Courcy at 0.16 m {ref:.3f}; y [m]:p* below 0.25 m: {' '.join(low)}")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, len(a.times), figsize=(5 * len(a.times), 5), sharey=True)
        axes = np.atleast_1d(axes)
        for k, t in enumerate(a.times):
            ax = axes[k]
            for name, tstar, ys, ps, ref in curves[k::len(a.times)]:
                ax.plot(ps, ys, label=f"{name} (t* = {tstar:.2f})")
            ref = curves[k][4]
            ax.plot([ref], [0.16], "ko", label="De Courcy et al. 2024 at 0.16 m")
            ax.set_xlabel("p / (rho g H), fluid within 3 dx of the wall, bins of dx")
            ax.set_title(f"right wall, t* = {t * tscale:.1f}")
            ax.set_ylim(0, 0.6)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7)
        axes[0].set_ylabel("y [m]")
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print(f"wrote {a.png}")


if __name__ == "__main__":
    main()
