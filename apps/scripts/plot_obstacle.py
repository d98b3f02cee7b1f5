#!/usr/bin/env python3
"""Probe pressures of one dam_break_obstacle run.

usage: plot_obstacle.py OUT_DIR [HO]
Writes OUT_DIR/P1.png and OUT_DIR/P2.png: pressure [kPa] against time [s] at the probes on the
obstacle's 45-degree face (no pressure data for this case were found, so there is no reference
curve; ../shared/data/README.md). HO, the obstacle height [m], only labels the scale rho g Ho.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sph_data import G, RHO, read_csv  # noqa: E402


def main():
    out = sys.argv[1]
    Ho = float(sys.argv[2]) if len(sys.argv) > 2 else 0.5
    p = read_csv(os.path.join(out, "probes.csv"))
    for probe in [k for k in p if k != "t"]:
        fig, ax = plt.subplots(figsize=(8, 3.8))
        ax.plot(p["t"], [x / 1000 for x in p[probe]], lw=0.9)
        ax.axhline(RHO * G * Ho / 1000, color="0.5", ls=":", lw=0.8, label="rho g Ho")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("p [kPa]")
        ax.set_title(f"dam break against a sharp-edged obstacle, probe {probe}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"{probe}.png"), dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    main()
