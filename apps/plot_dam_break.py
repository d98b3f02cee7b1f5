#!/usr/bin/env python3
"""Figures of a dam_break run: probe pressures against Buchner (2002) and Marrone et al. (2011).

usage: plot_dam_break.py OUT_DIR [H]
Writes OUT_DIR/P1.png, OUT_DIR/P2.png, ... (one per probe column of probes.csv), with
t* = t sqrt(g/H) and p* = p / (rho g H), and OUT_DIR/front.png when front.csv exists.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sph_data import DATA, G, RHO, read_csv  # noqa: E402


def main():
    out = sys.argv[1]
    H = float(sys.argv[2]) if len(sys.argv) > 2 else 0.6
    probes = read_csv(os.path.join(out, "probes.csv"))
    ts = [t * (G / H) ** 0.5 for t in probes["t"]]
    for name in [c for c in probes if c != "t"]:
        fig, ax = plt.subplots(figsize=(8, 4))
        ax.plot(ts, [p / (RHO * G * H) for p in probes[name]], lw=1, label="this code")
        exp = os.path.join(DATA, f"damb_buchner2002_exp_{name}_trixiparticles.csv")
        if os.path.exists(exp):
            e = read_csv(exp)
            ax.plot(e["time"], e[name], "ko", ms=3, label="Buchner 2002 (experiment)")
        ref = os.path.join(DATA, f"damb_marrone2011_dsph_{name}_trixiparticles.csv")
        if os.path.exists(ref):
            m = read_csv(ref)
            ax.plot(m["time"], m["h320"], "r--", lw=1, label="Marrone 2011 delta-SPH, H/dx = 320")
        ax.set_xlabel("t (g/H)^1/2")
        ax.set_ylabel("p / (rho g H)")
        ax.set_title(f"dam break, probe {name}")
        ax.set_xlim(0, max(ts) if ts else 1)
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"{name}.png"), dpi=120)
        plt.close(fig)
    front = os.path.join(out, "front.csv")
    if os.path.exists(front):
        f = read_csv(front)
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot([t * (G / H) ** 0.5 for t in f["t"]], [x / H for x in f["x_front"]])
        ax.set_xlabel("t (g/H)^1/2")
        ax.set_ylabel("x_front / H")
        ax.set_title("dam break, surge front")
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "front.png"), dpi=120)
        plt.close(fig)


if __name__ == "__main__":
    main()
