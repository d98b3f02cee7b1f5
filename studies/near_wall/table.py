#!/usr/bin/env python3
"""One row per dam_break run: crossings, where it stopped, P1 at 0.16 m against De Courcy et al.
2024 window by window, and the low-wall probes' means after the surge.

usage: table.py RUN_DIR [RUN_DIR ...] [--H 0.6]
- ever inside: summary.toml's fluid_ever_inside (distinct fluid particles found inside a wall at
  any step), or "stopped at t* = ..." for a run that did not finish (its rc file);
- P1 windows: mean p* over t* 2.6-2.8, 2.8-3.0, 3.0-3.5, 3.5-4.5, 4.5-5.5, and their RMS
  difference from the same windows of De Courcy et al.'s H/dx = 400 curve (data/experiments);
- low wall: mean p* over t* 3.5-5.5 of the probes W6, W30, W60, P1_buchner (6, 30, 60, 120 mm)
  and P1 (160 mm), and whether they fall toward the floor (a pressure consistent with the water
  above grows toward the floor).
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from sph_data import DATA, G, RHO, read_csv, window_means  # noqa: E402

WINDOWS = [(2.6, 2.8), (2.8, 3.0), (3.0, 3.5), (3.5, 4.5), (4.5, 5.5)]
LOW = ["W6", "W30", "W60", "P1_buchner", "P1"]


def summary(run):
    path = os.path.join(run, "summary.toml")
    if not os.path.exists(path):
        return None
    out = {}
    for line in open(path):
        if "=" in line and not line.startswith("#"):
            k, v = line.split("=", 1)
            out[k.strip()] = v.strip()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--H", type=float, default=0.6)
    a = ap.parse_args()
    scale, tscale = RHO * G * a.H, math.sqrt(G / a.H)
    dc = read_csv(os.path.join(DATA, "damb_decourcy2024_dsph_h400_y160mm.csv"))
    ref = window_means(dc["t_star"], dc["p_star"], WINDOWS)
    print("| run | ever inside | " + " | ".join(f"P1 {lo}-{hi}" for lo, hi in WINDOWS) + " | RMS vs De Courcy | "
          + " | ".join(f"{c} 3.5-5.5" for c in LOW) + " | falls toward floor |")
    print("|---" * (len(WINDOWS) + len(LOW) + 4) + "|")
    print("| De Courcy et al. 2024, H/dx = 400 | - | " + " | ".join(f"{v:.3f}" for v in ref) + " | - |"
          + " - |" * len(LOW) + " - |")
    for run in a.runs:
        p = read_csv(os.path.join(run, "probes.csv"))
        ts = [t * tscale for t in p["t"]]
        s = summary(run)
        inside = s.get("fluid_ever_inside", "?") if s else f"stopped at t* = {ts[-1]:.2f}"
        means = window_means(ts, [x / scale for x in p["P1"]], WINDOWS)
        got = [(m, r) for m, r in zip(means, ref) if m is not None]
        rms = math.sqrt(sum((m - r) ** 2 for m, r in got) / len(got)) if got else None
        low = [window_means(ts, [x / scale for x in p[c]], [(3.5, 5.5)])[0] if c in p else None for c in LOW]
        vals = [v for v in low if v is not None]
        falls = any(vals[k] < vals[k + 1] - 0.01 for k in range(len(vals) - 1)) if len(vals) == len(LOW) else None
        fmt = lambda v: "-" if v is None else f"{v:.3f}"  # noqa: E731
        print(f"| {os.path.basename(os.path.normpath(run))} | {inside} | " + " | ".join(fmt(m) for m in means)
              + f" | {fmt(rms)} | " + " | ".join(fmt(v) for v in low) + f" | {'-' if falls is None else ('yes' if falls else 'no')} |")


if __name__ == "__main__":
    main()
