#!/usr/bin/env python3
"""Still water's validation table: one row per still_water run.

usage: table.py RUN_DIR [RUN_DIR ...]
For each run (case.toml, summary.toml, probes.csv, walls.csv, energy.csv):
- the bottom probe's mean pressure over the run's second half, divided by the hydrostatic
  pressure rho0 g (H - y) at the depth it reads (probe_offset dx above the floor: probes.csv);
- the floor's load per metre divided by the water's weight per metre of floor, rho0 g H (walls.csv,
  floor_pressure), mean over the second half: whether the walls carry the water they hold;
- the RMS of the bottom probe about its mean over the second half, divided by rho0 g H: the
  acoustic ringing left;
- the kinetic energy per unit mass at the end, as a speed sqrt(2 KE / M) [m/s] (energy.csv);
- the fluid particles ever inside a wall (summary.toml), the steps and the wall time.
"""
import csv
import math
import os
import sys
import tomllib


def columns(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def second_half(c, key):
    t_end = c["t"][-1]
    return [v for t, v in zip(c["t"], c[key]) if t >= t_end / 2]


def main():
    runs = sys.argv[1:]
    if not runs:
        sys.exit(__doc__)
    print("| boundary | dx [m] | end [s] | bottom probe / rho0 g (H - y) | floor load / rho0 g H | "
          "probe ringing / rho0 g H | speed at end [m/s] | ever inside | steps | wall [s] (threads) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for run in runs:
        with open(os.path.join(run, "case.toml"), "rb") as f:
            case = tomllib.load(f)
        if not os.path.exists(os.path.join(run, "summary.toml")):
            print(f"| {case['boundary']} | {case['dx']:g} | stopped (exit code "
                  f"{open(os.path.join(run, 'rc')).read().strip()}) | | | | | | | |")
            continue
        with open(os.path.join(run, "summary.toml"), "rb") as f:
            summ = tomllib.load(f)
        rho, g = case["rho0"], -case["gravity"][1]
        H, dx = case["water"]["depth"], case["dx"]
        y = case["probe_offset"] * dx
        probes, walls = columns(os.path.join(run, "probes.csv")), columns(os.path.join(run, "walls.csv"))
        p = second_half(probes, "bottom")
        mean = sum(p) / len(p)
        ring = math.sqrt(sum((v - mean) ** 2 for v in p) / len(p))
        floor = second_half(walls, "floor_pressure")
        energy = columns(os.path.join(run, "energy.csv"))
        mass = rho * H * case["tank"]["length"]
        speed = math.sqrt(2 * energy["kinetic_energy"][-1] / mass)
        print(f"| {case['boundary']} | {dx:g} | {summ['end_time']:.2f} | {mean / (rho * g * (H - y)):.4f} | "
              f"{sum(floor) / len(floor) / (rho * g * H):.4f} | {ring / (rho * g * H):.4f} | {speed:.2e} | "
              f"{summ['fluid_ever_inside']} | {summ['steps']} | {summ['wall_seconds']:.0f} ({summ['threads']}) |")


if __name__ == "__main__":
    main()
