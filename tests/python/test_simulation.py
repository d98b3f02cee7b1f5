"""The library from Python: Simulation2D/3D, walls, fluid, bodies, the particle fields."""
import math
import pathlib
import sys

import numpy as np
import pytest

import sph
from conftest import REPO, run_app

sys.path.insert(0, str(REPO / "examples" / "python"))
import floating_box  # noqa: E402  (the example a user copies)


def still_water(dx=0.05, **keys):
    sim = sph.Simulation2D(domain=((-0.5, -0.5), (1.5, 1.5)), dx=dx, **keys)
    tank = sph.box_tank((0, 0), (1.0, 1.0), 3 * sim.h)
    sim.add_wall("tank", tank, "dynamic")
    n = sim.fill_box((0, 0), (1.0, 0.5))
    sim.set_hydrostatic(0.5)
    return sim, n


def test_fields_shapes_dtypes_and_views():
    sim, n = still_water()
    assert n == 20 * 10 and sim.fluid_count == n
    N = sim.size
    assert sim.x.shape == (N, 2) and sim.x.dtype == np.float64
    assert sim.v.shape == (N, 2) and sim.v.dtype == np.float64
    for name in ("rho", "p", "m"):
        assert getattr(sim, name).shape == (N,) and getattr(sim, name).dtype == np.float64
    assert sim.kind.dtype == np.uint8 and sim.body.dtype == np.int32 and sim.id.dtype == np.uint32
    assert sorted(sim.id.tolist()) == list(range(N))
    fluid = sim.kind == 0
    assert np.all(sim.body[fluid] == -1) and np.all(sim.body[~fluid] == 0)
    # Hydrostatic: p = rho0 g (H - y) in the fluid.
    np.testing.assert_allclose(sim.p[fluid], 1000 * 9.81 * (0.5 - sim.x[fluid, 1]), rtol=1e-12)
    # A view, not a copy: what is written shows in the simulation.
    v = sim.v
    v[fluid, 0] = 0.25
    assert np.all(sim.v[fluid, 0] == 0.25)
    assert np.shares_memory(sim.x, sim.x)
    copies = sim.fields()
    assert not np.shares_memory(copies["x"], sim.x)
    sim.step(3)
    assert sim.step_count == 3 and sim.time > 0
    # The ids follow the particles through the reorders.
    assert sorted(sim.id.tolist()) == list(range(N))


def test_phase_times():
    sim, _ = still_water()
    sim.reset_phase_times()
    assert all(v == 0 for v in sim.phase_times.values())
    sim.step(5)
    t = sim.phase_times
    assert set(t) == {"neighbours", "virtual_update", "fluid_sums", "boundary_forces", "integration", "bodies",
                      "crossings", "exchange"}
    assert all(v >= 0 for v in t.values()) and t["fluid_sums"] > 0


def test_run_until_and_probe():
    sim, _ = still_water()
    steps = sim.run_until(0.01)
    assert steps == sim.step_count > 0 and sim.time >= 0.01 - 1e-12
    p = sim.probe([[0.5, 0.1], [0.5, 0.9]])
    assert p.shape == (2,)
    assert p[0] == pytest.approx(1000 * 9.81 * 0.4, rel=0.1)
    assert p[1] == 0  # above the surface: no fluid within 2h


def test_bad_keys_and_treatments_raise():
    with pytest.raises(sph.CaseError, match="did you mean 'kernel'"):
        sph.Simulation2D(kernal="wendland_c2")
    with pytest.raises(sph.CaseError, match="dx"):
        sph.Simulation2D(dx=-1)
    sim = sph.Simulation2D(dx=0.05)
    tank = sph.box_tank((0, 0), (1.0, 1.0), 3 * sim.h)
    with pytest.raises(sph.CaseError, match="dynamic"):
        sim.add_wall("tank", tank, "no_such_treatment")
    with pytest.raises(sph.CaseError, match="unknown treatment option 'slipp'"):
        sim.add_wall("tank", tank, "generalized_wall", slipp="free_slip")
    with pytest.raises(sph.CaseError):
        sim.add_wall("tank", tank, "generalized_wall", slip="sticky")
    assert "dynamic" in sph.treatment_names(2)
    assert sph.body_treatment_options()["slip"] == "free_slip"


def test_floating_box_from_python_matches_the_cpp_example(tmp_path, floating_box_app):
    # The same box, tank and water as apps/examples/floating_box.cpp, at its coarsest dx
    # (0.02 m) to 5 s: the release, the bounces and the settled state (from about 3 s on), the
    # same numbers as printed, all 500 rows (under 10 s of stepping each on one core).
    p = run_app("floating_box", "--dx", "0.02", "--end", "5", "--out", str(tmp_path / "cpp.csv"))
    assert p.returncode == 0, p.stderr
    sim, box = floating_box.build(density=500, dx=0.02)
    rows = floating_box.run(sim, box, end=5.0, csv=tmp_path / "py.csv")
    assert len(rows) > 490
    assert (tmp_path / "py.csv").read_text() == (tmp_path / "cpp.csv").read_text()
    # It fell into the water and was pushed back: a load on it, and it sank below its start.
    assert max(r[5] for r in rows) > 10 and rows[-1][2] < rows[0][2]
    # Settled over the last second: the centre height in a band of 0.25 dx (0.21 dx measured),
    # its mean within 1 dx of Archimedes' (0.50 dx above it, as the C++ example prints), the box
    # nearly flat (0.047 rad at most) and the fluid's mean vertical load the box's weight,
    # 500 x 0.2 x 0.1 x 9.81 = 98.1 N/m (98.0 measured).
    last = [r for r in rows if r[0] > 4.0]
    y = np.array([r[2] for r in last])
    assert y.max() - y.min() < 0.25 * 0.02
    expected = floating_box.archimedes_centre(sim, 500)
    assert abs(y.mean() - expected) < 0.02
    assert max(abs(r[3]) for r in last) < 0.1
    assert np.mean([r[5] for r in last]) == pytest.approx(500 * 0.2 * 0.1 * 9.81, rel=0.05)


def test_kinematic_body_follows_its_function():
    sim = sph.Simulation2D(domain=((-0.5, -0.5), (1.5, 1.5)), dx=0.02, c0=20)
    tank = sph.box_tank((0, 0), (1.0, 0.6), 3 * sim.h)
    sim.add_wall("tank", tank, "dynamic")

    def pose(t):
        return (0.5 + 0.05 * math.sin(4 * t), 0.3), 0.5 * t

    paddle = sim.add_body("paddle", "box", size=(0.1, 0.2), pose=pose)
    assert paddle.kinematic
    sim.fill_box((0, 0), (1.0, 0.3))
    sim.set_hydrostatic(0.3)
    members = sim.body == paddle.index
    x0 = sim.x[members].copy()
    ids0 = sim.id[members].copy()
    sim.run_until(0.05)
    (cx, cy), angle = pose(sim.time)
    s = paddle.state()
    assert s["centre"] == pytest.approx([cx, cy], abs=1e-12)
    assert s["angle"] == pytest.approx(angle, abs=1e-12)
    # Velocities from the pose's central differences.
    assert s["velocity"][0] == pytest.approx(0.05 * 4 * math.cos(4 * sim.time), rel=1e-5)
    assert s["omega"] == pytest.approx(0.5, rel=1e-5)
    # Its particles moved rigidly with it: x = c + R(angle) (x0 - c0).
    order = np.argsort(ids0)
    now = sim.body == paddle.index
    x_now = sim.x[now][np.argsort(sim.id[now])]
    c, sn = math.cos(angle), math.sin(angle)
    R = np.array([[c, -sn], [sn, c]])
    expected = np.array([cx, cy]) + (x0[order] - np.array([0.5, 0.3])) @ R.T
    np.testing.assert_allclose(x_now, expected, atol=1e-9)
    # And the fluid pushes back on it.
    assert np.linalg.norm(paddle.force) > 0


def test_a_python_error_in_pose_reaches_the_caller():
    sim = sph.Simulation2D(dx=0.05)
    sim.add_wall("tank", sph.box_tank((0, 0), (1.0, 1.0), 3 * sim.h), "dynamic")
    state = {"calls": 0}

    def pose(t):
        state["calls"] += 1
        if t > 0.001:
            raise ZeroDivisionError("my pose")
        return (0.5, 0.7), 0.0

    sim.add_body("b", "circle", radius=0.1, pose=pose)
    sim.fill_box((0, 0), (1.0, 0.4))
    with pytest.raises(ZeroDivisionError, match="my pose"):
        sim.run_until(0.01)
    assert state["calls"] > 1


def test_dynamic_circle_and_3d_box():
    sim = sph.Simulation2D(domain=((-0.5, -0.5), (1.5, 1.5)), dx=0.02, c0=20)
    sim.add_wall("tank", sph.box_tank((0, 0), (1.0, 0.6), 3 * sim.h), "dynamic")
    ball = sim.add_body("ball", "circle", radius=0.05, density=500, centre=(0.5, 0.45))
    assert not ball.kinematic and ball.index == 1
    sim.fill_box((0, 0), (1.0, 0.3))
    sim.set_hydrostatic(0.3)
    sim.run_until(0.02)
    assert ball.velocity[1] < 0  # falling

    s3 = sph.Simulation3D(domain=((-0.5,) * 3, (1.5,) * 3), dx=0.05, c0=20)
    s3.add_wall("tank", sph.box_tank((0, 0, 0), (0.6, 0.6, 0.6), 3 * s3.h), "dynamic")
    cube = s3.add_body("cube", "box", size=(0.15, 0.15, 0.15), density=500, centre=(0.3, 0.3, 0.45))
    s3.fill_box((0, 0, 0), (0.6, 0.6, 0.3))
    s3.set_hydrostatic(0.3)
    assert s3.x.shape == (s3.size, 3)
    s3.step(2)
    st = cube.state()
    assert len(st["rotation"]) == 4 and len(st["omega"]) == 3 and len(st["force"]) == 3


def by_id(sim, field):
    return sim.field(field)[np.argsort(sim.id)].copy()


def test_checkpoint_continues_bit_for_bit(tmp_path):
    a, _ = still_water()
    a.step(5)
    a.write_checkpoint(tmp_path / "c.h5")
    a.step(5)
    b, _ = still_water()
    b.read_checkpoint(tmp_path / "c.h5")
    assert b.step_count == 5
    b.step(5)
    assert b.time == a.time
    np.testing.assert_array_equal(by_id(b, "x"), by_id(a, "x"))
    np.testing.assert_array_equal(by_id(b, "rho"), by_id(a, "rho"))
    a.write_snapshot(tmp_path / "s.h5")
    assert (tmp_path / "s.h5").stat().st_size > 0


def test_the_gil_is_released_while_stepping():
    # Another Python thread runs while run_until steps: it waits for the main thread to be inside
    # the steps (the first progress call, after every step here), then marks a flag, which the
    # following progress calls see. With the GIL held through the steps (and no forced switch)
    # it could not run before run_until returned.
    import threading

    sim, _ = still_water(dx=0.02)
    started, ran = threading.Event(), threading.Event()

    def other():
        started.wait()
        ran.set()

    seen = []

    def progress(t, step):
        started.set()
        seen.append(ran.is_set())

    # No forced switches: the other thread gets the GIL only when the main thread lets it go.
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        thread = threading.Thread(target=other)
        thread.start()
        sim.run_until(0.02, progress=progress, every=0.0)
        started.set()
        thread.join()
    finally:
        sys.setswitchinterval(interval)
    assert len(seen) > 3 and any(seen)


def test_the_water_entry_built_in_python_is_the_case(tmp_path, water_entry_app):
    # examples/python/water_entry_library.py lays the case from the library; over the first
    # 0.05 s at dx = 0.02 m (the entry's first 100 samples) its depths are the app's, bit for bit.
    import water_entry_library as we

    p = run_app("water_entry", "--out", str(tmp_path / "app"), "--set", "dx=0.02", "--set", "end_time=0.05",
                "--set", "output.figures=false")
    assert p.returncode == 0, p.stderr
    app = sph.Series.load(tmp_path / "app" / "penetration.csv")
    sim, cylinder, s2c = we.build(dx=0.02)
    rows = np.array(we.run(sim, cylinder, s2c, end=0.05))
    assert rows.shape == app.array.shape == (101, 2)
    np.testing.assert_array_equal(rows, app.array)
    assert rows[-1, 1] > 0.05
