#!/usr/bin/python3
"""Window means of every probe of dam-break runs, p* = p / (rho0 g H), over t* = t sqrt(g/H)
windows (H = 0.6 m), one row per probe and run: to compare two time schemes run for run.

usage: windows.py RUN_DIR [RUN_DIR ...]   (each with its probes.csv)"""
import csv
import math
import sys

H, G, RHO0 = 0.6, 9.81, 1000.0
WINDOWS = [(2.6, 2.8), (2.8, 3.0), (3.0, 3.5), (3.5, 4.0), (4.0, 4.5), (4.5, 5.5)]


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head, data = rows[0], [[float(x) for x in r] for r in rows[1:] if r]
    return head, data


def main(runs):
    tables = {}
    for run in runs:
        head, data = read(f"{run}/probes.csv")
        ts = [r[0] * math.sqrt(G / H) for r in data]
        for c, name in enumerate(head[1:], start=1):
            means = []
            for a, b in WINDOWS:
                vals = [r[c] / (RHO0 * G * H) for t, r in zip(ts, data) if a <= t < b]
                means.append(sum(vals) / len(vals) if vals else float("nan"))
            tables.setdefault(name, []).append((run, means))
    print("windows of t*: " + ", ".join(f"{a}-{b}" for a, b in WINDOWS))
    for name, rows in tables.items():
        for run, means in rows:
            print(f"{name:12s} {run:40s} " + " ".join(f"{m:7.3f}" for m in means))


if __name__ == "__main__":
    main(sys.argv[1:])
