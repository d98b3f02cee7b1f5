#!/usr/bin/env python3
"""Mean P1 of dam_break runs over windows of t*, beside the experiment and two other codes.

usage: p1_windows.py [--H 0.6] RUN_DIR[@COLUMN] [RUN_DIR[@COLUMN] ...]
Prints a markdown table: one row each for Buchner's experiment, Marrone et al.'s delta-SPH at
H/dx = 40 (both as digitised in data/experiments), TrixiParticles' WCSPH reference run read at
y = 0.16 m (data/experiments, see its source line), and every run (probes.csv column COLUMN,
default P1): the mean of p* = p/(rho g H) over the samples with lo <= t* < hi of each window,
where t* = t sqrt(g/H). A window a series does not reach to its end prints "-".
This is how the ramp of P1 after impact is compared window by window
(studies/treatments/results.md, "An independent code read at the same height").
"""
import argparse
import math
import os

import sys

# The per-run figure scripts' shared helpers (apps/scripts).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from sph_data import DATA, G, RHO, read_csv, read_peer_p1, window_means

WINDOWS = [(2.6, 2.8), (2.8, 3.0), (3.0, 3.2), (3.2, 3.5), (3.5, 4.5), (4.5, 5.5)]


def formatted_means(ts, ps):
    return ["-" if m is None else f"{m:.3f}" for m in window_means(ts, ps, WINDOWS)]


def main():
    ap = argparse.ArgumentParser(description="Mean P1 of dam_break runs over windows of t*.")
    ap.add_argument("runs", nargs="*", help="RUN_DIR or RUN_DIR@COLUMN (probes.csv column, default P1)")
    ap.add_argument("--H", type=float, default=0.6, help="water column height [m]")
    a = ap.parse_args()
    H = a.H
    rows = []
    marrone = read_csv(os.path.join(DATA, "damb_marrone2011_dsph_P1_trixiparticles.csv"))
    rows.append(("experiment (Buchner 2002)", marrone["time"], marrone["exp"]))
    rows.append(("Marrone et al. 2011, H/dx = 40 (as digitised)", marrone["time"], marrone["h40"]))
    rows.append(("TrixiParticles WCSPH, H/dx = 40, at 0.16 m", *read_peer_p1()))
    for spec in a.runs:
        run, column = spec.split("@", 1) if "@" in spec else (spec, "P1")
        p = read_csv(os.path.join(run, "probes.csv"))
        label = os.path.basename(os.path.normpath(run)) + ("" if column == "P1" else f" @{column}")
        rows.append((label, [t * math.sqrt(G / H) for t in p["t"]], [x / (RHO * G * H) for x in p[column]]))
    print("| t* | " + " | ".join(f"{lo}-{hi}" for lo, hi in WINDOWS) + " |")
    print("|---|" + "---|" * len(WINDOWS))
    for label, ts, ps in rows:
        print(f"| {label} | " + " | ".join(formatted_means(ts, ps)) + " |")


if __name__ == "__main__":
    main()
