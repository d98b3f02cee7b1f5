#!/usr/bin/env python3
"""One-second means of the fluid's kinetic energy of still_water runs (energy.csv).

usage: ke_means.py RUN_DIR [RUN_DIR ...] [--at 1,2,4,6,8,10,12,14,16,18,20]

For each time T in --at: the mean KE [J/m] over the samples with T - 1 <= t < T. Used in
studies/still_water/results.md for the 20 s runs.
"""
import argparse
import csv
import os


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--at", default="1,2,4,6,8,10,12,14,16,18,20")
    a = ap.parse_args()
    at = [float(v) for v in a.at.split(",")]
    print("| run | " + " | ".join(f"{t:g} s" for t in at) + " |")
    print("|---" * (len(at) + 1) + "|")
    for run in a.runs:
        with open(os.path.join(run, "energy.csv")) as f:
            rows = list(csv.DictReader(f))
        key = next(k for k in rows[0] if "kin" in k.lower())
        cells = []
        for t in at:
            v = [float(r[key]) for r in rows if t - 1 <= float(r["t"]) < t]
            cells.append(f"{sum(v) / len(v):.1e}" if v else "-")
        print(f"| {os.path.basename(run.rstrip('/'))} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
