#!/usr/bin/env python3
"""Compare dam_break runs (one per boundary treatment) against Buchner (2002) and Marrone (2011).

usage: compare_treatments.py PREFIX LABEL=RUN_DIR[@COLUMN] [LABEL=RUN_DIR[@COLUMN] ...] [--H 0.6]
RUN_DIR@COLUMN reads probes.csv column COLUMN as P1 (several probe variants from one run); such an
entry appears in the P1 figure and table only.
Writes PREFIX_P1.png and PREFIX_P2.png (p* against t* for every run, the experiment and Marrone's
delta-SPH at H/dx = 320) and prints a markdown table row per run:
  first P1 peak p* and its t* (maximum over t* in [2, 3.5], the first impact),
  mean P1 p* over t* in [3.5, 5.5],
  RMS of P1 p* minus the experiment over the experiment's points with t* in [2.5, 6] (the run
  interpolated linearly at those times),
  wall crossings (most fluid particles inside a wall at any sample, walls.csv),
  P1 noise: RMS of p* minus its running mean over a window of 0.25 in t*, over t* in [3.5, 5.5],
  particles and wall seconds (summary.toml).
A window the run does not reach to its end (a run stopped early, e.g. by a particle leaving the
domain) gives "-" rather than a figure over part of it; the wall-time column then says where the
run stopped.
The last row and a grey P1 curve are a peer's: TrixiParticles.jl's own WCSPH reference run at
H/dx = 40, read on the right wall at the experiment's P1 height (data/experiments, see its source
line), with the same figures computed the same way.
"""
import bisect
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The per-run figure scripts' shared helpers (apps/scripts).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from sph_data import DATA, G, PEER_P1_LABEL, RHO, read_csv, read_peer_p1  # noqa: E402


def interp(ts, ys, t):
    k = bisect.bisect_left(ts, t)
    if k <= 0 or k >= len(ts):
        return None
    w = (t - ts[k - 1]) / (ts[k] - ts[k - 1])
    return ys[k - 1] + w * (ys[k] - ys[k - 1])


def summary(run):
    out = {}
    path = os.path.join(run, "summary.toml")
    if os.path.exists(path):
        for line in open(path):
            if "=" in line:
                k, v = line.split("=", 1)
                out[k.strip()] = v.strip()
    return out


def metrics(run, H, column="P1"):
    p = read_csv(os.path.join(run, "probes.csv"))
    ts = [t * math.sqrt(G / H) for t in p["t"]]
    ps = [x / (RHO * G * H) for x in p[column]]
    return metrics_of(ts, ps, os.path.join(run, "walls.csv"))


def metrics_of(ts, ps, walls):
    """The table's figures of one P1 series (t*, p*); walls.csv gives the crossings (None: -1)."""
    first = [(y, t) for y, t in zip(ps, ts) if 2.0 <= t <= 3.5]
    peak, t_peak = max(first) if first else (float("nan"), float("nan"))
    win = [y for y, t in zip(ps, ts) if 3.5 <= t <= 5.5]
    t_end = ts[-1] if ts else float("nan")  # a window past t_end is not reported (nan >= x is false)
    mean = sum(win) / len(win) if win and t_end >= 5.5 else float("nan")
    e = read_csv(os.path.join(DATA, "damb_buchner2002_exp_P1_trixiparticles.csv"))
    errs = []
    for te, pe in zip(e["time"], e["P1"]):
        if 2.5 <= te <= 6.0:
            y = interp(ts, ps, te)
            if y is not None:
                errs.append((y - pe) ** 2)
    rms = math.sqrt(sum(errs) / len(errs)) if errs and t_end >= 6.0 else float("nan")
    noise_sq = []
    for i, (t, y) in enumerate(zip(ts, ps)):
        if 3.5 <= t <= 5.5:
            near = [yy for tt, yy in zip(ts, ps) if abs(tt - t) <= 0.125]
            noise_sq.append((y - sum(near) / len(near)) ** 2)
    noise = math.sqrt(sum(noise_sq) / len(noise_sq)) if noise_sq and t_end >= 5.5 else float("nan")
    crossings = int(max(read_csv(walls)["inside_walls"])) if walls and os.path.exists(walls) else -1
    return peak, t_peak, mean, rms, crossings, noise, t_end


def fmt(x, digits):
    return "-" if math.isnan(x) else f"{x:.{digits}f}"


def main():
    args = sys.argv[1:]
    H = 0.6
    if "--H" in args:
        k = args.index("--H")
        H = float(args[k + 1])
        del args[k : k + 2]
    prefix = args[0]
    runs = []
    for a in args[1:]:
        label, run = a.split("=", 1)
        run, column = run.split("@", 1) if "@" in run else (run, "P1")
        runs.append((label, run, column))
    print("| treatment | first P1 peak p* (t*) | mean P1 p*, t* 3.5-5.5 | RMS error vs experiment, t* 2.5-6 "
          "| wall crossings | P1 noise | particles | wall time [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for label, run, column in runs:
        peak, tp, mean, rms, cross, noise, t_end = metrics(run, H, column)
        s = summary(run)
        wall = f"{float(s['wall_seconds']):.0f}" if "wall_seconds" in s else f"stopped at t* = {t_end:.2f}"
        print(f"| {label} | {fmt(peak, 2)} ({fmt(tp, 2)}) | {fmt(mean, 3)} | {fmt(rms, 3)} | {cross} | {fmt(noise, 3)} "
              f"| {s.get('particles', '?')} | {wall} |")
    peer_t, peer_p = read_peer_p1()
    peak, tp, mean, rms, _, noise, _ = metrics_of(peer_t, peer_p, None)
    print(f"| {PEER_P1_LABEL} | {fmt(peak, 2)} ({fmt(tp, 2)}) | {fmt(mean, 3)} | {fmt(rms, 3)} | - | {fmt(noise, 3)} "
          f"| - | - |")
    for probe in ("P1", "P2"):
        fig, ax = plt.subplots(figsize=(9, 4.2))
        exp = read_csv(os.path.join(DATA, f"damb_buchner2002_exp_{probe}_trixiparticles.csv"))
        ax.plot(exp["time"], exp[probe], "ko", ms=3, label="Buchner 2002 (experiment)", zorder=5)
        ref = read_csv(os.path.join(DATA, f"damb_marrone2011_dsph_{probe}_trixiparticles.csv"))
        ax.plot(ref["time"], ref["h320"], "k--", lw=1, label="Marrone 2011 delta-SPH, H/dx = 320")
        if probe == "P1":
            ax.plot(peer_t, peer_p, color="0.55", lw=1.2, label=PEER_P1_LABEL)
        for label, run, column in runs:
            if probe != "P1" and column != "P1":
                continue
            p = read_csv(os.path.join(run, "probes.csv"))
            if (column if probe == "P1" else probe) not in p:
                continue
            y = p[column if probe == "P1" else probe]
            ax.plot([t * math.sqrt(G / H) for t in p["t"]], [x / (RHO * G * H) for x in y], lw=0.9, label=label)
        ax.set_xlim(1.5, 8)
        ax.set_ylim(-0.5, 2.0)
        ax.set_xlabel("t (g/H)^1/2")
        ax.set_ylabel("p / (rho g H)")
        ax.set_title(f"dam break, probe {probe}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, ncol=2)
        fig.tight_layout()
        fig.savefig(f"{prefix}_{probe}.png", dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    main()
