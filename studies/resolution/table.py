#!/usr/bin/env python3
"""The dam break's resolution study: window means of the wall probes against their
references, at each dx, for every treatment, and the observed order of convergence of the RMS.

usage: table.py [--out out] [--H 0.6] [--write]
--write puts the tables into studies/resolution/results.md between its markers instead of
printing them (studies/validate.sh prints them into docs/validation.md).
Reads out/res_<treatment>_<dx>/probes.csv (studies/resolution/run.sh). For each run:
- P1 (y = 0.16 m, 8.4 mm face): mean p* over t* 2.6-2.8, 2.8-3.0, 3.0-3.5, 3.5-4.5, 4.5-5.5 and
  the RMS of their difference from the same windows of De Courcy et al. 2024 (delta-SPH,
  H/dx = 400, read at 0.16 m: the converged 2D answer there);
- P1_buchner (y = 0.12 m, where PySPH and SPHinXsys put the probe they compare with Buchner's P1)
  against Buchner 2002's P1, same windows, RMS;
- P2 (y = 0.584 m) against Buchner 2002's P2, windows 3.5-4.5 and 4.5-5.5 (it is wetted from
  t* ~ 3.1), RMS;
- P1_face90: P1 read over Buchner's own 90 mm face centred at 0.16 m, mean over t* 3.5-5.5;
- the observed order of convergence of each RMS between successive halvings of dx,
  log2(RMS(2 dx) / RMS(dx)) (undefined where the RMS does not fall).
Variants (run.sh with PREFIX=res_<variant>) appear under their label in LABELS.
A run that stopped early is marked with the t* it reached; its windows past that are blank.
"""
import argparse
import glob
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "apps", "scripts"))
from sph_data import DATA, G, RHO, read_csv, window_means  # noqa: E402

# Runs named out/res_<name>_<dx>; a name that is not a treatment's is a variant (run.sh's PREFIX).
LABELS = {
    "generalized_wall": "generalized_wall (the default)",
    "noslipcont_generalized_wall": "generalized_wall, the settings before 2026-12-17 (no-slip velocity in "
                                   "continuity, wall artificial viscosity)",
    "noslipcont_coupled_dynamic": "coupled_dynamic, the settings before 2026-12-17 (no-slip velocity in "
                                  "continuity, wall artificial viscosity)",
}
WINDOWS = [(2.6, 2.8), (2.8, 3.0), (3.0, 3.5), (3.5, 4.5), (4.5, 5.5)]
P2_WINDOWS = [(3.5, 4.5), (4.5, 5.5)]


def rms(ours, ref):
    got = [(m, r) for m, r in zip(ours, ref) if m is not None and r is not None]
    if len(got) < len(ref):
        return None  # a run that stopped before the last window has no comparable RMS
    return math.sqrt(sum((m - r) ** 2 for m, r in got) / len(got))


def noise(ts, ps, lo=3.5, hi=5.5, half=0.125):
    """RMS of p* less its running mean over t* +- 0.125, over t* in [lo, hi] (the P1 noise of
    studies/treatments/compare_treatments.py): how smooth the wall pressure is."""
    if not ts or ts[-1] < hi:
        return None
    sq, a, b, s = [], 0, 0, 0.0
    for t, y in zip(ts, ps):
        while b < len(ts) and ts[b] <= t + half:
            s += ps[b]
            b += 1
        while ts[a] < t - half:
            s -= ps[a]
            a += 1
        if lo <= t <= hi:
            sq.append((y - s / (b - a)) ** 2)
    return math.sqrt(sum(sq) / len(sq))


def order(coarse, fine):
    if coarse is None or fine is None or fine <= 0 or coarse <= fine:
        return None
    return math.log2(coarse / fine)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out")
    ap.add_argument("--H", type=float, default=0.6)
    ap.add_argument("--write", action="store_true", help="write the tables into the docs")
    a = ap.parse_args()
    scale, tscale = RHO * G * a.H, math.sqrt(G / a.H)
    dc = read_csv(os.path.join(DATA, "damb_decourcy2024_dsph_h400_y160mm.csv"))
    ref_p1 = window_means(dc["t_star"], dc["p_star"], WINDOWS)
    b1 = read_csv(os.path.join(DATA, "damb_buchner2002_exp_P1_trixiparticles.csv"))
    ref_b1 = window_means(b1["time"], b1["P1"], WINDOWS)
    b2 = read_csv(os.path.join(DATA, "damb_buchner2002_exp_P2_trixiparticles.csv"))
    ref_b2 = window_means(b2["time"], b2["P2"], P2_WINDOWS)

    runs = {}
    for path in sorted(glob.glob(os.path.join(a.out, "res_*_*"))):
        if not os.path.isdir(path):
            continue
        name = os.path.basename(path)[4:]
        treatment, dx = name.rsplit("_", 1)
        probes = os.path.join(path, "probes.csv")
        if not os.path.exists(probes):
            continue
        p = read_csv(probes)
        ts = [t * tscale for t in p["t"]]
        star = lambda c: [x / scale for x in p[c]]  # noqa: E731
        r = {"t_end": ts[-1], "finished": os.path.exists(os.path.join(path, "summary.toml"))}
        r["p1"] = window_means(ts, star("P1"), WINDOWS)
        r["noise"] = noise(ts, star("P1"))
        r["rms_p1"] = rms(r["p1"], ref_p1)
        r["b1"] = window_means(ts, star("P1_buchner"), WINDOWS)
        r["rms_b1"] = rms(r["b1"], ref_b1)
        r["b2"] = window_means(ts, star("P2"), P2_WINDOWS)
        r["rms_b2"] = rms(r["b2"], ref_b2)
        r["face90"] = window_means(ts, star("P1_face90"), [(3.5, 5.5)])[0] if "P1_face90" in p else None
        inside = None
        if r["finished"]:
            for line in open(os.path.join(path, "summary.toml")):
                if line.startswith("fluid_ever_inside"):
                    inside = line.split("=")[1].strip()
        r["inside"] = inside
        runs.setdefault(LABELS.get(treatment, treatment), {})[float(dx)] = r

    out = []
    f = lambda v: "-" if v is None else f"{v:.3f}"  # noqa: E731
    out.append("P1 at 0.16 m against De Courcy et al. 2024 (H/dx = 400), window means of p*:\n")
    out.append("| treatment | dx [m] | H/dx | ever inside | " + " | ".join(f"{lo}-{hi}" for lo, hi in WINDOWS)
          + " | RMS | order |")
    out.append("|---" * (len(WINDOWS) + 6) + "|")
    out.append("| De Courcy et al. 2024 | - | 400 | - | " + " | ".join(f(v) for v in ref_p1) + " | - | - |")
    for treatment in sorted(runs):
        prev = None
        for dx in sorted(runs[treatment], reverse=True):
            r = runs[treatment][dx]
            inside = r["inside"] if r["finished"] else f"stopped at t* = {r['t_end']:.2f}"
            o = order(prev, r["rms_p1"]) if prev is not None else None
            out.append(f"| {treatment} | {dx:g} | {0.6 / dx:.0f} | {inside} | " + " | ".join(f(v) for v in r["p1"])
                  + f" | {f(r['rms_p1'])} | {'-' if o is None else f'{o:.2f}'} |")
            prev = r["rms_p1"]
    out.append("\nBuchner 2002's P1 against our P1_buchner (0.12 m), P2 (0.584 m) against Buchner's P2, "
          "and P1 over Buchner's 90 mm face (window means of p*):\n")
    out.append("| treatment | dx [m] | " + " | ".join(f"P1_buchner {lo}-{hi}" for lo, hi in WINDOWS)
          + " | RMS | order | " + " | ".join(f"P2 {lo}-{hi}" for lo, hi in P2_WINDOWS)
          + " | RMS | order | P1_face90 3.5-5.5 |")
    out.append("|---" * (len(WINDOWS) + len(P2_WINDOWS) + 7) + "|")
    out.append("| Buchner 2002 | - | " + " | ".join(f(v) for v in ref_b1) + " | - | - | "
          + " | ".join(f(v) for v in ref_b2) + " | - | - | - |")
    for treatment in sorted(runs):
        prev1 = prev2 = None
        for dx in sorted(runs[treatment], reverse=True):
            r = runs[treatment][dx]
            o1 = order(prev1, r["rms_b1"]) if prev1 is not None else None
            o2 = order(prev2, r["rms_b2"]) if prev2 is not None else None
            out.append(f"| {treatment} | {dx:g} | " + " | ".join(f(v) for v in r["b1"]) + f" | {f(r['rms_b1'])} | "
                  + ("-" if o1 is None else f"{o1:.2f}") + " | " + " | ".join(f(v) for v in r["b2"])
                  + f" | {f(r['rms_b2'])} | " + ("-" if o2 is None else f"{o2:.2f}") + f" | {f(r['face90'])} |")
            prev1, prev2 = r["rms_b1"], r["rms_b2"]

    full = "\n".join(out)
    # The summary: one row per treatment, the RMS of each comparison at each dx.
    dxs = sorted({dx for t in runs for dx in runs[t]}, reverse=True)
    summary = ["| treatment | " + " | ".join(f"P1 vs De Courcy, dx = {dx:g}" for dx in dxs) + " | "
               + " | ".join(f"P2 vs Buchner, dx = {dx:g}" for dx in dxs) + " | "
               + " | ".join(f"P1 noise, dx = {dx:g}" for dx in dxs) + " | ever inside |",
               "|---" * (3 * len(dxs) + 2) + "|"]
    for treatment in sorted(runs):
        r = runs[treatment]
        cell = lambda dx, key: f(r[dx][key]) if dx in r else "not run"  # noqa: E731
        inside = sorted({r[dx]["inside"] if r[dx]["finished"] else "stopped" for dx in r})
        summary.append(f"| {treatment} | " + " | ".join(cell(dx, "rms_p1") for dx in dxs) + " | "
                       + " | ".join(cell(dx, "rms_b2") for dx in dxs) + " | "
                       + " | ".join(cell(dx, "noise") for dx in dxs) + f" | {', '.join(inside)} |")
    summary = "\n".join(summary)
    if not a.write:
        print(full + "\n\n" + summary)
        return
    # docs/validation.md is written whole by studies/validate.sh, which prints these tables there.
    write_between(os.path.join(here, "results.md"), full + "\n\n" + summary)


BEGIN = "<!-- resolution tables: studies/resolution/table.py --write -->"
END = "<!-- end of resolution tables -->"


def write_between(path, text):
    doc = open(path).read()
    if BEGIN not in doc or END not in doc:
        sys.exit(f"{path}: no '{BEGIN}' ... '{END}' markers to write the tables between")
    head, rest = doc.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    open(path, "w").write(head + BEGIN + "\n" + text + "\n" + END + tail)
    print(f"wrote {path}")

if __name__ == "__main__":
    main()
