#!/usr/bin/env python3
"""The paper's Figure 8: the dam break at one time for several treatments, side by side.

usage: plot_corner.py OUTPUT.png TIME LABEL=RUN_DIR [LABEL=RUN_DIR ...]
         [--corner x0 x1 y0 y1] [--pmax PA]
One row per run: on the left the whole flow, on the right the zoom on the corner window (default
the bottom-right corner of the Buchner tank, x in [2.9, 3.25] m, y in [-0.03, 0.3] m), both at the
snapshot nearest TIME; fluid particles coloured by pressure on one scale for all rows, virtual
particles in grey.
"""
import argparse
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import sys

# The per-run figure scripts' shared helpers (apps/scripts).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from plot_fields import snapshots  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("png")
    ap.add_argument("time", type=float)
    ap.add_argument("runs", nargs="+", help="LABEL=RUN_DIR")
    ap.add_argument("--corner", type=float, nargs=4, default=[2.9, 3.25, -0.03, 0.3])
    ap.add_argument("--pmax", type=float, default=None, help="top of the colour scale [Pa]")
    a = ap.parse_args()
    runs = [r.split("=", 1) for r in a.runs]
    frames = []
    for label, run in runs:
        snaps = snapshots(run)
        if not snaps:
            raise SystemExit(f"no snapshots listed in {run}/particles.xdmf")
        t, f = min(snaps, key=lambda s: abs(s[0] - a.time))
        with h5py.File(os.path.join(run, f), "r") as h:
            frames.append((label, t, h["position"][:, 0], h["position"][:, 1], h["pressure"][:], h["kind"][:]))
    pmax = a.pmax or max(float(p[k == 0].max()) for _, _, _, _, p, k in frames)
    fig, axes = plt.subplots(len(frames), 2, figsize=(12, 3.0 * len(frames)), squeeze=False,
                             gridspec_kw={"width_ratios": [2.2, 1]})
    sc = None
    for row, (label, t, x, y, p, kind) in enumerate(frames):
        fluid = kind == 0
        for col, ax in enumerate(axes[row]):
            small = col == 1
            ax.scatter(x[~fluid], y[~fluid], s=4 if small else 0.4, c="0.6", lw=0)
            sc = ax.scatter(x[fluid], y[fluid], s=6 if small else 0.8, c=p[fluid], cmap="jet", vmin=0, vmax=pmax,
                            lw=0)
            ax.set_aspect("equal")
            if small:
                ax.set_xlim(a.corner[0], a.corner[1])
                ax.set_ylim(a.corner[2], a.corner[3])
                ax.set_title(f"{label}: bottom-right corner")
            else:
                ax.set_xlim(float(x.min()), float(x.max()))
                ax.set_ylim(float(y.min()), min(float(y.max()), 1.0))
                ax.set_title(f"{label}, t = {t:.3f} s")
    fig.colorbar(sc, ax=axes, shrink=0.6, label="p [Pa]")
    fig.savefig(a.png, dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    main()
