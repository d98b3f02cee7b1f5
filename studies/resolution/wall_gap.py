#!/usr/bin/env python3
"""Why the pressure read along the right wall and the wall's load disagree after the surge
(issue 16, item 4: the ratio p dy / Fx_right of conservation.py).

usage: wall_gap.py RUN_DIR [RUN_DIR ...] [--tstar 3.5 5.5] [--ymax 0.3] [--left] [--each]

For each snapshot of the dam break (run with `--set wall_loads=true`, no KGC) in the window, from
the snapshot's own particles, over the right wall below ymax (where the fluid touches it):
- p dy: the pressure the probes read at x = L (Shepard mean of the fluid's p within 2h),
  integrated over y in bins of dx: as wall_loads.csv's p_dy_right, below ymax;
- F: the horizontal force of the fluid's pressure on the right wall's particles (x > L), the pair
  sum of eq 6's pressure term, m_i m_j (p_i / rho_i^2 + p_j / rho_j^2) F(r) x_ij, with the wall
  particles' own p (viscous terms and generalized_wall's contact spring left out);
- F_geom: the same sum with p_i and p_j both replaced by the probe's pressure at the fluid
  particle's height: what the wall would carry if both sides held the pressure the probes read.
  p dy / F_geom measures the geometry of the pairs (a gap between the fluid and the wall, the
  particles' disorder); F_geom / F the pressure the walls' particles hold against the fluid's;
- gap: L - the largest x of the fluid in each bin of dx (dx / 2 at rest), its mean over the bins.
Prints one row per run: window means of each.
"""
import argparse
import glob
import math
import os
import tomllib

import h5py
import numpy as np
from scipy.spatial import cKDTree

G = 9.81


def wendland_F(r, h):
    """(dW/dr) / r of the 2D Wendland C2 kernel, support 2h."""
    q = r / h
    s = np.clip(1 - 0.5 * q, 0, None)
    return -5 * (7 / (4 * math.pi * h * h)) / (h * h) * s ** 3


def wendland_W(r, h):
    q = r / h
    s = np.clip(1 - 0.5 * q, 0, None)
    return (7 / (4 * math.pi * h * h)) * s ** 4 * (2 * q + 1)


def analyse(run, tstar, ymax, left=False):
    case = tomllib.load(open(os.path.join(run, "case.toml"), "rb"))
    dx, h = case["dx"], case["dx"] * case["h_over_dx"]
    if case.get("kernel") != "wendland_c2":
        raise SystemExit(f"{run}: kernel {case.get('kernel')} (this script has Wendland C2 only)")
    L, H = case["tank"]["length"], case["column"]["height"]
    ts = math.sqrt(G / H)
    rows = []
    for path in sorted(glob.glob(os.path.join(run, "snapshots", "*.h5"))):
        with h5py.File(path, "r") as f:
            t = float(f.attrs["time"])
            if not (tstar[0] <= t * ts <= tstar[1]):
                continue
            x = f["position"][:, :2].copy()
            if left:  # the left wall, mirrored onto x = L
                x[:, 0] = L - x[:, 0]
            p, rho, m, kind = f["pressure"][:], f["density"][:], f["mass"][:], f["kind"][:]
        fluid = kind == 0
        xf, pf = x[fluid], p[fluid]
        tree_f = cKDTree(xf)
        ys = np.arange(dx / 2, ymax, dx)

        def probe(points):
            out = np.zeros(len(points))
            for k, nb in enumerate(tree_f.query_ball_point(points, 2 * h)):
                if not nb:
                    continue
                w = wendland_W(np.linalg.norm(xf[nb] - points[k], axis=1), h)
                out[k] = np.dot(w, pf[nb]) / w.sum() if w.sum() > 0 else 0
            return out

        p_wall_line = probe(np.column_stack([np.full_like(ys, L), ys]))
        pdy = p_wall_line.sum() * dx
        # The pairs fluid i - right-wall particle j (x_j > L, y_j < ymax + 2h).
        wall = (~fluid) & (x[:, 0] > L) & (x[:, 1] < ymax + 2 * h) & (x[:, 1] > -2 * h)
        iw = np.nonzero(wall)[0]
        ifl = np.nonzero(fluid & (x[:, 0] > L - 2 * h) & (x[:, 1] < ymax))[0]
        F = Fg = 0.0
        if len(iw) and len(ifl):
            tree_w = cKDTree(x[iw])
            # The probe's pressure at each fluid particle's height (nearest bin).
            pb = p_wall_line[np.clip(((x[ifl, 1]) / dx).astype(int), 0, len(ys) - 1)]
            for a, nb in zip(ifl, tree_w.query_ball_point(x[ifl], 2 * h)):
                if not nb:
                    continue
                j = iw[nb]
                xij = x[a] - x[j]
                r = np.linalg.norm(xij, axis=1)
                Fr = wendland_F(r, h)
                # Force on the fluid particle a from the wall, x part; the wall carries minus it.
                coef = m[a] * m[j] * (p[a] / rho[a] ** 2 + p[j] / rho[j] ** 2)
                F -= np.sum(-coef * Fr * xij[:, 0])
                pa = pb[np.searchsorted(ifl, a)]
                coef_g = m[a] * m[j] * (pa / rho[a] ** 2 + pa / rho[j] ** 2)
                Fg -= np.sum(-coef_g * Fr * xij[:, 0])
        # Gap: per bin of dx in y holding fluid within 2h of the wall.
        near = fluid & (x[:, 0] > L - 2 * h) & (x[:, 1] < ymax)
        gaps = []
        for y0 in ys:
            sel = near & (x[:, 1] >= y0 - dx / 2) & (x[:, 1] < y0 + dx / 2)
            if sel.any():
                gaps.append(L - x[sel, 0].max())
        rows.append((t * ts, pdy, F, Fg, np.mean(gaps) / dx if gaps else float("nan")))
    return dx, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--tstar", nargs=2, type=float, default=[3.5, 5.5])
    ap.add_argument("--ymax", type=float, default=0.3)
    ap.add_argument("--each", action="store_true", help="a row per snapshot too")
    ap.add_argument("--left", action="store_true", help="the left wall (x = 0) instead of the right one")
    a = ap.parse_args()
    print(f"| run | snapshots (t* {a.tstar[0]}-{a.tstar[1]}) | p dy [N/m] | F [N/m] | F_geom [N/m] | "
          f"p dy / F | p dy / F_geom | F_geom / F | gap [dx] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for run in a.runs:
        dx, rows = analyse(run, a.tstar, a.ymax, a.left)
        if not rows:
            continue
        if a.each:
            for r in rows:
                print(f"| {os.path.basename(os.path.normpath(run))} t* {r[0]:.2f} | 1 | {r[1]:.0f} | {r[2]:.0f} | "
                      f"{r[3]:.0f} | {r[1] / r[2]:.2f} | {r[1] / r[3]:.2f} | {r[3] / r[2]:.2f} | {r[4]:.2f} |")
        pdy, F, Fg, gap = (np.mean([r[k] for r in rows]) for k in (1, 2, 3, 4))
        print(f"| {os.path.basename(os.path.normpath(run))} | {len(rows)} | {pdy:.0f} | {F:.0f} | {Fg:.0f} | "
              f"{pdy / F:.2f} | {pdy / Fg:.2f} | {Fg / F:.2f} | {gap:.2f} |")


if __name__ == "__main__":
    main()
