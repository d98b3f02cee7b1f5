#!/usr/bin/python3
"""Window means of every probe of dam-break runs, p* = p / (rho0 g H), over t* = t sqrt(g/H)
windows (H = 0.6 m), one row per probe and run: to compare two time schemes run for run.

usage: windows.py RUN_DIR [RUN_DIR ...]            (each with its probes.csv)
       windows.py A_DIR ... -- B_DIR ...            (two ensembles: per probe and window, each
                                                      ensemble's mean and range, the difference of the
                                                      means, and the difference over the larger range)"""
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


def window_means(run):
    head, data = read(f"{run}/probes.csv")
    ts = [r[0] * math.sqrt(G / H) for r in data]
    out = {}
    for c, name in enumerate(head[1:], start=1):
        out[name] = []
        for a, b in WINDOWS:
            vals = [r[c] / (RHO0 * G * H) for t, r in zip(ts, data) if a <= t < b]
            out[name].append(sum(vals) / len(vals) if vals else float("nan"))
    return out


def compare(a_runs, b_runs):
    A = [window_means(r) for r in a_runs]
    B = [window_means(r) for r in b_runs]
    print(f"A: {' '.join(a_runs)}\nB: {' '.join(b_runs)}")
    print("probe        window    mean A  range A   mean B  range B   B - A  |B-A|/range")
    worst = 0.0
    for name in A[0]:
        for w, (lo, hi) in enumerate(WINDOWS):
            a = [m[name][w] for m in A]
            b = [m[name][w] for m in B]
            if any(math.isnan(x) for x in a + b):
                continue
            ma, mb = sum(a) / len(a), sum(b) / len(b)
            ra, rb = max(a) - min(a), max(b) - min(b)
            ratio = abs(mb - ma) / max(ra, rb, 1e-12)
            worst = max(worst, ratio)
            print(f"{name:12s} {lo:.1f}-{hi:.1f}  {ma:7.3f}  {ra:7.3f}  {mb:7.3f}  {rb:7.3f}  {mb - ma:+7.3f}  {ratio:6.2f}")
    print(f"largest |B - A| over the larger range: {worst:.2f}")


if __name__ == "__main__":
    args = sys.argv[1:]
    if "--" in args:
        k = args.index("--")
        compare(args[:k], args[k + 1:])
    else:
        main(args)
