#!/usr/bin/env python3
"""Two output folders of one case (tests/mpi/app_runs.sh): the same rows in every CSV file both
have (probes.csv within TOL_PA pascal, the others within TOL_REL of each column's largest value),
and final checkpoints (where the runs write them) whose particles agree by id within TOL_M in
position.

    compare_runs.py A B [--skip-kind K]

--skip-kind K leaves the checkpoint's particles of kind K (sph::Kind: 2 ghost) out of the
comparison: ghost_mirror's slots, which each rank hands to the fluid it holds and of which rank
0's are written, sit where their images are on each run (docs/parallel.md).

Why these bounds: the runs differ only in the order each particle's neighbours are summed (a
rank holds its halo in another order than one process holds the whole), so they part at round-off,
about 1e-16 of a value, which the flow amplifies after the impact. The dam break at dx = 0.04 m
to 1.0 s parts by 1e-5 Pa on a 35 kPa peak, its front by 4e-12 m. A halo that missed a neighbour, or a particle sent to
the wrong rank, changes a probe by pascals and a position by a fraction of dx within a few steps.
"""
import glob
import os
import sys

import h5py
import numpy as np

TOL_PA = 0.01
TOL_M = 1e-7
TOL_REL = 1e-7


def table(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def main(a, b, skip_kind=None):
    ok = True
    for path in sorted(glob.glob(f"{a}/*.csv")):
        name = os.path.basename(path)
        if not os.path.exists(f"{b}/{name}"):
            continue
        ha, ta = table(path)
        hb, tb = table(f"{b}/{name}")
        if ha != hb or ta.shape != tb.shape:
            print(f"{name}: {ta.shape} against {tb.shape} rows and columns")
            ok = False
            continue
        if not ta.size:
            continue
        d = np.abs(ta - tb).max(axis=0)
        # Pressures to TOL_PA; every other column (lengths, velocities, forces, counts) to
        # TOL_REL of its largest magnitude (or exactly where it is 0).
        bound = np.full(len(ha), TOL_PA) if name == "probes.csv" else TOL_REL * np.abs(ta).max(axis=0)
        ratio = np.where(bound > 0, d / np.where(bound > 0, bound, 1), np.where(d > 0, np.inf, 0))
        worst = int(np.argmax(ratio))
        print(f"{name}: {len(ta)} rows, largest difference {d[worst]:.3e} in '{ha[worst]}' (bound {bound[worst]:.3e})")
        ok &= bool((d <= bound).all())
    if not os.path.exists(f"{a}/checkpoint.h5") and not os.path.exists(f"{b}/checkpoint.h5"):
        return 0 if ok else 1  # a program of one's own that writes no checkpoint
    with h5py.File(f"{a}/checkpoint.h5") as fa, h5py.File(f"{b}/checkpoint.h5") as fb:
        ia, ib = fa["id"][:], fb["id"][:]
        xa, xb = fa["x"][:], fb["x"][:]
        if len(ia) != len(ib):
            print(f"checkpoint: {len(ia)} against {len(ib)} particles")
            return 1
        ka, kb = fa["kind"][:], fb["kind"][:]
        xa, xb = xa[np.argsort(ia)], xb[np.argsort(ib)]
        ka, kb = ka[np.argsort(ia)], kb[np.argsort(ib)]
        keep = np.ones(len(ia), dtype=bool) if skip_kind is None else (ka != skip_kind) & (kb != skip_kind)
        d = np.abs(xa[keep] - xb[keep]).max()
        left = "" if skip_kind is None else f" ({int((~keep).sum())} of kind {skip_kind} left out)"
        print(f"checkpoint: {int(keep.sum())} particles{left}, largest position difference {d:.3e} m (bound {TOL_M} m)")
        ok &= bool(d <= TOL_M)
    return 0 if ok else 1


if __name__ == "__main__":
    skip = [int(arg.split("=", 1)[1]) for arg in sys.argv[3:] if arg.startswith("--skip-kind=")]
    sys.exit(main(sys.argv[1], sys.argv[2], skip[0] if skip else None))
