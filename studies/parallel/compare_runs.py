#!/usr/bin/python3
"""Two runs' output folders side by side (issue 15: does a change keep the results bit for bit,
and where it does not, by how much do they move):

  compare_runs.py A_DIR B_DIR
      every csv file of A also in B: "same" when the bytes are equal, else each column's largest
      |difference|; checkpoint.h5: the arrays that differ (h5py; /usr/bin/python3 has it)
  compare_runs.py --samples PROBE T0 T1 DIR [DIR ...]
      a dam-break probe's samples of p* = p / (rho0 g H) over t* = t sqrt(g/H) in [T0, T1)
      (H = 0.6 m, as windows.py): their count, mean, smallest and largest, per run"""
import csv
import math
import os
import sys


def rows(path):
    with open(path) as f:
        r = list(csv.reader(f))
    return r[0], [[float(x) for x in row] for row in r[1:] if row]


def compare(a, b):
    for name in sorted(os.listdir(a)):
        pa, pb = os.path.join(a, name), os.path.join(b, name)
        if not name.endswith(".csv") or not os.path.exists(pb):
            continue
        if open(pa, "rb").read() == open(pb, "rb").read():
            print(f"{name}: same")
            continue
        head, ra = rows(pa)
        _, rb = rows(pb)
        if len(ra) != len(rb):
            print(f"{name}: {len(ra)} rows against {len(rb)}")
            continue
        worst = [max((abs(x[c] - y[c]) for x, y in zip(ra, rb)), default=0.0) for c in range(len(head))]
        print(f"{name}: largest |difference| " + ", ".join(f"{h} {w:.3g}" for h, w in zip(head, worst)))
    ca, cb = os.path.join(a, "checkpoint.h5"), os.path.join(b, "checkpoint.h5")
    if os.path.exists(ca) and os.path.exists(cb):
        import h5py
        import numpy as np

        def arrays(path):
            out = {}
            with h5py.File(path) as f:
                f.visititems(lambda n, o: out.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
            return out

        xa, xb = arrays(ca), arrays(cb)
        differ = [k for k in xa if k not in xb or not np.array_equal(xa[k], xb[k])]
        print(f"checkpoint.h5: {len(xa)} arrays, differing: {differ if differ else 'none'}")


def samples(probe, t0, t1, runs):
    H, G, RHO0 = 0.6, 9.81, 1000.0
    for run in runs:
        head, data = rows(os.path.join(run, "probes.csv"))
        c = head.index(probe)
        p = [r[c] / (RHO0 * G * H) for r in data if t0 <= r[0] * math.sqrt(G / H) < t1]
        if not p:
            print(f"{run}: no samples")
            continue
        print(f"{run}: {len(p)} samples, mean {sum(p) / len(p):.5f}, min {min(p):.4f}, max {max(p):.4f}")


if __name__ == "__main__":
    if len(sys.argv) >= 6 and sys.argv[1] == "--samples":
        samples(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5:])
    elif len(sys.argv) == 3:
        compare(sys.argv[1], sys.argv[2])
    else:
        sys.exit(__doc__)
