#!/usr/bin/env python3
"""Figures of a dam_break run: probe pressures against the references of each probe's height.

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


# The references each probe is compared with, and where the convention comes from
# (studies/resolution/results.md):
# at 0.16 m (P1) the converged 2D solution, De Courcy et al. 2024 (delta-SPH, H/dx = 400, 8.4 mm
# face) and TrixiParticles' WCSPH run at the same height; Buchner's P1 curve (as digitised from
# Marrone et al. 2011) at 0.12 m = 0.2 H (P1_buchner), where PySPH and SPHinXsys read it; the low
# sensors against TrixiParticles' H/dx = 400 run at 6, 30, 60 mm (De Courcy's positions).
REFERENCES = {
    "P1": [("damb_decourcy2024_dsph_h400_y160mm.csv", "t_star", "p_star", ("-", "r"),
            "De Courcy et al. 2024, delta-SPH H/dx = 400, at 0.16 m (converged 2D)"),
           ("damb_trixiparticles_wcsph_h40_P4.csv", "time", "p", ("-", "0.5"),
            "TrixiParticles WCSPH H/dx = 40, at 0.16 m")],
    "P1_buchner": [("damb_buchner2002_exp_P1_trixiparticles.csv", "time", "P1", ("o", "k"),
                    "Buchner 2002 P1 (experiment), compared at 0.12 m as PySPH and SPHinXsys do"),
                   ("damb_marrone2011_dsph_P1_trixiparticles.csv", "time", "h320", ("--", "r"),
                    "Marrone et al. 2011 delta-SPH, H/dx = 320")],
    "P1_face90": [("damb_buchner2002_exp_P1_trixiparticles.csv", "time", "P1", ("o", "k"),
                   "Buchner 2002 P1 (experiment), its 90 mm face centred at 0.16 m"),
                  ("damb_decourcy2024_dsph_h400_y160mm.csv", "t_star", "p_star", ("-", "r"),
                   "De Courcy et al. 2024 at 0.16 m (8.4 mm face)")],
    "P2": [("damb_buchner2002_exp_P2_trixiparticles.csv", "time", "P2", ("o", "k"), "Buchner 2002 (experiment)"),
           ("damb_marrone2011_dsph_P2_trixiparticles.csv", "time", "h320", ("--", "r"),
            "Marrone et al. 2011 delta-SPH, H/dx = 320")],
    "W6": [("damb_trixiparticles_wcsph_h400_P1.csv", "time", "p", ("-", "0.5"), "TrixiParticles WCSPH H/dx = 400, at 6 mm")],
    "W30": [("damb_trixiparticles_wcsph_h400_P2.csv", "time", "p", ("-", "0.5"), "TrixiParticles WCSPH H/dx = 400, at 30 mm")],
    "W60": [("damb_trixiparticles_wcsph_h400_P3.csv", "time", "p", ("-", "0.5"), "TrixiParticles WCSPH H/dx = 400, at 60 mm")],
}


def main():
    out = sys.argv[1]
    H = float(sys.argv[2]) if len(sys.argv) > 2 else 0.6
    probes = read_csv(os.path.join(out, "probes.csv"))
    ts = [t * (G / H) ** 0.5 for t in probes["t"]]
    for name in [c for c in probes if c != "t"]:
        fig, ax = plt.subplots(figsize=(8, 4))
        ax.plot(ts, [p / (RHO * G * H) for p in probes[name]], lw=1, label="this code")
        for file, tcol, pcol, style, label in REFERENCES.get(name, []):
            r = read_csv(os.path.join(DATA, file))
            ax.plot(r[tcol], r[pcol], style[0], ms=3, lw=1, color=style[1], label=label)
        ax.set_xlabel("t (g/H)^1/2")
        ax.set_ylabel("p / (rho g H)")
        ax.set_title(f"dam break, probe {name}")
        ax.set_xlim(0, max(ts) if ts else 1)
        ax.set_ylim(-0.5, 3.0)  # impact spikes run off the top; the plateaus are the comparison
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
