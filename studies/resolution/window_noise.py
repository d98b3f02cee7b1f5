#!/usr/bin/env python3
"""P1's window means with their standard error, to tell a mean from a noisy reading.

usage: window_noise.py RUN_DIR [RUN_DIR ...] [--probe P1] [--windows 2.6:2.8,2.8:3.0] [--H 0.6]

For each run (a dam_break output folder with probes.csv) and each window of t* = t sqrt(g/H):
the mean of p* = p / (rho g H) over the probe's samples, its standard error from block means of
five samples (neighbouring samples are correlated), the number of samples and their standard
deviation. Used in studies/resolution/results.md, "The coupled treatment near the floor".
"""
import argparse
import csv
import math
import os
import statistics as st

G, RHO = 9.81, 1000.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--probe", default="P1")
    ap.add_argument("--windows", default="2.6:2.8,2.8:3.0")
    ap.add_argument("--H", type=float, default=0.6)
    a = ap.parse_args()
    windows = [tuple(float(v) for v in w.split(":")) for w in a.windows.split(",")]
    print("| run | " + " | ".join(f"t* {lo}-{hi}: mean +- s.e. (n, sd)" for lo, hi in windows) + " |")
    print("|---" * (len(windows) + 1) + "|")
    for run in a.runs:
        with open(os.path.join(run, "probes.csv")) as f:
            rows = list(csv.DictReader(f))
        cells = []
        for lo, hi in windows:
            v = [float(r[a.probe]) / (RHO * G * a.H) for r in rows
                 if lo <= float(r["t"]) * math.sqrt(G / a.H) < hi]
            blocks = [sum(v[i:i + 5]) / 5 for i in range(0, len(v) - 4, 5)]
            se = st.stdev(blocks) / math.sqrt(len(blocks)) if len(blocks) > 1 else float("nan")
            cells.append(f"{st.mean(v):+.3f} +- {se:.3f} ({len(v)}, {st.stdev(v):.2f})")
        print(f"| {os.path.basename(run.rstrip('/'))} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
