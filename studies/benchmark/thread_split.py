#!/usr/bin/env python3
"""How a static split of the particles over threads shares out the fluid (issue 15).

usage: thread_split.py CHECKPOINT.h5 [--threads 2]
The particles of a checkpoint are in the order the run used (by cell, after its last reorder);
a static OpenMP split gives thread t the indices [n t / T, n (t + 1) / T). Prints the fluid
particles in each block: the fluid sums' share of work per thread under that split.
"""
import argparse

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    with h5py.File(a.checkpoint, "r") as f:
        fluid = np.array(f["kind"]) == 0  # sph::Kind::fluid
    n, T = len(fluid), a.threads
    print(f"{n} particles, {int(fluid.sum())} fluid")
    for t in range(T):
        lo, hi = n * t // T, n * (t + 1) // T
        print(f"thread {t}: particles {lo}-{hi - 1}, fluid {int(fluid[lo:hi].sum())}")


if __name__ == "__main__":
    main()
