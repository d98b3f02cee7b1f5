#!/usr/bin/env python3
"""Our solver set up as TrixiParticles' dam-break validation run against that run's own reference.

usage: compare.py RUN_DIR [--png FILE]
RUN_DIR is a dam_break run of data/cases/dam_break_trixiparticles.toml. Prints, for each sensor
on the right wall (ours: W6, W30, W60, P1 at 6, 30, 60, 160 mm; TrixiParticles' P1-P4 at the same
heights, data/experiments/damb_trixiparticles_wcsph_h40_P*.csv), the mean p* over t* 2.4-2.6,
2.6-2.8, 2.8-3.0, 3.0-3.5, 3.5-4.5, 4.5-5.5 and the largest difference of the window means, then
the surge front's arrival at x/H = 3, 4, 5 (ours: front.csv, the largest x of fluid within 2 dx of
the floor; theirs: the largest x of any fluid particle). --png draws the four sensors.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from sph_data import DATA, G, RHO, read_csv, window_means  # noqa: E402

H = 0.6
WINDOWS = [(2.4, 2.6), (2.6, 2.8), (2.8, 3.0), (3.0, 3.5), (3.5, 4.5), (4.5, 5.5)]
SENSORS = [("W6", "P1", "6 mm"), ("W30", "P2", "30 mm"), ("W60", "P3", "60 mm"), ("P1", "P4", "160 mm")]


def means(ts, ps):
    return window_means(ts, ps, WINDOWS)


def arrival(ts, xs, at):
    for t, x in zip(ts, xs):
        if x >= at:
            return t
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--png")
    a = ap.parse_args()
    ts_scale = math.sqrt(G / H)
    p = read_csv(os.path.join(a.run, "probes.csv"))
    t_ours = [t * ts_scale for t in p["t"]]
    fmt = lambda v: "-" if v is None else f"{v:.3f}"  # noqa: E731
    print("| sensor | code | " + " | ".join(f"{lo}-{hi}" for lo, hi in WINDOWS) + " | largest difference |")
    print("|---" * (len(WINDOWS) + 3) + "|")
    curves = []
    for ours, theirs, height in SENSORS:
        ref = read_csv(os.path.join(DATA, f"damb_trixiparticles_wcsph_h40_{theirs}.csv"))
        m_ref = means(ref["time"], ref["p"])
        m_ours = means(t_ours, [x / (RHO * G * H) for x in p[ours]])
        diff = max(abs(x - y) for x, y in zip(m_ours, m_ref) if x is not None and y is not None)
        print(f"| {height} | TrixiParticles {theirs} | " + " | ".join(fmt(v) for v in m_ref) + " | |")
        print(f"| {height} | ours {ours} | " + " | ".join(fmt(v) for v in m_ours) + f" | {diff:.3f} |")
        curves.append((height, ref["time"], ref["p"], t_ours, [x / (RHO * G * H) for x in p[ours]]))
    f = read_csv(os.path.join(a.run, "front.csv"))
    ref = read_csv(os.path.join(DATA, "damb_trixiparticles_wcsph_h40_surge_front.csv"))
    t_f = [t * ts_scale for t in f["t"]]
    x_f = [x / H for x in f["x_front"]]
    print("\n| surge front at x/H | 3 | 4 | 5 |\n|---|---|---|---|")
    print("| TrixiParticles t* | " + " | ".join(fmt(arrival(ref["time"], ref["x"], at)) for at in (3, 4, 5)) + " |")
    print("| ours t* | " + " | ".join(fmt(arrival(t_f, x_f, at)) for at in (3, 4, 5)) + " |")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
        for ax, (height, tr, pr, to, po) in zip(axes.flat, curves):
            ax.plot(tr, pr, color="0.5", lw=1.2, label="TrixiParticles WCSPH, H/dx = 40")
            ax.plot(to, po, color="C0", lw=0.9, label="ours, same set-up (generalized_wall)")
            ax.set_title(f"right wall, sensor at {height}")
            ax.set_xlim(2, 6)
            ax.set_ylim(-0.3, 2.0)
            ax.set_ylabel("p / (rho g H)")
            ax.grid(alpha=0.3)
        for ax in axes[1]:
            ax.set_xlabel("t sqrt(g/H)")
        axes[0][0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
