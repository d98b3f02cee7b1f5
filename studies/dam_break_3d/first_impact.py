#!/usr/bin/env python3
"""The 3D dam break's first impact on the box: P1's and P3's 10 ms peaks, the early plateau and
the face's mean, against the experiment.

usage: first_impact.py RUN [RUN ...]

For each run folder (and the experiment, first): P1's and P3's peak of the 10 ms running mean
(convergence.py's), P1's arrival (its first sample above 1 kPa), P1's mean over the 50 ms after
that arrival (the plateau that follows the spike) and over 0.5-1.0 s. Runs shorter than 1.0 s
are refused.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convergence as cv  # noqa: E402

PLATEAU = 0.05  # [s] after the arrival


def row(t, p1, p3):
    m1, m3 = cv.running_mean(t, p1, cv.WINDOW), cv.running_mean(t, p3, cv.WINDOW)
    j1, j3 = int(np.argmax(m1)), int(np.argmax(m3))
    arrival = cv.first(t, p1 > 1e3)
    plateau = (t >= arrival) & (t <= arrival + PLATEAU)
    late = (t >= cv.MEAN[0]) & (t <= cv.MEAN[1])
    return (f"{m1[j1] / 1e3:.2f} at {t[j1]:.3f} | {m3[j3] / 1e3:.2f} at {t[j3]:.3f} | {arrival:.3f} | "
            f"{p1[plateau].mean() / 1e3:.2f} | {p1[late].mean() / 1e3:.2f}")


def main():
    runs = sys.argv[1:]
    if not runs:
        sys.exit(__doc__)
    exp = cv.load(cv.EXPERIMENT)
    print("| run | boundary | column | dx [m] | P1 peak [kPa] at [s] | P3 peak [kPa] at [s] | P1 > 1 kPa at [s] | "
          "P1 mean over the next 50 ms [kPa] | P1 mean 0.5-1.0 s [kPa] |")
    print("|---|---|---|---|---|---|---|---|---|")
    print(f"| experiment | - | - | - | {row(exp['t'], exp['P1'], exp['P3'])} |")
    for r in runs:
        c, d = cv.keys(r, "case.toml"), cv.series(r)
        if d["t"][-1] < cv.MEAN[1]:
            sys.exit(f"first_impact.py: {r} ends at {d['t'][-1]:.3f} s, before {cv.MEAN[1]} s")
        print(f"| `{r}` | {c.get('boundary')} | {c.get('fill', '?')} | {c['dx']} | {row(d['t'], d['P1'], d['P3'])} |")


if __name__ == "__main__":
    main()
