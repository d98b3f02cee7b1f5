#!/usr/bin/env python3
"""A box of your own floating in SPH water, from Python: the C++ example apps/examples/floating_box.cpp.

    PYTHONPATH=build/python python3 examples/python/floating_box.py [--density 500] [--dx 0.01] [--end 2.0]
        [--csv floating_box.csv] [--png floating_box.png]

A 0.2 m x 0.1 m box of the given density (kg/m^3), tilted by 0.2 rad, is released just above
still water 0.3 m deep in a 1.0 m x 0.6 m tank. The box is a Bullet rigid body coupled two-way
with the fluid (its particles laid by the coupled dynamic treatment with the options measured
best for bodies). Writes t, x, y, angle, fx, fy, torque every 0.01 s to the CSV file as the C++
example does (the same numbers, to the digits printed), prints the draught it settles at beside
Archimedes' and plots the box's centre height against Archimedes' (matplotlib).
"""

import argparse
import math

import sph

LENGTH, HEIGHT, DEPTH = 1.0, 0.6, 0.3  # tank and water [m]
WIDTH, TALL, ANGLE = 0.2, 0.1, 0.2  # the box [m, m, rad]


def build(density=500.0, dx=0.01):
    """The tank, the box and the water, as floating_box.cpp lays them; returns (sim, box)."""
    # The C++ example's sph::Settings<2> with c0 = 20 m/s: its kernel, no density diffusion and
    # the predictor-corrector (the keys' defaults are the cases': wendland_c2, fourtakas).
    sim = sph.Simulation2D(dx=dx, c0=20, kernel="cubic_spline", density_diffusion="none",
                           time_scheme="predictor_corrector")
    tank = sph.box_tank((0, 0), (LENGTH, HEIGHT), 3 * sim.h)
    sim.add_wall("tank", tank, "dynamic")
    # Released with its lowest corner dx above the surface.
    lowest = 0.5 * (WIDTH * math.sin(ANGLE) + TALL * math.cos(ANGLE))
    box = sim.add_body("box", "box", size=(WIDTH, TALL), density=density,
                       centre=(LENGTH / 2, DEPTH + lowest + dx), angle=ANGLE,
                       treatment="coupled_dynamic")  # options: sph.body_treatment_options()
    sim.fill_box((0, 0), (LENGTH, DEPTH))  # outside the tank's and the box's solids
    sim.set_hydrostatic(DEPTH)
    return sim, box


def archimedes_centre(sim, density):
    """The box's centre height floating flat: draught mass / (rho0 width), the surface raised by
    the submerged area over the tank's length."""
    mass = density * WIDTH * TALL
    submerged = mass / 1000
    water_area = sim.fluid_count * sim.dx * sim.dx
    surface = (water_area + submerged) / LENGTH
    return surface - submerged / WIDTH + TALL / 2


def run(sim, box, end=2.0, csv=None):
    """Steps to `end`, sampling every 0.01 s as floating_box.cpp does; returns the rows
    (t, x, y, angle, fx, fy, torque) and writes them to `csv` (printed as the C++ example does, %.12g)."""
    rows = []
    sim.initialize()
    t_next = 0.0
    while sim.time < end:
        sim.step()
        if sim.time >= t_next:
            t_next += 0.01
            s = box.state()
            rows.append((sim.time, s["centre"][0], s["centre"][1], s["angle"], s["force"][0], s["force"][1],
                         s["torque"]))
    if csv:
        with open(csv, "w") as f:
            f.write("t,x,y,angle,fx,fy,torque\n")
            for r in rows:
                f.write(",".join("%.12g" % v for v in r) + "\n")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--density", type=float, default=500.0, help="the box's density [kg/m^3]; below 1000 it floats")
    ap.add_argument("--dx", type=float, default=0.01, help="particle spacing [m]")
    ap.add_argument("--end", type=float, default=2.0, help="simulated time [s]")
    ap.add_argument("--csv", default="floating_box.csv", help="CSV file of t, x, y, angle, fx, fy, torque")
    ap.add_argument("--png", default="floating_box.png", help="figure of the centre height (empty: none)")
    a = ap.parse_args()

    sim, box = build(a.density, a.dx)
    print(f"floating_box: {sim.size} particles, box {a.density:g} kg/m^3, to t = {a.end:g} s")
    rows = run(sim, box, a.end, a.csv)
    settled = [r[2] for r in rows if r[0] > a.end - 0.5]
    expected = archimedes_centre(sim, a.density)
    mean = sum(settled) / len(settled)
    print(f"settled centre height over the last 0.5 s: {mean:.4f} m; Archimedes (floating flat): {expected:.4f} m; "
          f"difference {mean - expected:.4f} m = {(mean - expected) / a.dx:.2f} dx")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        t = [r[0] for r in rows]
        y = [r[2] for r in rows]
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.plot(t, y, label="SPH + Bullet")
        ax.axhline(expected, color="k", ls="--", label="Archimedes (floating flat)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("centre height [m]")
        ax.set_title(f"box of density {a.density:g} kg/m$^3$, dx = {a.dx:g} m")
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.png, dpi=120)
        print(f"figure: {a.png}")


if __name__ == "__main__":
    main()
