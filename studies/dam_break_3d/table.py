#!/usr/bin/env python3
"""The 3D dam break's validation tables (issue 18) from the runs of studies/dam_break_3d/run.sh.

usage: table.py [RUN_DIR ...]      (default: out/d3b_dx*_*, sorted by boundary then dx)

Each run's validation.csv is written by apps/scripts/plot_dam_break_3d.py at the end of the run
(peak of the 10 ms running mean and its time, the mean over the 1.5 s after impact, the RMS of the
run's 10 ms mean less the experiment's over the run); this script puts the runs side by side:
- one row per run: dx, boundary, particles (fluid), steps, wall time and threads, and the fluid
  particles found inside a solid at any step (summary.toml);
- one row per probe: for each run "peak at time / mean after impact / RMS", with the
  experiment's peak, time and mean in the first columns (pressures in kPa, heights in m).
"""
import csv
import glob
import os
import re
import sys


def summary(run):
    out = {}
    with open(os.path.join(run, "summary.toml")) as f:
        for line in f:
            m = re.match(r"^(\w+) = (.+)$", line.strip())
            if m and m.group(1) not in out:
                out[m.group(1)] = m.group(2).strip('"')
    return out


def case_key(run, key):
    with open(os.path.join(run, "case.toml")) as f:
        for line in f:
            m = re.match(r"^" + key + r" = (.+)$", line.strip())
            if m:
                return m.group(1).strip('"')
    return "?"


def main():
    runs = sys.argv[1:] or glob.glob("out/d3b_dx*_*[a-z]")
    runs = [r for r in runs if os.path.exists(os.path.join(r, "validation.csv"))]
    runs.sort(key=lambda r: (case_key(r, "boundary"), -float(case_key(r, "dx"))))
    if not runs:
        sys.exit("no run with a validation.csv")
    info, probes = [], {}
    for r in runs:
        s = summary(r)
        label = f"dx = {case_key(r, 'dx')}, {case_key(r, 'boundary')}"
        if case_key(r, "wall_contact") == "surface":
            label += ", surface contact"
        # The 2D dam break's wall settings, where a run takes them.
        if case_key(r, "boundary") in ("coupled_dynamic", "generalized_wall") and case_key(r, "continuity_velocity") == "wall":
            label += ", wall velocity in continuity"
        if case_key(r, "wall_artificial_viscosity") == "false":
            label += ", no wall art. visc."
        # Runs made before the key time_scheme existed used the predictor-corrector.
        if case_key(r, "time_scheme") == "velocity_verlet":
            label += ", velocity Verlet"
        info.append((label, r, s))
        with open(os.path.join(r, "validation.csv")) as f:
            for row in csv.DictReader(f):
                probes.setdefault(row["probe"], {})[label] = row
    print("| run | folder | particles (fluid) | steps | end [s] | wall [s] (threads) | ever inside |")
    print("|---|---|---|---|---|---|---|")
    for label, r, s in info:
        print(f"| {label} | `{r}` | {s.get('particles')} ({s.get('fluid_particles')}) | {s.get('steps')} | "
              f"{float(s.get('end_time', 'nan')):.2f} | {float(s.get('wall_seconds', 'nan')):.0f} ({s.get('threads')}) | "
              f"{s.get('fluid_ever_inside')} |")
    print()
    labels = [label for label, _, _ in info]
    print("| probe | experiment: peak at t / mean | " + " | ".join(labels) + " |")
    print("|---" * (len(labels) + 2) + "|")
    for name in sorted(probes, key=lambda n: (n[0], int(n[1:]))):
        rows = probes[name]
        first = next(iter(rows.values()))
        pa = first["unit"] == "Pa"
        f = (lambda v: f"{float(v) / 1000:.2f}") if pa else (lambda v: f"{float(v):.3f}")  # noqa: E731
        exp = f"{f(first['exp_peak'])} at {float(first['exp_peak_time']):.3f} / {f(first['exp_mean_after_impact'])}"
        cells = []
        for label in labels:
            q = rows.get(label)
            cells.append("-" if q is None else
                         f"{f(q['peak'])} at {float(q['peak_time']):.3f} / {f(q['mean_after_impact'])} / {f(q['rms'])}")
        print(f"| {name} [{'kPa' if pa else 'm'}] | {exp} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
