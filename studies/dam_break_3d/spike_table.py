#!/usr/bin/env python3
"""The first impact's scatter over an ensemble of studies/dam_break_3d/spike_ensemble.sh.

usage: spike_table.py OUT

For each set and dx (folders OUT/<set>_<dx>_<viscosity>): P1's and P3's peaks of the 10 ms centred
running mean (kPa) over the ensemble's runs, as mean, min-max and the runs' values, and when P1's
comes. The experiment's: P1 10.2 kPa at 0.418 s, P3 6.45 at 0.459 s (convergence.py's measures).
"""
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convergence as cv  # noqa: E402


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/d3_spike"
    groups = {}
    for run in sorted(glob.glob(os.path.join(out, "*_*_*"))):
        if not os.path.exists(os.path.join(run, "summary.toml")):
            continue
        name, dx, mu = os.path.basename(run).rsplit("_", 2)
        p = cv.load(os.path.join(run, "probes.csv"))
        peaks = []
        for k in ("P1", "P3"):
            m = cv.running_mean(p["t"], p[k], cv.WINDOW)
            j = int(np.argmax(m))
            peaks.append((m[j] / 1e3, p["t"][j]))
        groups.setdefault((name, dx), []).append((float(mu), peaks))
    print("| set | dx [m] | runs | P1 peak [kPa]: mean (min-max) | P1 at [s] | P3 peak: mean (min-max) | the runs' P1 / P3 |")
    print("|---|---|---|---|---|---|---|")
    for (name, dx), runs in sorted(groups.items()):
        runs.sort()
        p1 = np.array([r[1][0][0] for r in runs])
        t1 = np.array([r[1][0][1] for r in runs])
        p3 = np.array([r[1][1][0] for r in runs])
        each = ", ".join(f"{a:.1f} / {b:.1f}" for a, b in zip(p1, p3))
        print(f"| {name} | {dx} | {len(runs)} | {p1.mean():.1f} ({p1.min():.1f}-{p1.max():.1f}) | "
              f"{t1.min():.3f}-{t1.max():.3f} | {p3.mean():.1f} ({p3.min():.1f}-{p3.max():.1f}) | {each} |")


if __name__ == "__main__":
    main()
