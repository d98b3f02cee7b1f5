#!/usr/bin/env python3
"""Pressure-field figures from a run's snapshots.

usage: plot_fields.py OUT_DIR OUTPUT.png TIME [TIME ...] [--pmax PA] [--window x0 x1 y0 y1] [--title T]
For each TIME the snapshot nearest to it (from OUT_DIR/particles.xdmf) is drawn: fluid particles
coloured by pressure, virtual particles in grey. One panel per time, in a grid.
"""
import argparse
import math
import os
import re

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def snapshots(out):
    text = open(os.path.join(out, "particles.xdmf")).read()
    times = [float(t) for t in re.findall(r'<Time Value="([^"]+)"', text)]
    files = []
    for grid in re.findall(r"<Grid Name=.*?</Grid>", text, flags=re.S):
        m = re.search(r"([\w./-]+\.h5):/position", grid)
        if m:
            files.append(m.group(1))
    return list(zip(times, files))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("png")
    ap.add_argument("times", type=float, nargs="+")
    ap.add_argument("--pmax", type=float, default=None)
    ap.add_argument("--window", type=float, nargs=4, default=None)
    ap.add_argument("--title", default="")
    ap.add_argument("--size", type=float, default=1.0, help="marker size factor")
    a = ap.parse_args()
    snaps = snapshots(a.out)
    if not snaps:
        raise SystemExit(f"no snapshots listed in {a.out}/particles.xdmf")
    n = len(a.times)
    cols = min(n, 2 if n <= 4 else 3)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.5 * cols, 3.6 * rows), squeeze=False)
    sc = None
    for k, t in enumerate(a.times):
        ax = axes[k // cols][k % cols]
        tt, f = min(snaps, key=lambda s: abs(s[0] - t))
        with h5py.File(os.path.join(a.out, f), "r") as h:
            x = h["position"][:, 0]
            y = h["position"][:, 1]
            p = h["pressure"][:]
            kind = h["kind"][:]
        fluid = kind == 0
        pmax = a.pmax if a.pmax else max(1.0, float(p[fluid].max()) if fluid.any() else 1.0)
        ax.scatter(x[~fluid], y[~fluid], s=0.6 * a.size, c="0.6", lw=0)
        sc = ax.scatter(x[fluid], y[fluid], s=1.2 * a.size, c=p[fluid], cmap="jet", vmin=0, vmax=pmax, lw=0)
        ax.set_aspect("equal")
        if a.window:
            ax.set_xlim(a.window[0], a.window[1])
            ax.set_ylim(a.window[2], a.window[3])
        ax.set_title(f"t = {tt:.3f} s")
        fig.colorbar(sc, ax=ax, shrink=0.8, label="p [Pa]")
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].axis("off")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
