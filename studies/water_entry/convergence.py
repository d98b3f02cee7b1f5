#!/usr/bin/env python3
"""Tables and figure of the water entry's convergence study (studies/water_entry/convergence.sh).

usage: convergence.py OUT [--png FILE] [--csv FILE]
OUT holds the study's runs (base_11, base_22, base_44, small_*, and the one-change runs at
D/dx = 22). Prints Markdown:
  1. depth/D at t sqrt(g/D) = 0.25 ... 1.9 from first contact for every run, beside Sun et al.
     2018's delta+-SPH (D/dx = 200), their BEM curve and Greenhow & Lin's points as Sun et al.
     re-plot them, and the RMS error against Sun et al.'s SPH over t* in [0, 1.0] and [0, 1.9]
     as the app computes it (validation.toml: divided by their depth at the window's end), and
     the fluid particles found inside a solid at any step (summary.toml);
  2. the observed order of convergence p = log2((f1 - f2) / (f2 - f3)) of three runs, each dx
     half the last, at each time, and Richardson's extrapolation f3 + (f3 - f2) / (2^p - 1)
     (only where the differences keep their sign, else the sequence is not in its asymptotic range
     and no extrapolation is given); also with p = 1 fixed, the order a boundary treatment with
     first-order wall errors gives;
  3. the change in depth/D from base_22 of each one-change run.
With --png, draws the default's series, its extrapolation and the references, and the
differences from Sun et al.'s SPH. With --csv, writes the extrapolated curve.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "scripts"))
from sph_data import DATA, G, contact_time, read_csv  # noqa: E402

D = 0.11
T_STARS = (0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 1.9)
CHANGES = (("c0_80_22", "c0 = 80 m/s (40)"),
           ("pc_22", "time_scheme = predictor_corrector (velocity_verlet)"),
           ("strict_22", "repulsion = always, virtual_pressure = interpolated (the paper's)"),
           ("gw_22", "boundary = generalized_wall (coupled_dynamic)"),
           ("narrow_22", "tank 1.0 m long (2.0 m)"),
           ("small_22", "tank 1.0 m long, water 0.3 m deep (2.0 m, 0.5 m)"),
           ("deep_22", "water 1.0 m deep (0.5 m)"),
           ("gap_22", "body.gap = dx/2, first contact in flight (0)"),
           ("alpha_0.04_22", "alpha = 0.04 (0.08)"),
           ("alpha_0.02_22", "alpha = 0.02 (0.08)"),
           ("density_1050_22", "body.density = 1050 kg/m^3 (1000)"),
           ("rs_0.5_22", "repulsion_scale = 0.5 (1)"))


def reference(name):
    r = read_csv(os.path.join(DATA, f"waterentry_sun2018_rho1000_{name}_adepu.csv"))
    pts = sorted(zip(r["t_nondim"], r["penetration_over_D"]))
    return [p[0] for p in pts], [p[1] for p in pts]


def interp(xs, ys, x):
    if not xs or x < xs[0] or x > xs[-1]:
        return float("nan")
    for k in range(1, len(xs)):
        if xs[k] >= x:
            w = (x - xs[k - 1]) / (xs[k] - xs[k - 1]) if xs[k] > xs[k - 1] else 0.0
            return ys[k - 1] + w * (ys[k] - ys[k - 1])
    return ys[-1]


def load(out, name):
    path = os.path.join(out, name, "penetration.csv")
    if not os.path.exists(os.path.join(out, name, "summary.toml")):
        return None
    pen = read_csv(path)
    t0 = contact_time(pen["t"], pen["depth"])
    s = (G / D) ** 0.5
    return [(t - t0) * s for t in pen["t"]], [d / D for d in pen["depth"]]


def summary(out, name):
    vals = {}
    for f in ("case.toml", "summary.toml"):
        for line in open(os.path.join(out, name, f)):
            if "=" in line.split("#")[0]:
                k, v = (x.strip() for x in line.split("#")[0].split("=", 1))
                vals[k] = v.strip('"')
    return vals


def rms(ts, ds, ref, t_max):
    """RMS of depth/D less the reference over t* in [0, t_max], divided by the reference's depth/D
    at t_max: the app's figure of merit (validation.toml); None for a run that ends before t_max."""
    if ts[-1] < t_max:
        return None
    e = [(d - interp(*ref, t)) ** 2 for t, d in zip(ts, ds) if 0 <= t <= t_max + 1e-9]
    return math.sqrt(sum(e) / len(e)) / interp(*ref, t_max)


def fmt(x, f="%.3f"):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f % x


def richardson(f1, f2, f3):
    """Observed order and extrapolated value of three values at dx, dx/2, dx/4."""
    d12, d23 = f1 - f2, f2 - f3
    if any(math.isnan(v) for v in (f1, f2, f3)) or d23 == 0 or d12 * d23 <= 0:
        return None, None
    p = math.log2(d12 / d23)
    if p <= 0:
        return p, None
    return p, f3 + (f3 - f2) / (2 ** p - 1)


def main():
    args = sys.argv[1:]
    opts = {}
    for key in ("--png", "--csv"):
        if key in args:
            k = args.index(key)
            opts[key] = args[k + 1]
            del args[k:k + 2]
    if len(args) != 1:
        sys.exit(__doc__)
    out = args[0]
    refs = {n: reference(n) for n in ("SPH", "BEM", "experimental")}
    runs = {n: load(out, n) for n in sorted(os.listdir(out)) if os.path.isdir(os.path.join(out, n))}
    runs = {n: r for n, r in runs.items() if r}

    head = ("| run | D/dx | particles | steps | wall [s] | " + " | ".join(f"t*={t}" for t in T_STARS) +
            " | RMS t* 0-1.0 | RMS t* 0-1.9 | ever inside |")
    print("Depth/D of the cylinder's lowest point below the undisturbed surface, t* = t sqrt(g/D) from "
          "first contact.\n")
    print(head)
    print("|---" * (8 + len(T_STARS)) + "|")
    for n, (ts, ds) in runs.items():
        s = summary(out, n)
        dx = float(s.get("dx", "nan")) if "dx" in s else float("nan")
        print(f"| {n} | {D / dx:.0f} | {s.get('particles', '?')} | {s.get('steps', '?')} | "
              f"{float(s.get('wall_seconds', 'nan')):.0f} | " +
              " | ".join(fmt(interp(ts, ds, t)) for t in T_STARS) +
              f" | {fmt(rms(ts, ds, refs['SPH'], 1.0), '%.4f')} | {fmt(rms(ts, ds, refs['SPH'], 1.9), '%.4f')} | "
              f"{s.get('fluid_ever_inside', '?')} |")
    for n, label in (("SPH", "Sun et al. 2018, delta+-SPH"), ("BEM", "Sun et al. 2018, BEM")):
        xs, ys = refs[n]
        print(f"| {label} | {'200' if n == 'SPH' else '-'} | | | | " +
              " | ".join(fmt(interp(xs, ys, t)) for t in T_STARS) + " | | | |")
    ex = refs["experimental"]
    print("\nGreenhow & Lin's points as Sun et al. re-plot them (t*, depth/D): " +
          ", ".join(f"({a:.2f}, {b:.2f})" for a, b in zip(*ex)) +
          " (the two at t* = 0.28 and 0.37 lie beyond free flight, depth/D <= 2.845 t* + t*^2/2).")

    extrapolated = {}
    for series, names in (("default tank, D/dx = 11, 22, 44", ("base_11", "base_22", "base_44")),
                          ("tank 1.0 m long (water 0.5 m deep), D/dx = 22, 44, 88",
                           ("narrow_22", "narrow_44", "narrow_88"))):
        if not all(n in runs for n in names):
            continue
        print(f"\nObserved order and Richardson extrapolation, {series}:\n")
        print("| t* | " + " | ".join(names) + " | order p | extrapolated | with p = 1 | Sun SPH | BEM |")
        print("|---" * (6 + len(names)) + "|")
        ext = []
        for t in T_STARS:
            f = [interp(*runs[n], t) for n in names]
            if any(math.isnan(v) for v in f):
                continue
            p, fx = richardson(*f)
            f1x = f[2] + (f[2] - f[1])
            ext.append((t, fx, f1x))
            print(f"| {t} | " + " | ".join(fmt(v) for v in f) + f" | {fmt(p, '%.2f')} | {fmt(fx)} | "
                  f"{fmt(f1x)} | {fmt(interp(*refs['SPH'], t))} | {fmt(interp(*refs['BEM'], t))} |")
        extrapolated[names] = ext

    if "base_22" in runs:
        print("\nOne change at a time at D/dx = 22 (the default's other keys): depth/D minus the "
              "default's (base_22):\n")
        print("| change (default) | " + " | ".join(f"t*={t}" for t in T_STARS) + " |")
        print("|---" * (1 + len(T_STARS)) + "|")
        b = runs["base_22"]
        for n, label in CHANGES:
            if n not in runs:
                continue
            print(f"| {label} | " + " | ".join(
                fmt(interp(*runs[n], t) - interp(*b, t), "%+.3f") for t in T_STARS) + " |")

    key = ("base_11", "base_22", "base_44")
    if "--csv" in opts and key in extrapolated:
        with open(opts["--csv"], "w") as f:
            f.write("# Richardson extrapolation of the water entry's depth/D from D/dx = 11, 22, 44 "
                    "(studies/water_entry/convergence.py)\nt_star,depth_over_D,depth_over_D_p1\n")
            for t, fx, f1x in extrapolated[key]:
                f.write(f"{t},{'' if fx is None else '%.4f' % fx},{f1x:.4f}\n")
    if "--png" in opts:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.6))
        for n, style, label in (("SPH", "b--", "Sun et al. 2018, $\\delta^+$-SPH, D/dx = 200"),
                                ("BEM", "g:", "Sun et al. 2018, BEM")):
            a1.plot(*refs[n], style, label=label)
            if n == "BEM":
                xs = [t for t in refs["BEM"][0] if t >= 0]
                a2.plot(xs, [interp(*refs["BEM"], t) - interp(*refs["SPH"], t) for t in xs], style, label=label)
        ok = [(t, d) for t, d in zip(*ex) if d <= 2.845 * t + t * t / 2]
        bad = [(t, d) for t, d in zip(*ex) if d > 2.845 * t + t * t / 2]
        a1.plot(*zip(*ok), "ks", mfc="none", label="Greenhow & Lin 1983 (re-plotted by Sun et al.)")
        if bad:
            a1.plot(*zip(*bad), "x", color="0.6", label="the same, beyond free flight (not used)")
        for n in ("base_11", "base_22", "base_44", "narrow_88"):
            if n in runs:
                lab = f"this code, D/dx = {n.split('_')[1]}" + (", tank 1.0 m long" if n.startswith("narrow") else "")
                a1.plot(*runs[n], lw=1.2, label=lab)
                ts = [t for t in runs[n][0] if 0 <= t <= refs["SPH"][0][-1]]
                a2.plot(ts, [interp(*runs[n], t) - interp(*refs["SPH"], t) for t in ts], lw=1.2, label=lab)
        if key in extrapolated:
            # With p = 1, the order of the artificial viscosity and the repulsion's reach (the
            # observed order is below 0.5 everywhere: not yet asymptotic; the table has both).
            pts = [(t, f1x) for t, _, f1x in extrapolated[key]]
            a1.plot(*zip(*pts), "r*", ms=9, label="Richardson with p = 1 (D/dx = 11, 22, 44)")
            a2.plot([t for t, _ in pts], [fx - interp(*refs["SPH"], t) for t, fx in pts], "r*", ms=9,
                    label="Richardson with p = 1")
        a1.set_xlabel("t sqrt(g/D)")
        a1.set_ylabel("depth / D")
        a1.set_xlim(0, 2.0)
        a1.set_ylim(0, None)
        a1.grid(alpha=0.3)
        a1.legend(fontsize=7, loc="upper left")
        a2.axhline(0, color="b", ls="--", lw=0.8)
        a2.set_xlabel("t sqrt(g/D)")
        a2.set_ylabel("depth/D minus Sun et al.'s SPH")
        a2.set_xlim(0, 2.0)
        a2.grid(alpha=0.3)
        a2.legend(fontsize=7, loc="upper left")
        fig.tight_layout()
        fig.savefig(opts["--png"], dpi=120)


if __name__ == "__main__":
    main()
