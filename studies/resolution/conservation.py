#!/usr/bin/env python3
"""The conservation check (issue 16, item 4): does the right wall carry the load its pressure
probes read, and do the walls' reactions balance the fluid's momentum?

usage: conservation.py RUN_DIR [RUN_DIR ...] [--H 0.6]
Reads wall_loads.csv (dam_break --set wall_loads=true). Over the windows t* 3.5-4.5 and 4.5-5.5:
- Fx_right: mean horizontal force of the fluid on the right wall [N/m], the sum of the pair
  reactions (what the wall's particles add to the fluid's momentum, with the sign reversed: the
  same sums that give a body its load);
- p dy: the pressure read as the probes read it along x = L, integrated over the height [N/m];
- ratio p dy / Fx_right: 1 if the probes and the wall's load agree; above 1 the probes read more
  than the wall carries;
- momentum residual: (P_x(t2) - P_x(t1) + integral of Fx_tank dt) / integral of |Fx_tank| dt over
  the window; Newton's third law holds between the fluid and the walls when it is ~0 (the
  fluid-fluid pairs cancel without the kernel gradient correction; gravity has no x part);
- hydrostatic: rho g h^2 / 2 with h the water depth at the wall from the p dy series' own
  pressure at the floor (p(0) / (rho g)) is not used: the flow is not at rest.
"""
import argparse
import csv
import math
import os

G, RHO = 9.81, 1000.0
WINDOWS = [(3.5, 4.5), (4.5, 5.5)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--H", type=float, default=0.6)
    a = ap.parse_args()
    ts = math.sqrt(G / a.H)
    print("| run | window t* | Fx_right [N/m] | p dy [N/m] | p dy / Fx_right | momentum residual |")
    print("|---|---|---|---|---|---|")
    for run in a.runs:
        path = os.path.join(run, "wall_loads.csv")
        if not os.path.exists(path):
            continue
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(path))]
        for lo, hi in WINDOWS:
            w = [r for r in rows if lo <= r["t"] * ts <= hi]
            if len(w) < 3 or rows[-1]["t"] * ts < hi - 0.01:
                continue
            fr = sum(r["Fx_right"] for r in w) / len(w)
            pdy = sum(r["p_dy_right"] for r in w) / len(w)
            impulse = sum(0.5 * (w[k]["Fx_tank"] + w[k + 1]["Fx_tank"]) * (w[k + 1]["t"] - w[k]["t"])
                          for k in range(len(w) - 1))
            scale = sum(0.5 * (abs(w[k]["Fx_tank"]) + abs(w[k + 1]["Fx_tank"])) * (w[k + 1]["t"] - w[k]["t"])
                        for k in range(len(w) - 1))
            dp = w[-1]["Px_fluid"] - w[0]["Px_fluid"]
            res = (dp + impulse) / scale if scale > 0 else float("nan")
            print(f"| {os.path.basename(os.path.normpath(run))} | {lo}-{hi} | {fr:.0f} | {pdy:.0f} | "
                  f"{pdy / fr:.2f} | {res:+.3f} |")


if __name__ == "__main__":
    main()
