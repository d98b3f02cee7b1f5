#!/usr/bin/env python3
"""Penetration figure of a water_entry run.

usage: plot_water_entry.py OUT_DIR [D] [OTHER_OUT_DIR LABEL]...
Writes OUT_DIR/penetration.png: depth/D of the cylinder's lowest point below the undisturbed
surface against t* = (t - t_contact) sqrt(g/D), time from first contact, beside
Greenhow & Lin (1983) as re-plotted by Sun et al. (2018), and Sun et al.'s delta+-SPH (D/dx = 200)
and BEM curves. Two experiment points (t* = 0.28 and 0.37) lie beyond free flight,
depth* <= 2.845 t* + t*^2 / 2, so they are digitising errors: they are drawn hollow and labelled.
Further (OUT_DIR, LABEL) pairs add other runs (e.g. other dx) to the same figure.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sph_data import DATA, G, contact_time, read_csv  # noqa: E402

V0 = 2.955


def curve(name):
    d = read_csv(os.path.join(DATA, f"waterentry_sun2018_rho1000_{name}_adepu.csv"))
    pts = sorted(zip(d["t_nondim"], d["penetration_over_D"]))
    return [p[0] for p in pts], [p[1] for p in pts]


def run(out, D):
    d = read_csv(os.path.join(out, "penetration.csv"))
    s = (G / D) ** 0.5
    t0 = contact_time(d["t"], d["depth"])
    return [(t - t0) * s for t in d["t"]], [x / D for x in d["depth"]]


def main():
    out = sys.argv[1]
    D = float(sys.argv[2]) if len(sys.argv) > 2 else 0.11
    others = sys.argv[3:]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    t, x = curve("SPH")
    ax.plot(t, x, "b--", lw=1.2, label="Sun et al. 2018, $\\delta^+$-SPH (D/dx = 200)")
    t, x = curve("BEM")
    ax.plot(t, x, "g:", lw=1.5, label="Sun et al. 2018, BEM")
    t, x = curve("experimental")
    def free_flight(a, b):
        return b <= (V0 / (G * D) ** 0.5) * a + 0.5 * a * a + 1e-9

    good = [(a, b) for a, b in zip(t, x) if free_flight(a, b)]
    bad = [(a, b) for a, b in zip(t, x) if not free_flight(a, b)]
    ax.plot([p[0] for p in good], [p[1] for p in good], "ko", ms=4, label="Greenhow & Lin 1983 (experiment)")
    if bad:
        ax.plot([p[0] for p in bad], [p[1] for p in bad], "ko", mfc="none", ms=4,
                label="experiment points beyond free flight (digitising errors)")
    t, x = run(out, D)
    ax.plot(t, x, "r-", lw=1.5, label=f"this code ({os.path.basename(os.path.normpath(out))})")
    for k in range(0, len(others) - 1, 2):
        t, x = run(others[k], D)
        ax.plot(t, x, lw=1, label=others[k + 1])
    ax.set_xlabel("t sqrt(g/D)")
    ax.set_ylabel("depth / D")
    ax.set_xlim(0, max(2.5, max(t) if t else 0))
    ax.set_ylim(0, None)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title("water entry of a cylinder, D = %.3g m, V0 = %.3g m/s" % (D, V0))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "penetration.png"), dpi=120)


if __name__ == "__main__":
    main()
