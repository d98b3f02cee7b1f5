"""Shared fixtures of the Python module's tests (run by ctest, label `python`: tests/CMakeLists.txt
passes the apps' paths in SPH_WATER_ENTRY_APP and SPH_FLOATING_BOX_APP, and PYTHONPATH)."""
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def app(name):
    """The path of an app built beside the module (skips the test when not given)."""
    path = os.environ.get(f"SPH_{name.upper()}_APP")
    if not path:
        pytest.skip(f"SPH_{name.upper()}_APP is not set (ctest sets it)")
    return path


def run_app(name, *args, cwd=None):
    """Runs an app with one OpenMP thread; returns the CompletedProcess (text)."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    return subprocess.run([app(name), *args], capture_output=True, text=True, cwd=cwd, env=env)


@pytest.fixture
def water_entry_app():
    return app("water_entry")


@pytest.fixture
def floating_box_app():
    return app("floating_box")
