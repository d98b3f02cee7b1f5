#!/usr/bin/env python3
"""When the 3D dam break's events happen, in runs and in the experiment (docs/dam_break_3d.md,
*The late collapse: the clock or the front?*).

    /usr/bin/python3 studies/dam_break_3d/events.py RUN [RUN ...] [--shift S]

For each run folder (heights.csv, probes.csv of apps/dam_break_3d) and for the experiment
(data/experiments/spheric_test2_kleefsman2005_exp.csv) it prints, as a Markdown table, the first
time that
  - H4, in the reservoir 0.646 m behind the column's front, has fallen 0.01, 0.02, 0.05 and 0.10 m
    below its first value: the column's own collapse, before any water has travelled;
  - H3 (0.50 m in front of the column), then H2 (1.00 m), read more than 0.01 m: the front;
  - P1, on the box's face (1.17 m in front of the column), reads more than 1 kPa: the impact.
and each run's lag behind the experiment, event by event. With --shift S the experiment's clock
is moved by S seconds (its times plus S) before the lags are taken, to compare with and without a
clock offset.
"""
import argparse
import math
import os

import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
EXPERIMENT = os.path.join(ROOT, "data", "experiments", "spheric_test2_kleefsman2005_exp.csv")


def load(path):
    """Header and rows of a CSV file whose comment lines start with '#'."""
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    header = [name.split("_")[0] for name in lines[0].strip().split(",")]
    return header, np.loadtxt(lines[1:], delimiter=",", ndmin=2)


def column(header, rows, name):
    return rows[:, header.index(name)]


def first(t, mask):
    """The first time the mask holds, NaN where it never does."""
    return float(t[np.argmax(mask)]) if mask.any() else math.nan


def events(heights, probes):
    """(label, time) of each event, from the heights' and the probes' (header, rows)."""
    hh, h = heights
    hp, p = probes
    th, tp = h[:, 0], p[:, 0]
    out = []
    h4 = column(hh, h, "H4")
    for drop in (0.01, 0.02, 0.05, 0.10):
        out.append((f"H4 {drop:.2f} m lower", first(th, h4 < h4[0] - drop)))
    for gauge in ("H3", "H2"):
        out.append((f"{gauge} wet (> 0.01 m)", first(th, column(hh, h, gauge) > 0.01)))
    out.append(("P1 > 1 kPa", first(tp, column(hp, p, "P1") > 1000)))
    return out


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("runs", nargs="+", help="run folders of apps/dam_break_3d")
    a.add_argument("--shift", type=float, default=0.0, help="seconds added to the experiment's times")
    o = a.parse_args()
    experiment = load(EXPERIMENT)
    reference = [(label, t + o.shift) for label, t in events(experiment, experiment)]
    runs = [(os.path.basename(os.path.normpath(r)), events(load(os.path.join(r, "heights.csv")),
                                                           load(os.path.join(r, "probes.csv"))))
            for r in o.runs]
    title = "experiment" + (f" (clock {o.shift:+.3f} s)" if o.shift else "")
    print("| event | " + title + " | " + " | ".join(f"{name}: t, lag" for name, _ in runs) + " |")
    print("|---|---|" + "---|" * len(runs))
    for k, (label, t_exp) in enumerate(reference):
        cells = []
        for _, ev in runs:
            t = ev[k][1]
            cells.append(f"{t:.3f}, {t - t_exp:+.3f}" if not math.isnan(t) else "-")
        print(f"| {label} | {t_exp:.3f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
