#!/usr/bin/env python3
"""Near-wall pressure of dam_break runs after the surge: is it consistent with the water above?

usage: near_wall.py RUN_DIR[=LABEL] [RUN_DIR[=LABEL] ...] [--tstar 3 4 5] [--H 0.6] [--wall 3.22]
                    [--dx 0.01] [--png FILE]
For each run and each t* (the snapshot nearest to t = t* sqrt(H/g)) prints
- the right wall's profile: p* = p/(rho g H), the mean over fluid particles within 2 dx of the wall
  and dx/2 of each height, and p* of the hydrostatic column under the fluid's top at the wall
  (the 95th percentile of the heights there, so splash does not count);
- the floor: the mean pressure of the top layer of wall particles (the virtual particles within
  dx below y = 0) over x bins, against rho g h_col, where h_col = (fluid particles in the bin) dx^2
  / (bin width) is the depth of the water column above the bin; the ratio of the two; and the
  lowest fluid particle of the bin (how close the fluid stays to the floor).
A wall pressure-consistent with the water above has a ratio near 1 where the flow is slow.
--png draws p*(y) at the right wall at each t*, one panel per time, every run a curve, with
TrixiParticles' H/dx = 400 sensors at 6, 30, 60 mm and De Courcy et al.'s at 160 mm (their means
over t* +- 0.1) as the converged reference.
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
from sph_data import DATA, read_csv

HEIGHTS = [0.006, 0.015, 0.03, 0.06, 0.1, 0.16]
BINS = [(0.3, 1.1), (1.1, 2.0), (2.0, 2.6), (2.6, 3.22)]


def load(path):
    with h5py.File(path, "r") as f:
        return {k: f[k][()] for k in ("position", "pressure", "kind")}


def analyse(run, tstar, H, wall, dx, g=9.81, rho=1000.0):
    snaps = snapshots(run)
    want = tstar * math.sqrt(H / g)
    t, name = min(snaps, key=lambda s: abs(s[0] - want))
    d = load(os.path.join(run, name))
    x, y = d["position"][:, 0], d["position"][:, 1]
    p, kind = d["pressure"], d["kind"]
    fluid = kind == 0
    scale = rho * g * H
    near = fluid & (x > wall - 2 * dx)
    top = np.percentile(y[near], 95) if near.any() else 0.0
    prof = []
    for h in HEIGHTS:
        sel = near & (np.abs(y - h) <= dx / 2)
        prof.append((p[sel].mean() / scale) if sel.any() else float("nan"))
    hydro = [max(top - h, 0) * rho * g / scale for h in HEIGHTS]
    floor = []
    layer = (~fluid) & (y < 0) & (y > -dx) & (x > 0) & (x < wall)
    for lo, hi in BINS:
        wsel = layer & (x >= lo) & (x < hi)
        fsel = fluid & (x >= lo) & (x < hi)
        hcol = fsel.sum() * dx * dx / (hi - lo)
        pw = p[wsel].mean() if wsel.any() else float("nan")
        ymin = y[fsel].min() if fsel.any() else float("nan")
        floor.append((lo, hi, pw, rho * g * hcol, pw / (rho * g * hcol) if hcol > 0 else float("nan"), ymin))
    return t, top, prof, hydro, floor


def profile(run, tstar, H, wall, dx, heights, g=9.81, rho=1000.0):
    """p* of the fluid within 2 dx of the wall in bands dx high centred on `heights`."""
    snaps = snapshots(run)
    t, name = min(snaps, key=lambda s: abs(s[0] - tstar * math.sqrt(H / g)))
    d = load(os.path.join(run, name))
    x, y, p, kind = d["position"][:, 0], d["position"][:, 1], d["pressure"], d["kind"]
    near = (kind == 0) & (x > wall - 2 * dx)
    out = []
    for h in heights:
        sel = near & (np.abs(y - h) <= dx / 2)
        out.append(p[sel].mean() / (rho * g * H) if sel.any() else float("nan"))
    return out


def reference_points(tstar):
    """(height, p*) of the converged references: mean over t* +- 0.1."""
    pts = []
    for name, h in [("damb_trixiparticles_wcsph_h400_P1.csv", 0.006), ("damb_trixiparticles_wcsph_h400_P2.csv", 0.03),
                    ("damb_trixiparticles_wcsph_h400_P3.csv", 0.06)]:
        r = read_csv(os.path.join(DATA, name))
        ys = [p for t, p in zip(r["time"], r["p"]) if abs(t - tstar) <= 0.1]
        pts.append((h, sum(ys) / len(ys)))
    r = read_csv(os.path.join(DATA, "damb_decourcy2024_dsph_h400_y160mm.csv"))
    ys = [p for t, p in zip(r["t_star"], r["p_star"]) if abs(t - tstar) <= 0.1]
    pts.append((0.16, sum(ys) / len(ys)))
    return pts


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--tstar", type=float, nargs="+", default=[3.0, 4.0, 5.0])
    ap.add_argument("--H", type=float, default=0.6)
    ap.add_argument("--wall", type=float, default=3.22)
    ap.add_argument("--dx", type=float, default=0.01)
    ap.add_argument("--png")
    a = ap.parse_args()
    labels = [r.split("=", 1)[1] if "=" in r else os.path.basename(os.path.normpath(r)) for r in a.runs]
    a.runs = [r.split("=", 1)[0] for r in a.runs]
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        heights = [a.dx * (k + 0.5) for k in range(int(0.3 / a.dx))]
        fig, axes = plt.subplots(1, len(a.tstar), figsize=(4 * len(a.tstar), 4.5), sharey=True)
        for ax, ts in zip(np.atleast_1d(axes), a.tstar):
            for run, label in zip(a.runs, labels):
                ax.plot(profile(run, ts, a.H, a.wall, a.dx, heights), heights, lw=1.2, label=label)
            pts = reference_points(ts)
            ax.plot([p for _, p in pts], [h for h, _ in pts], "ks", ms=6,
                    label="converged (TrixiParticles H/dx = 400; De Courcy at 0.16 m)")
            ax.set_title(f"right wall, t* = {ts:g}")
            ax.set_xlabel("p / (rho g H)")
            ax.set_xlim(-0.2, 2.0)
            ax.grid(alpha=0.3)
        np.atleast_1d(axes)[0].set_ylabel("height above the floor [m]")
        np.atleast_1d(axes)[0].legend(fontsize=7, loc="upper right")
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
    for run in a.runs:
        print(f"\n### {run}\n")
        print("| t* | fluid top at wall [m] | " + " | ".join(f"p* y={h * 1000:g} mm (hydro)" for h in HEIGHTS) + " |")
        print("|---" * (len(HEIGHTS) + 2) + "|")
        floors = []
        for ts in a.tstar:
            t, top, prof, hydro, floor = analyse(run, ts, a.H, a.wall, a.dx)
            tsn = t * math.sqrt(9.81 / a.H)
            print(f"| {tsn:.2f} | {top:.3f} | " + " | ".join(f"{v:.3f} ({w:.3f})" for v, w in zip(prof, hydro)) + " |")
            floors.append((tsn, floor))
        print("\n| t* | " + " | ".join(f"floor x {lo}-{hi}: p_wall / rho g h_col [kPa] (ratio, lowest fluid y mm)" for lo, hi, *_ in floors[0][1]) + " |")
        print("|---" * (len(BINS) + 1) + "|")
        for tsn, floor in floors:
            print(f"| {tsn:.2f} | " + " | ".join(f"{pw / 1000:.1f} / {ph / 1000:.1f} ({r:.2f}, {ym * 1000:.0f})" for _, _, pw, ph, r, ym in floor) + " |")


if __name__ == "__main__":
    main()
