#!/usr/bin/env python3
"""The water entry case (apps/cases/water_entry_case.cpp) built from the library in Python.

    PYTHONPATH=build/python python3 examples/python/water_entry_library.py [--dx 0.01] [--end 0.26]
        [--csv penetration.csv]

The same tank, Bullet walls, cylinder and water as the case builds them, with the case's
default keys (c0 = 40 m/s, velocity Verlet, coupled_dynamic walls and body with the body preset),
stepped from Python and sampled every 5e-4 s as the case runner samples penetration.csv:
the same numbers as `water_entry --set dx=...` writes. A starting point for a body, a tank or a
sampling of your own.
"""

import argparse

import sph


def build(dx=0.005, length=2.0, depth=0.5, height=1.0, diameter=0.11, density=1000.0, velocity=2.955, x=1.0):
    """Returns (sim, cylinder, surface_to_centre): the case's geometry with its default keys."""
    r = diameter / 2
    keys = dict(dx=dx, c0=40, time_scheme="velocity_verlet", boundary="coupled_dynamic",
                **sph.body_treatment_options())  # the case's defaults of slip, repulsion, virtual_pressure
    margin = 3 * sph.Simulation2D(**keys).h  # the domain's margin, as the case's: 3 h
    sim = sph.Simulation2D(domain=((-margin, -margin), (length + margin, height + margin)), **keys)
    tank = sph.box_tank((0, 0), (length, height), 3 * sim.h)
    sim.add_wall("tank", tank)  # the `boundary` key's treatment
    t = 0.1  # the Bullet world's own walls, which the cylinder touches by contact
    sim.add_static_box((-t, -t), (length + t, 0))
    sim.add_static_box((-t, 0), (0, height))
    sim.add_static_box((length, 0), (length + t, height))
    sim.add_static_box((-t, height), (length + t, height + t))
    cylinder = sim.add_body("cylinder", "circle", radius=r, density=density, centre=(x, depth + r),
                            velocity=(0, -velocity))
    sim.fill_box((0, 0), (length, depth))
    sim.set_hydrostatic(depth)
    return sim, cylinder, depth + r


def run(sim, cylinder, surface_to_centre, end=0.26, interval=5e-4):
    """Steps to `end`; returns (t, depth) at t = 0 and at the first step at or after each
    k * interval, as the case runner samples."""
    sim.initialize()
    rows = [(sim.time, surface_to_centre - cylinder.centre[1])]
    k = 1
    while sim.time < end - 1e-12:
        sim.step()
        if sim.time >= k * interval - 1e-12:
            rows.append((sim.time, surface_to_centre - cylinder.centre[1]))
            while sim.time >= k * interval - 1e-12:
                k += 1
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dx", type=float, default=0.01)
    ap.add_argument("--end", type=float, default=0.26)
    ap.add_argument("--csv", default="penetration.csv")
    a = ap.parse_args()
    sim, cylinder, s2c = build(dx=a.dx)
    print(f"water entry: {sim.size} particles ({sim.fluid_count} fluid), dx = {a.dx:g} m, to t = {a.end:g} s")
    rows = run(sim, cylinder, s2c, a.end)
    with open(a.csv, "w") as f:
        f.write("t,depth\n")
        for t, d in rows:
            f.write(f"{t!r},{d!r}\n")
    print(f"depth at t = {rows[-1][0]:.4f} s: {rows[-1][1]:.4f} m; {a.csv}")


if __name__ == "__main__":
    main()
