#!/usr/bin/env python3
"""Still water over a long run (the reliability issue's 20 s check), one line per run:

usage: long_run.py RUN_DIR [RUN_DIR ...]

- ever inside: summary.toml's fluid_ever_inside (distinct fluid particles inside a wall at any step);
- bottom pressure error: probes.csv's `bottom` (1.5 dx above the floor's centre) averaged over the
  last 0.5 s, relative to rho0 g (H - 1.5 dx), with H = water.depth, dx, rho0 and g from case.toml;
- the same over t = 1.5-2 s, for comparison with the 2 s test;
- floor load error: walls.csv's `floor_pressure` (the fluid's vertical force on the middle half of
  the floor over its length) averaged over the last 0.5 s, relative to rho0 g H; "-" for runs
  written before that column existed;
- kinetic energy (energy.csv): its largest value and the time of it, the mean over 1-2 s and over
  the last 2 s; "decaying" when the last mean is below the 1-2 s mean.
"""
import os
import sys
import tomllib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from sph_data import read_csv  # noqa: E402


def mean_between(t, y, a, b):
    v = [yy for tt, yy in zip(t, y) if a <= tt <= b]
    return sum(v) / len(v)


def main():
    print("| run | boundary | kgc | end [s] | ever inside | bottom error 1.5-2 s | bottom error, last 0.5 s | KE max [J/m] (t) | floor load error, last 0.5 s | KE mean 1-2 s | KE mean, last 2 s | decaying |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for run in sys.argv[1:]:
        with open(os.path.join(run, "case.toml"), "rb") as f:
            case = tomllib.load(f)
        with open(os.path.join(run, "summary.toml"), "rb") as f:
            summary = tomllib.load(f)
        dx, H, rho0 = case["dx"], case["water"]["depth"], case["rho0"]
        g = -case["gravity"][1]
        expected = rho0 * g * (H - 1.5 * dx)
        p = read_csv(os.path.join(run, "probes.csv"))
        e = read_csv(os.path.join(run, "energy.csv"))
        end = p["t"][-1]
        early = (mean_between(p["t"], p["bottom"], 1.5, 2.0) - expected) / expected
        late = (mean_between(p["t"], p["bottom"], end - 0.5, end) - expected) / expected
        w = read_csv(os.path.join(run, "walls.csv"))
        floor = "-"
        if "floor_pressure" in w:
            weight = rho0 * g * H
            floor = f"{100 * (mean_between(w['t'], w['floor_pressure'], end - 0.5, end) - weight) / weight:+.2f}%"
        ke = e["kinetic_energy"]
        kmax = max(ke)
        tmax = e["t"][ke.index(kmax)]
        k12 = mean_between(e["t"], ke, 1.0, 2.0)
        klast = mean_between(e["t"], ke, end - 2.0, end)
        print(f"| {os.path.basename(run)} | {case['boundary']} | {str(case['kgc']).lower()} | {end:.1f} | "
              f"{summary['fluid_ever_inside']} | {100 * early:+.2f}% | {100 * late:+.2f}% | {kmax:.3g} ({tmax:.2f}) | "
              f"{floor} | {k12:.3g} | {klast:.3g} | {'yes' if klast < k12 else 'no'} |")


if __name__ == "__main__":
    main()
