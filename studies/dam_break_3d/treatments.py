#!/usr/bin/env python3
"""The 3D dam break's walls side by side, from studies/dam_break_3d/treatments.sh.

usage: treatments.py RUN [RUN ...]

One row per run folder <label>_<dx> (sorted by label, then dx coarsest first), read to t = 2 s with the measures
of convergence.py: fluid particles ever inside a solid and when the first went in (walls.csv);
P1's and P3's peak of the 10 ms mean, their means over 0.5-1.0 s and P1's RMS against the
experiment; the four water heights' RMS; the front's arrival at H3. The experiment's row first.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convergence as cv  # noqa: E402


def first_inside(run):
    """The first sample time with a fluid particle inside a solid, '-' where none."""
    w = np.loadtxt(os.path.join(run, "walls.csv"), delimiter=",", skiprows=1, ndmin=2)  # t, inside_walls, inside_box
    hit = (w[:, 1] > 0) | (w[:, 2] > 0)
    return f"{float(w[np.argmax(hit), 0]):.3f}" if hit.any() else "-"


def main():
    runs = [r for r in sys.argv[1:] if os.path.exists(os.path.join(r, "summary.toml"))]
    if not runs:
        sys.exit("treatments.py: no finished run")
    # The label is the folder's name less its dx: a treatment or a variant of treatments.sh.
    label = lambda r: os.path.basename(os.path.normpath(r)).rsplit("_", 1)[0]  # noqa: E731
    runs.sort(key=lambda r: (label(r), -float(cv.keys(r, "case.toml")["dx"])))
    exp = cv.load(cv.EXPERIMENT)
    n = np.searchsorted(exp["t"], cv.END, side="right")
    exp = {k: v[:n] for k, v in exp.items()}
    emean = {k: cv.running_mean(exp["t"], exp[k], cv.WINDOW) for k in cv.PROBES}
    ref = {k: cv.measures(exp["t"], exp[k]) for k in cv.PROBES}
    h3 = lambda s: cv.first(s["t"], s["H3"] > 0.01)  # noqa: E731
    print("| boundary | dx [m] | ever inside (first at [s]) | P1 peak [kPa] at [s] | P1 mean 0.5-1.0 s | P1 RMS | "
          "P3 peak | P3 mean | H1 / H2 / H3 / H4 RMS [m] | H3 wet at [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    print(f"| experiment | - | - | {ref['P1']['peak'] / 1e3:.2f} at {ref['P1']['peak_t']:.3f} | "
          f"{ref['P1']['mean'] / 1e3:.2f} | - | {ref['P3']['peak'] / 1e3:.2f} | {ref['P3']['mean'] / 1e3:.2f} | - | "
          f"{h3(exp):.3f} |")
    for r in runs:
        c, s = cv.keys(r, "case.toml"), cv.keys(r, "summary.toml")
        d = cv.series(r)
        m = {k: cv.measures(d["t"], d[k], exp["t"], emean[k]) for k in cv.PROBES}
        heights = " / ".join(f"{m[k]['rms']:.3f}" for k in ("H1", "H2", "H3", "H4"))
        print(f"| {label(r)} | {c['dx']} | {s.get('fluid_ever_inside')} ({first_inside(r)}) | "
              f"{m['P1']['peak'] / 1e3:.2f} at {m['P1']['peak_t']:.3f} | {m['P1']['mean'] / 1e3:.2f} | "
              f"{m['P1']['rms'] / 1e3:.2f} | {m['P3']['peak'] / 1e3:.2f} | {m['P3']['mean'] / 1e3:.2f} | {heights} | "
              f"{h3(d):.3f} |")


if __name__ == "__main__":
    main()
