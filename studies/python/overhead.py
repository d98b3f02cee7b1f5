#!/usr/bin/env python3
"""The cost of driving the steps from Python: the water entry stepped by a Python loop against
the same case run by the C++ app, side by side on the same machine.

    /usr/bin/python3 studies/python/overhead.py [--build build] [--dx 0.01] [--end 0.26]
        [--threads 2] [--runs 3] [--out /tmp/python_overhead]

A: the app, `BUILD/apps/water_entry --set dx=DX --set end_time=END --threads T` with its figures,
   snapshots and in-run checkpoints off; its time is `wall_seconds` in summary.toml (the step
   loop with its sampling, from the first step to the end).
B: a fresh `python3` process with PYTHONPATH=BUILD/python that builds the same case from the
   library (examples/python/water_entry_library.py: the same particles, steps and depths as the
   app) and calls `sim.step()` once per step from Python, reading the cylinder's centre after
   each step as the example samples the depth; its time is the same span, the loop from the
   first step to the end, on `sph.set_threads(T)`.

The runs alternate A B A B ...; every run is printed (step-loop seconds, the seconds inside the
steps' phases as the library times them, steps, the whole process's wall seconds, the final
depth), then the medians and the overhead B / A - 1 of the medians, and the overhead paired
within each run: the median of B's loop / phases over A's, minus 1 (the work inside the steps is
the same on both sides; the ratio cancels what slows a whole run). The two sides must take the same steps to the same final depth, else it stops.
`uptime` is printed before and after (and a warning where the load average is above 0.5 before):
a figure counts only from an otherwise idle machine.
"""

import argparse
import json
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import time

REPO = pathlib.Path(__file__).resolve().parents[2]


def child(a):
    """Side B, in its own process: prints one JSON line."""
    sys.path.insert(0, str(REPO / "examples" / "python"))
    import sph
    import water_entry_library as we

    sph.set_threads(a.threads)
    sim, cylinder, s2c = we.build(dx=a.dx)
    sim.initialize()
    sim.reset_phase_times()  # as the app does before its first step
    interval, k = 5e-4, 1
    depth = s2c - cylinder.centre[1]
    t0 = time.perf_counter()
    while sim.time < a.end - 1e-12:
        sim.step()
        if sim.time >= k * interval - 1e-12:  # the example's sampling of penetration.csv
            depth = s2c - cylinder.centre[1]
            while sim.time >= k * interval - 1e-12:
                k += 1
    loop = time.perf_counter() - t0
    inside = sum(sim.phase_times.values())
    print(json.dumps({"loop": loop, "inside": inside, "steps": sim.step_count, "depth": depth,
                      "threads": sph.threads()}))


def run_app(a, out):
    app = pathlib.Path(a.build) / "apps" / "water_entry"
    cmd = [str(app), "--out", str(out), "--overwrite", "--threads", str(a.threads), "--set", f"dx={a.dx}",
           "--set", f"end_time={a.end}", "--set", "output.figures=false", "--set", "output.snapshot_interval=0",
           "--set", "output.snapshot_times=[]", "--set", "output.checkpoint_interval=1e6"]
    w0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - w0
    if p.returncode != 0:
        sys.exit(f"the app failed ({p.returncode}):\n{p.stderr}")
    summary, phases, section = {}, {}, ""
    for line in (out / "summary.toml").read_text().splitlines():
        if line.startswith("["):
            section = line.strip("[] ")
        elif "=" in line and not line.startswith("#"):
            key, value = (s.strip() for s in line.split("=", 1))
            (phases if section == "phases" else summary)[key] = value
    last = (out / "penetration.csv").read_text().split()[-1]
    # The steps' own phases, as the library times them on both sides (the app's output phase is
    # the app's, not the steps').
    inside = sum(float(v) for k, v in phases.items() if k != "output")
    return {"loop": float(summary["wall_seconds"]), "inside": inside, "steps": int(summary["steps"]),
            "depth": float(last.split(",")[1]), "threads": int(summary["threads"]), "wall": wall}


def run_python(a):
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(a.build).resolve() / "python"), OMP_NUM_THREADS=str(a.threads))
    cmd = [sys.executable, __file__, "--child", "--dx", str(a.dx), "--end", str(a.end), "--threads", str(a.threads)]
    w0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - w0
    if p.returncode != 0:
        sys.exit(f"the Python loop failed ({p.returncode}):\n{p.stderr}")
    r = json.loads(p.stdout.strip().splitlines()[-1])
    r["wall"] = wall
    return r


def uptime():
    return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build", help="the build folder (its apps/ and python/)")
    ap.add_argument("--dx", type=float, default=0.01, help="particle spacing [m]")
    ap.add_argument("--end", type=float, default=0.26, help="simulated time [s]")
    ap.add_argument("--threads", type=int, default=2, help="OpenMP threads of both sides")
    ap.add_argument("--runs", type=int, default=3, help="runs of each side, alternated")
    ap.add_argument("--out", default="/tmp/python_overhead", help="the app's output folders")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        return child(a)

    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"water entry, dx = {a.dx:g} m to t = {a.end:g} s, {a.threads} threads, {a.runs} runs each, A B alternated")
    print("before:", uptime())
    if os.getloadavg()[0] > 0.5:
        print(f"warning: load average {os.getloadavg()[0]:.2f} before the runs: the machine is not idle, "
              "so these times are no figure to publish")
    times = {"A": [], "B": []}
    ratios = {"A": [], "B": []}  # each run's loop over the time in its steps' phases
    reference = None
    for r in range(1, a.runs + 1):
        for side in ("A", "B"):
            res = run_app(a, out / f"app_{r}") if side == "A" else run_python(a)
            name = "A app        " if side == "A" else "B Python loop"
            print(f"{name} run {r}: step loop {res['loop']:.3f} s (in the steps' phases {res['inside']:.3f} s), "
                  f"{res['steps']} steps, "
                  f"process {res['wall']:.3f} s, {res['threads']} threads, depth {res['depth']:.6f} m", flush=True)
            if reference is None:
                reference = (res["steps"], res["depth"])
            elif (res["steps"], res["depth"]) != reference:
                sys.exit(f"not the same work: {res['steps']} steps to depth {res['depth']!r} against "
                         f"{reference[0]} to {reference[1]!r}")
            times[side].append(res["loop"])
            ratios[side].append(res["loop"] / res["inside"])
    print("after: ", uptime())
    a_med, b_med = statistics.median(times["A"]), statistics.median(times["B"])
    print(f"medians: A app {a_med:.3f} s, B Python loop {b_med:.3f} s; overhead B / A - 1 = {b_med / a_med - 1:+.2%}")
    # The same work runs inside the steps on both sides (the same particles and steps, bit for
    # bit): what a side adds is its loop's time outside them. Each run's loop over its own
    # phases' time cancels what slows the whole run (the machine's other work, a slow minute),
    # which the difference of two runs' totals does not.
    a_r, b_r = statistics.median(ratios["A"]), statistics.median(ratios["B"])
    print(f"loop / steps' phases, medians: A {a_r:.4f}, B {b_r:.4f}; overhead of the loop, paired within "
          f"each run: {b_r / a_r - 1:+.2%} (runs: A {', '.join(f'{x:.4f}' for x in ratios['A'])}; "
          f"B {', '.join(f'{x:.4f}' for x in ratios['B'])})")
    for r in range(1, a.runs + 1):
        shutil.rmtree(out / f"app_{r}", ignore_errors=True)


if __name__ == "__main__":
    main()
