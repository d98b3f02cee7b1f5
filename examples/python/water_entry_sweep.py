#!/usr/bin/env python3
"""A sweep over the cylinder's density in the water entry: the penetration depth of each.

    PYTHONPATH=build/python python3 examples/python/water_entry_sweep.py [dx]   # dx default 0.01 m
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import sph

dx = float(sys.argv[1]) if len(sys.argv) > 1 else 0.01
fig, ax = plt.subplots(figsize=(6, 4))
for density in (500, 750, 1000, 1500):
    r = sph.run("water_entry", out=f"out/sweep/rho{density}", overwrite=True, dx=dx,
                **{"body.density": density, "output.figures": False})
    pen = r.penetration
    ax.plot(pen["t"], pen["depth"] / 0.11, label=f"{density} kg/m$^3$")
    print(f"{density} kg/m^3: depth {pen['depth'][-1]:.4f} m at t = {pen['t'][-1]:g} s, {r.summary['wall_seconds']:.1f} s")
ax.set(xlabel="t [s]", ylabel="depth / D", title=f"water entry, dx = {dx:g} m")
ax.legend()
fig.savefig("out/sweep/penetration.png", dpi=120)
print("out/sweep/penetration.png")
