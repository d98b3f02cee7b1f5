"""sph.run: a shipped case through the apps' runner, against the app itself."""
import pathlib

import numpy as np
import pytest

import sph
from conftest import run_app

# The water entry at dx = 0.02 m to the case's own end time (0.26 s: a few seconds per run),
# without figures.
KEYS = {"dx": 0.02, "output.figures": False}
SETS = ["--set", "dx=0.02", "--set", "output.figures=false"]


def test_water_entry_penetration_identical_to_app(tmp_path, water_entry_app):
    app_out = tmp_path / "app"
    p = run_app("water_entry", "--out", str(app_out), "--threads", "1", *SETS)
    assert p.returncode == 0, p.stderr
    r = sph.run("water_entry", out=tmp_path / "py", threads=1, **KEYS)
    assert r.code == 0
    # Byte for byte: the same runner, the same keys, one thread each.
    assert (tmp_path / "py" / "penetration.csv").read_bytes() == (app_out / "penetration.csv").read_bytes()
    assert (tmp_path / "py" / "bodies.csv").read_bytes() == (app_out / "bodies.csv").read_bytes()
    assert (tmp_path / "py" / "case.toml").read_text() == (app_out / "case.toml").read_text()
    # The cylinder entered the water (not a series of zeros), and ran to the end time.
    assert r.penetration["depth"].max() > 0.05
    assert r.summary["end_time"] == pytest.approx(0.26, abs=1e-3)


@pytest.mark.parametrize("bad", [
    "body.densty=500",          # unknown key: did-you-mean
    "dx=abc",                   # wrong type
    "dx=-1",                    # out of range
    "kernel=gaussian",          # not a choice
    "body.diameter=0.05",       # the case's own check: less than 4 dx (with the key's origin)
])
def test_bad_input_raises_the_apps_message_and_writes_nothing(tmp_path, bad):
    key, _, value = bad.partition("=")
    p = run_app("water_entry", "--out", str(tmp_path / "app"), "--set", "dx=0.02", "--set", bad)
    assert p.returncode == 2
    message = [line for line in p.stderr.splitlines() if line.startswith("error: ")]
    assert len(message) == 1, p.stderr
    with pytest.raises(sph.CaseError) as e:
        sph.run("water_entry", out=tmp_path / "py", **{"dx": 0.02, key: value})
    assert "error: " + str(e.value) == message[0]
    assert isinstance(e.value, ValueError)
    assert not (tmp_path / "py").exists()
    assert not (tmp_path / "app").exists()


def test_python_values_go_in_as_the_command_line_reads_them(tmp_path):
    values = sph.case_values("water_entry", dx=0.02, kgc=False, gravity=np.array([0.0, -9.0]),
                             **{"body.density": 500, "output.snapshot_times": [0.1, 0.2]})
    assert values["dx"] == 0.02 and values["kgc"] is False
    assert values["gravity"] == [0.0, -9.0] and values["body.density"] == 500.0
    assert values["output.snapshot_times"] == [0.1, 0.2]
    with pytest.raises(sph.CaseError, match="unknown case 'water_entri'"):
        sph.run("water_entri", out=tmp_path / "x")
    with pytest.raises(sph.CaseError, match="cannot be given"):
        sph.run("water_entry", out=tmp_path / "x", dx=object())
    assert not (tmp_path / "x").exists()


def test_an_output_folder_in_use_is_kept_without_overwrite(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "mine.txt").write_text("keep")
    with pytest.raises(sph.CaseError, match="exists and is not empty; pass --overwrite"):
        sph.run("water_entry", out=out, **KEYS)
    assert [p.name for p in out.iterdir()] == ["mine.txt"]


def test_result_arrays_and_summary(tmp_path):
    r = sph.run("water_entry", out=tmp_path / "we", threads=1, **KEYS, **{"end_time": 0.02})
    assert set(r.series) >= {"penetration", "bodies", "probes", "walls"}
    pen = r.penetration
    assert pen.columns == ["t", "depth"]
    assert pen.array.dtype == np.float64 and pen.array.ndim == 2 and pen.array.shape[1] == 2
    assert pen["t"].shape == pen["depth"].shape == (len(pen),)
    # One row per sample (output.probe_interval = 5e-4 s, and t = 0): 0.02 s gives 41.
    assert len(pen) == 41
    assert np.all(np.diff(pen["t"]) > 0)
    bodies = r.bodies
    assert bodies.columns == ["t", "body", "x", "y", "angle", "vx", "vy", "omega", "fx", "fy", "torque"]
    assert bodies.where(body=0)["y"].shape == (41,)
    # The depth is the cylinder's centre displacement (body.gap = 0).
    np.testing.assert_array_equal(pen["depth"], (0.5 + 0.055) - bodies.where(body=0)["y"])
    assert r.summary["steps"] > 0 and r.summary["threads"] == 1
    assert r.case["dx"] == 0.02 and r.case["body"]["density"] == 1000
    assert r.paths["penetration.csv"] == tmp_path / "we" / "penetration.csv"
    assert "checkpoint.h5" in r.paths and "particles.xdmf" in r.paths


def test_progress_callback_error_stops_with_a_checkpoint_that_restart_continues(tmp_path):
    # The progress callback raises at its first call (output.progress_interval = 0.1 wall
    # seconds, the least): the run stops at that step with a checkpoint, the exception reaches
    # the caller, and restart= continues to the same series as the uninterrupted run.
    class Stop(Exception):
        pass

    calls = []

    def progress(p):
        calls.append(p)
        raise Stop()

    keys = dict(KEYS, **{"output.progress_interval": 0.1})
    with pytest.raises(Stop):
        sph.run("water_entry", out=tmp_path / "cut", threads=1, progress=progress, **keys)
    assert len(calls) == 1
    assert set(calls[0]) == {"time", "end_time", "step", "dt", "steps_per_second", "particles", "eta_seconds"}
    assert (tmp_path / "cut" / "checkpoint.h5").exists()
    assert not (tmp_path / "cut" / "summary.toml").exists()
    r = sph.run("water_entry", restart=tmp_path / "cut", threads=1)
    assert r.summary["restarted"] is True
    whole = sph.run("water_entry", out=tmp_path / "whole", threads=1, **keys)
    assert r.paths["penetration.csv"].read_bytes() == whole.paths["penetration.csv"].read_bytes()


def test_cases_and_their_keys():
    assert set(sph.cases()) == {"dam_break", "dam_break_3d", "dam_break_obstacle", "still_water", "water_entry"}
    keys = {k["key"]: k for k in sph.case_keys("water_entry")}
    assert keys["body.density"]["default"] == 1000 and keys["body.density"]["unit"] == "kg/m^3"
    assert keys["dx"]["default"] == 0.005 and keys["dx"]["min"] == 1e-4
    assert "body.density" in sph.case_help("water_entry")


CHILD = r"""
import sys, sph
def progress(p):
    print("running", flush=True)
try:
    sph.run("water_entry", out=sys.argv[1], threads=1, progress=progress, dx=0.02,
            **{"output.figures": False, "output.progress_interval": 0.1})
    print("finished")
except KeyboardInterrupt:
    print("interrupted")
"""


def test_ctrl_c_stops_the_run_with_a_checkpoint(tmp_path):
    # Ctrl-C (SIGINT) once the run has started stepping: KeyboardInterrupt in the caller, and a
    # checkpoint that restart= continues to the case's end time.
    import os
    import signal
    import subprocess
    import sys

    out = tmp_path / "we"
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(out)], stdout=subprocess.PIPE, text=True,
                             env=dict(os.environ, OMP_NUM_THREADS="1"))
    assert child.stdout.readline().strip() == "running"
    child.send_signal(signal.SIGINT)
    rest, _ = child.communicate(timeout=120)
    assert child.returncode == 0
    assert rest.split()[-1] == "interrupted"
    assert (out / "checkpoint.h5").exists() and not (out / "summary.toml").exists()
    r = sph.run("water_entry", restart=out, threads=1)
    assert r.summary["restarted"] is True
    assert r.penetration["t"][-1] == pytest.approx(0.26, abs=1e-3)
