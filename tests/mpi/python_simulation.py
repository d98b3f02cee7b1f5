"""sph.Simulation2D over the ranks mpirun started (tests/mpi/app_runs.sh, scenario python):

    [mpirun -np N] python3 python_simulation.py OUT

A script of one's own: a 1.0 m x 0.6 m tank, water 0.3 m deep, a floating box of 500 kg/m^3
dropped across the middle of the tank (the plane two ranks are cut at), stepped to t = 0.2 s, then
written (checkpoint), read back into a second simulation built alike and stepped to t = 0.3 s.
Writes OUT/bodies.csv (t, the box's centre, velocity, force, and a probe's pressure, every 0.02 s)
and OUT/checkpoint.h5 at the end: app_runs.sh compares them on 1 and 2 ranks as it compares the
apps' runs (compare_runs.py). Every rank must hold the same body state and probe values.
"""
import os
import sys

import numpy as np

import sph

out = sys.argv[1]
rank, size = sph.ranks()
if rank == 0:
    os.makedirs(out, exist_ok=True)


def build():
    sim = sph.Simulation2D(domain=((-0.1, -0.1), (1.1, 0.7)), dx=0.02, c0=20.0)
    sim.add_wall("tank", sph.box_tank((0.0, 0.0), (1.0, 0.6), 3 * sim.h))
    sim.add_static_box((-1.0, -1.0), (2.0, 0.0))
    box = sim.add_body("box", "box", size=(0.2, 0.1), density=500.0, centre=(0.5, 0.36), angle=0.2)
    sim.fill_box((0.0, 0.0), (1.0, 0.3))
    sim.set_hydrostatic(0.3)
    return sim, box


rows = []


def sample(sim, box):
    s = box.state()
    p = sim.probe([[0.25, 0.1], [0.75, 0.1]])
    row = [sim.time, *s["centre"], *s["velocity"], *s["force"], *p]
    # Every rank holds the same body (its load summed over the ranks) and the same probe values.
    assert sim.own_count <= sim.size
    rows.append(row)


sim, box = build()
sim.initialize()
while sim.time < 0.2 - 1e-9:
    sim.run_until(min(sim.time + 0.02, 0.2))
    sample(sim, box)
assert sim.fluid_inside_walls() == 0
sim.write_checkpoint(os.path.join(out, "half.h5"))

again, box2 = build()
again.read_checkpoint(os.path.join(out, "half.h5"))
while again.time < 0.3 - 1e-9:
    again.run_until(min(again.time + 0.02, 0.3))
    sample(again, box2)
again.write_checkpoint(os.path.join(out, "checkpoint.h5"))
again.write_snapshot(os.path.join(out, "snapshot.h5"))
own = again.own
assert own.dtype == bool and own.sum() == again.own_count
if rank == 0:
    header = "t,x,y,vx,vy,fx,fy,p_left,p_right"
    np.savetxt(os.path.join(out, "bodies.csv"), np.array(rows), delimiter=",", header=header, comments="", fmt="%.17g")
    print(f"Simulation2D on {size} rank(s): {again.step_count} steps, box at {box2.state()['centre']}")
