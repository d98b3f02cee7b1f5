#!/usr/bin/env python3
"""Strong and weak scaling of a distributed run, on paper (docs/scaling.md).

    /usr/bin/python3 studies/scaling/model.py [--rate R] [--rebuild B] [--passes F] [--summed S]
                                              [--particles N]

Each rank owns a cube of n = N / P particles, n^(1/3) spacings a side, inside the domain (26
neighbouring ranks: the worst case; a rank at the tank's walls has fewer). Its step costs:
  compute   (n + summed + F (halo - summed)) (1 + B) / R
                                         the copies within the rates width (Simulation::
                                         rates_width: S supports, dx and two skins; none where
                                         S = 0) are summed like its own particles (S = 0 for
                                         SPHERIC Test 2 with velocity Verlet: nothing reads a
                                         copy's sums; 1 with a loaded body and KGC, whose
                                         reactions read the corrected gradients the sums make);
                                         the other copies of the halo
                                         (Simulation::halo_width) are read, and cost only the
                                         passes over every particle, a share F of a particle's
                                         step; B the share a list built every step would add to
                                         one kept over steps (0: the halo and the list are kept)
  network   26 alpha + halo * record / beta + collectives * ceil(log2 P) * alpha
with halo = (n^(1/3) + 2 w)^3 - n^(1/3)^3 particles, w the halo width in spacings, a record of 215
bytes a particle (3D: its fields, the carried rates, the flags), alpha = 2 us and beta = 100 Gb/s.
The thin halo beside it is the design a step's exchange after each chained sum would give: one
support (2h, 2.66 dx, and the list's skin) deep, its copies read and never computed, k exchanges
of 80 bytes a particle per step (the fields a sum reads).
"""
import argparse
import math

ALPHA = 2e-6            # s, one message's latency
BETA = 100e9 / 8        # bytes/s
RECORD = 215            # bytes per particle in the deep halo's exchange (3D)
FIELDS = 80             # bytes per particle of the fields one sum reads (x, v, rho, p, m)
COLLECTIVES = 4         # per step: the dt's maxima, the state check, the exchange's sizes and layout
SUPPORT = 2 * 1.33      # 2h in spacings, h = 1.33 dx
DEPTH = 2               # velocity Verlet with generalized_wall: the fluid's sums + the walls' reach
SKIN = 0.1


def deep(n, P, rate, rebuild, passes, supports):
    L = n ** (1 / 3)
    w = DEPTH * SUPPORT + 1 + 2 * SKIN * SUPPORT
    halo = (L + 2 * w) ** 3 - L ** 3
    ws = supports * SUPPORT + 1 + 2 * SKIN * SUPPORT if supports > 0 else 0.0
    summed = (L + 2 * ws) ** 3 - L ** 3
    compute = (n + summed + passes * (halo - summed)) * (1 + rebuild) / rate
    network = 26 * ALPHA + halo * RECORD / BETA + COLLECTIVES * math.ceil(math.log2(max(P, 2))) * ALPHA
    return halo / n, compute, network


def thin(n, P, rate):
    L = n ** (1 / 3)
    w = SUPPORT * (1 + SKIN)
    halo = (L + 2 * w) ** 3 - L ** 3
    compute = n / rate
    network = DEPTH * (26 * ALPHA + halo * FIELDS / BETA) + COLLECTIVES * math.ceil(math.log2(max(P, 2))) * ALPHA
    return halo / n, compute, network


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("--rate", type=float, default=2.2e6, help="particle-steps per second of one core (3D)")
    a.add_argument("--rebuild", type=float, default=0.0, help="share a list built every step adds")
    a.add_argument("--passes", type=float, default=0.1, help="a read copy's cost, a share of a particle's step")
    a.add_argument("--summed", type=int, default=0, help="supports of the halo whose sums are made (rates_width)")
    a.add_argument("--particles", type=float, default=1e7)
    o = a.parse_args()
    N = o.particles
    print(f"strong scaling, N = {N:.0e} particles, {o.rate:.2e} particle-steps/s a core, rebuild +{o.rebuild:.0%}, "
          f"{o.summed} supports summed, "
          f"a read copy {o.passes:.0%} of a particle")
    print("| ranks | particles a rank | deep halo / own | step [ms] compute + network | efficiency | "
          "thin halo / own | step [ms] | efficiency |")
    print("|---|---|---|---|---|---|---|---|")
    t1 = N / o.rate
    for P in (8, 64, 512):
        n = N / P
        hd, cd, nd = deep(n, P, o.rate, o.rebuild, o.passes, o.summed)
        ht, ct, nt = thin(n, P, o.rate)
        print(f"| {P} | {n:.3g} | {hd:.2f} | {1e3 * cd:.1f} + {1e3 * nd:.2f} | {t1 / (P * (cd + nd)):.2f} | "
              f"{ht:.2f} | {1e3 * (ct + nt):.1f} | {t1 / (P * (ct + nt)):.2f} |")
    print()
    print("weak scaling, particles a rank fixed (efficiency against one rank of as many particles)")
    print("| particles a rank | deep halo / own | efficiency, 512 ranks | thin halo / own | efficiency, 512 ranks |")
    print("|---|---|---|---|---|")
    for n in (2e4, 2e5, 2e6):
        hd, cd, nd = deep(n, 512, o.rate, o.rebuild, o.passes, o.summed)
        ht, ct, nt = thin(n, 512, o.rate)
        print(f"| {n:.0e} | {hd:.2f} | {(n / o.rate) / (cd + nd):.2f} | {ht:.2f} | {(n / o.rate) / (ct + nt):.2f} |")


if __name__ == "__main__":
    main()
