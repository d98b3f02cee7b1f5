#!/usr/bin/env python3
"""Compare dam_break_obstacle runs (boundary treatments, resolutions) at the probes P1 and P2.

usage: compare_obstacle.py PREFIX LABEL=RUN_DIR [LABEL=RUN_DIR ...] [--window S]
(LABEL ends at the last '=').
Writes PREFIX_P1.png and PREFIX_P2.png (pressure against time for every run, the whole run and a
zoom on the first impact) and prints a markdown table row per run:
  dx and boundary (the run's case.toml),
  peak of P1 and of P2 [kPa] and its time [s]: the largest sample of probes.csv;
  the same for the running mean over S seconds (default 0.01 s, centred), which a one-sample
  spike does not dominate;
  wall crossings: most fluid particles inside the tank's walls or the obstacle at any sample
  (walls.csv, inside_walls), and inside the obstacle alone (inside_obstacle);
  particles, steps, wall seconds and threads (summary.toml; a run continued with --restart whose
  earlier legs' summaries were kept as summary_leg1.toml, ... counts their steps and seconds too).
No pressure data for this case were found (../shared/data/README.md): the runs are compared
with each other, and in dx.
"""
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The per-run figure scripts' shared helpers (apps/scripts).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from sph_data import read_csv  # noqa: E402


def running_mean(ts, ys, window):
    """Centred running mean over `window` seconds (samples within window/2 either side)."""
    out, lo, hi, s = [], 0, 0, 0.0
    for t in ts:
        while hi < len(ts) and ts[hi] <= t + window / 2:
            s += ys[hi]
            hi += 1
        while ts[lo] < t - window / 2:
            s -= ys[lo]
            lo += 1
        out.append(s / (hi - lo))
    return out


def peak(ts, ys):
    k = max(range(len(ys)), key=lambda i: ys[i])
    return ys[k], ts[k]


def summary(run):
    legs = sorted(f for f in os.listdir(run) if f.startswith("summary_leg") and f.endswith(".toml"))
    out = {}
    for name in legs + ["summary.toml"]:
        path = os.path.join(run, name)
        if not os.path.exists(path):
            continue
        with open(path, "rb") as f:
            s = tomllib.load(f)
        for key in ("steps", "wall_seconds"):
            s[key] = s.get(key, 0) + out.get(key, 0)
        out = s
    out["legs"] = len(legs) + 1
    return out


def main():
    args = sys.argv[1:]
    window = 0.01
    if "--window" in args:
        k = args.index("--window")
        window = float(args[k + 1])
        del args[k : k + 2]
    prefix, runs = args[0], [a.rsplit("=", 1) for a in args[1:]]
    w_ms = f"{1000 * window:g} ms"
    print(f"| run | dx [m] | boundary | P1 peak [kPa] (t [s]) | P1 {w_ms} mean peak | P2 peak | P2 {w_ms} mean peak "
          "| crossings (walls, obstacle) | particles | steps | wall time [s] (threads) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    data = []
    for label, run in runs:
        with open(os.path.join(run, "case.toml"), "rb") as f:
            case = tomllib.load(f)
        p = read_csv(os.path.join(run, "probes.csv"))
        cells = []
        for probe in ("P1", "P2"):
            ys = [x / 1000 for x in p[probe]]
            for series in (ys, running_mean(p["t"], ys, window)):
                v, t = peak(p["t"], series)
                cells.append(f"{v:.1f} ({t:.3f})")
        walls = read_csv(os.path.join(run, "walls.csv"))
        cross = f"{int(max(walls['inside_walls']))}, {int(max(walls.get('inside_obstacle', [-1])))}"
        s = summary(run)
        restarted = f", {s['legs']} legs" if s.get("legs", 1) > 1 else ""
        print(f"| {label} | {case['dx']:g} | {case['boundary']} | " + " | ".join(cells) + f" | {cross} "
              f"| {s.get('particles', '?')} | {s.get('steps', '?')} "
              f"| {s.get('wall_seconds', float('nan')):.0f} ({s.get('threads', '?')}{restarted}) |")
        data.append((label, p))
    for probe in ("P1", "P2"):
        fig, axes = plt.subplots(1, 2, figsize=(13, 4.2), gridspec_kw={"width_ratios": [2, 1]})
        for label, p in data:
            ys = [x / 1000 for x in p[probe]]
            for ax in axes:
                ax.plot(p["t"], ys, lw=0.8, label=label)
        axes[1].set_xlim(0.38, 0.58)
        axes[0].set_title(f"dam break against a sharp-edged obstacle, probe {probe}")
        axes[1].set_title("first impact")
        for ax in axes:
            ax.set_xlabel("t [s]")
            ax.set_ylabel("p [kPa]")
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(f"{prefix}_{probe}.png", dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    main()
