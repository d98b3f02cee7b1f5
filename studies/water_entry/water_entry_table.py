#!/usr/bin/env python3
"""Convergence table of water_entry runs (docs/water_entry.md).

usage: water_entry_table.py OUT_DIR [OUT_DIR ...] [--png FILE]
Prints a Markdown table, one row per run: dx, D/dx, particles, steps, wall seconds and threads
(summary.toml), depth/D at t sqrt(g/D) = 0.5, 1.0, 1.5, 1.9 from first contact (penetration.csv,
interpolated), and
the RMS error against Sun et al. 2018's SPH (validation.toml: over t* in [0, 1.9], divided by
their depth at 1.9) and the same over t* in [0, 1.0] (divided by their depth at 1.0); then Sun's
own values. With --png,
draws every run's depth/D on one figure beside the references.
"""
import os
import sys

# The per-run figure scripts' shared helpers (apps/scripts).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from sph_data import DATA, G, contact_time, read_csv

T_STARS = (0.5, 1.0, 1.5, 1.9)


def toml(path):
    out = {}
    if not os.path.exists(path):
        return out
    for line in open(path):
        line = line.split("#")[0].strip()
        if "=" in line:
            k, v = (s.strip() for s in line.split("=", 1))
            out[k] = v.strip('"')
    return out


def interp(xs, ys, x):
    for k in range(1, len(xs)):
        if xs[k] >= x:
            w = (x - xs[k - 1]) / (xs[k] - xs[k - 1])
            return ys[k - 1] + w * (ys[k] - ys[k - 1])
    return float("nan")


def main():
    args = sys.argv[1:]
    png = None
    if "--png" in args:
        k = args.index("--png")
        png = args[k + 1]
        del args[k:k + 2]
    sun = read_csv(os.path.join(DATA, "waterentry_sun2018_rho1000_SPH_adepu.csv"))
    pts = sorted(zip(sun["t_nondim"], sun["penetration_over_D"]))
    st, sd = [p[0] for p in pts], [p[1] for p in pts]
    print("| dx [m] | D/dx | particles | steps | wall [s] | threads | " +
          " | ".join(f"depth/D at t*={t}" for t in T_STARS) + " | RMS / final depth | RMS t* <= 1.0 |")
    print("|---" * (8 + len(T_STARS)) + "|")
    runs = []
    for out in args:
        case = toml(os.path.join(out, "case.toml"))
        summ = toml(os.path.join(out, "summary.toml"))
        val = toml(os.path.join(out, "validation.toml"))
        D = float(case.get("diameter", case.get("body.diameter", 0.11)))
        dx = float(case["dx"])
        pen = read_csv(os.path.join(out, "penetration.csv"))
        s = (G / D) ** 0.5
        t0 = contact_time(pen["t"], pen["depth"])  # time from first contact, as validation.toml
        ts = [(t - t0) * s for t in pen["t"]]
        ds = [x / D for x in pen["depth"]]
        runs.append((dx, ts, ds))
        vals = " | ".join("%.3f" % interp(ts, ds, t) for t in T_STARS)
        early = [(d - interp(st, sd, t)) ** 2 for t, d in zip(ts, ds) if 0 <= t <= 1.0]
        rms_early = (sum(early) / len(early)) ** 0.5 / interp(st, sd, 1.0)
        print(f"| {dx:g} | {D / dx:.0f} | {summ.get('particles', '?')} | {summ.get('steps', '?')} | "
              f"{float(summ.get('wall_seconds', 'nan')):.0f} | {summ.get('threads', '?')} | {vals} | "
              f"{float(val.get('rms_depth_error_over_final_depth', 'nan')):.4f} | {rms_early:.4f} |")
    print("| Sun et al. 2018 SPH | 200 | | | | | " + " | ".join("%.3f" % interp(st, sd, t) for t in T_STARS) +
          " | 0 | 0 |")
    if png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        ax.plot(st, sd, "b--", label="Sun et al. 2018, $\\delta^+$-SPH (D/dx = 200)")
        bem = read_csv(os.path.join(DATA, "waterentry_sun2018_rho1000_BEM_adepu.csv"))
        b = sorted(zip(bem["t_nondim"], bem["penetration_over_D"]))
        ax.plot([p[0] for p in b], [p[1] for p in b], "g:", label="Sun et al. 2018, BEM")
        for dx, ts, ds in runs:
            ax.plot(ts, ds, lw=1.3, label=f"this code, dx = {dx * 1000:g} mm (D/dx = {0.11 / dx:.0f})")
        ax.set_xlabel("t sqrt(g/D)")
        ax.set_ylabel("depth / D")
        ax.set_xlim(0, 2.5)
        ax.set_ylim(0, None)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
        fig.tight_layout()
        fig.savefig(png, dpi=120)


if __name__ == "__main__":
    main()
