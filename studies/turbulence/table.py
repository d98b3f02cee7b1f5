#!/usr/bin/env python3
"""The turbulence models on the cases (studies/turbulence/run.sh): one table per case, a row per
model and resolution, each against its references and against turbulence = off at the same dx.

usage: table.py OUT [--findings]
- Dam break (OUT/dam_break_<model>_<dx>, and OUT/dam_break_<model>_free_slip_0.01): P1 at 0.16 m against De Courcy et al. 2024 (H/dx = 400)
  and P2 against Buchner 2002, the RMS of the window means of p* (studies/resolution/table.py's
  windows); the surge front x/H at t* = 1.0, 1.5, 2.0 (front.csv) against TrixiParticles' WCSPH
  at H/dx = 40 (the only front reference in data/experiments); the fluid's kinetic energy over
  m g H (energy.csv) at t* = 2.0 (before the impact at t* ~ 2.4), 3.0, 4.0 and 5.5.
- Obstacle (OUT/obstacle_<model>_<dx>): the peaks of P1 and P2's 10 ms running means and their
  times (studies/obstacle/compare_obstacle.py's measure); no measured pressures exist.
- Water entry (OUT/water_entry_<model>_<D/dx>): depth/D at t* = 0.5, 1.0, 1.9 against Sun et al.'s
  SPH and BEM, the RMS against Sun et al.'s SPH over t* 0-1.0 (the app's figure of merit), and the
  RMS of depth/D at Greenhow & Lin's four points within free flight (t* = 0.14, 0.84, 1.03, 1.88).
- Every row: steps, wall seconds per step, and that cost over turbulence = off's at the same dx
  (runs made one at a time: a measure of cost with whatever else the machine ran, not a benchmark),
  and fluid particles ever inside a solid.
"""
import importlib.util
import math
import os
import sys
import tomllib

here = os.path.dirname(os.path.abspath(__file__))
for sub in ("../water_entry", "../obstacle", "../../apps/scripts"):
    sys.path.insert(0, os.path.join(here, sub))
import compare_obstacle  # noqa: E402
import convergence  # noqa: E402
from sph_data import DATA, G, RHO, read_csv, window_means  # noqa: E402

# The dam break's windows and RMS as its resolution study defines them (a file also named table.py).
_spec = importlib.util.spec_from_file_location("resolution_table", os.path.join(here, "..", "resolution", "table.py"))
resolution = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(resolution)
WINDOWS, P2_WINDOWS, rms = resolution.WINDOWS, resolution.P2_WINDOWS, resolution.rms

MODELS = ("off", "mixing_length", "sps")
H, A = 0.6, 1.2  # the dam break's column: height and length [m]


def f(v, fmt="%.3f"):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else fmt % v


def run_summary(path):
    p = os.path.join(path, "summary.toml")
    if not os.path.exists(p):
        return None
    with open(p, "rb") as fh:
        return tomllib.load(fh)


def at(ts, ys, t):
    return convergence.interp(ts, ys, t)


def cost_cells(s, base):
    """steps, ms per step, ratio to off, ever inside."""
    ms = 1e3 * s["wall_seconds"] / s["steps"]
    ratio = ms / (1e3 * base["wall_seconds"] / base["steps"]) if base else None
    return [str(s["steps"]), f"{ms:.2f}", f(ratio, "%.2f"), str(s.get("fluid_ever_inside", "-"))]


def stopped(path):
    rc = os.path.join(path, "rc")
    return f"stopped (exit {open(rc).read().strip()})" if os.path.exists(rc) else "not run"


def dam_break_runs(out):
    """Each dam break run's measures, by (model label, dx)."""
    scale, ts_scale = RHO * G * H, math.sqrt(G / H)
    dc = read_csv(os.path.join(DATA, "damb_decourcy2024_dsph_h400_y160mm.csv"))
    ref_p1 = window_means(dc["t_star"], dc["p_star"], WINDOWS)
    b2 = read_csv(os.path.join(DATA, "damb_buchner2002_exp_P2_trixiparticles.csv"))
    ref_p2 = window_means(b2["time"], b2["P2"], P2_WINDOWS)
    mgh = RHO * A * H * G * H
    runs = [(m, dx, f"dam_break_{m}_{dx}", f"dam_break_off_{dx}") for dx in ("0.02", "0.01") for m in MODELS]
    runs += [(f"{m}, free-slip walls (to 0.55 s)", "0.01", f"dam_break_{m}_free_slip_0.01", "dam_break_off_free_slip_0.01")
             for m in ("off", "sps")]
    got = {}
    for m, dx, name, base_name in runs:
        path = os.path.join(out, name)
        s = run_summary(path)
        if not s:
            got[(m, dx)] = {"missing": stopped(path)}
            continue
        p = read_csv(os.path.join(path, "probes.csv"))
        ts = [t * ts_scale for t in p["t"]]
        front = read_csv(os.path.join(path, "front.csv"))
        ft = [t * ts_scale for t in front["t"]]
        e = read_csv(os.path.join(path, "energy.csv"))
        et = [t * ts_scale for t in e["t"]]
        got[(m, dx)] = {
            "p1_rms": rms(window_means(ts, [x / scale for x in p["P1"]], WINDOWS), ref_p1),
            "p2_rms": rms(window_means(ts, [x / scale for x in p["P2"]], P2_WINDOWS), ref_p2),
            "front": [at(ft, [x / H for x in front["x_front"]], t) for t in FRONT_T],
            "energy": [at(et, [x / mgh for x in e["kinetic_energy"]], t) for t in ENERGY_T],
            "cost": cost_cells(s, run_summary(os.path.join(out, base_name))),
        }
    return got


FRONT_T = (1.0, 1.5, 2.0)
ENERGY_T = (2.0, 3.0, 4.0, 5.5)


def trixi_front():
    fr = read_csv(os.path.join(DATA, "damb_trixiparticles_wcsph_h40_surge_front.csv"))
    return [at(fr["time"], fr["x"], t) for t in FRONT_T]


def dam_break(out):
    rows = ["| model | dx [m] | P1 RMS vs De Courcy | P2 RMS vs Buchner | "
            + " | ".join(f"front x/H, t* = {t}" for t in FRONT_T) + " | "
            + " | ".join(f"E_k / mgH, t* = {t}" for t in ENERGY_T)
            + " | steps | ms/step | cost / off | ever inside |",
            "|---" * (6 + len(FRONT_T) + len(ENERGY_T)) + "|---|---|",
            "| TrixiParticles WCSPH, H/dx = 40 | 0.015 | - | - | " + " | ".join(f(v) for v in trixi_front()) + " |"
            + " - |" * len(ENERGY_T) + " - | - | - | - |"]
    for (m, dx), r in dam_break_runs(out).items():
        if "missing" in r:
            rows.append(f"| {m} | {dx} | {r['missing']} |")
            continue
        rows.append(f"| {m} | {dx} | {f(r['p1_rms'])} | {f(r['p2_rms'])} | " + " | ".join(f(v) for v in r["front"])
                    + " | " + " | ".join(f(v) for v in r["energy"]) + " | " + " | ".join(r["cost"]) + " |")
    return "\n".join(rows)


def obstacle_runs(out):
    """Each obstacle run's 10 ms-mean peaks of P1 and P2 [kPa] and their times, by (model, dx)."""
    got = {}
    for dx in ("0.04", "0.02"):
        base = run_summary(os.path.join(out, f"obstacle_off_{dx}"))
        for m in MODELS:
            path = os.path.join(out, f"obstacle_{m}_{dx}")
            s = run_summary(path)
            if not s:
                got[(m, dx)] = {"missing": stopped(path)}
                continue
            p = read_csv(os.path.join(path, "probes.csv"))
            r = {"cost": cost_cells(s, base)}
            for probe in ("P1", "P2"):
                v, t = compare_obstacle.peak(p["t"], compare_obstacle.running_mean(p["t"], p[probe], 0.01))
                r[probe] = (v / 1e3, t)
            got[(m, dx)] = r
    return got


def obstacle(out):
    rows = ["| model | dx [m] | P1 peak, 10 ms mean [kPa] | at [s] | P2 peak, 10 ms mean [kPa] | at [s] "
            "| steps | ms/step | cost / off | ever inside |",
            "|---" * 10 + "|"]
    for (m, dx), r in obstacle_runs(out).items():
        if "missing" in r:
            rows.append(f"| {m} | {dx} | {r['missing']} |")
            continue
        rows.append(f"| {m} | {dx} | {r['P1'][0]:.2f} | {r['P1'][1]:.4f} | {r['P2'][0]:.2f} | {r['P2'][1]:.4f} | "
                    + " | ".join(r["cost"]) + " |")
    return "\n".join(rows)


WATER_T = (0.5, 1.0, 1.9)


def experiment_points():
    """Greenhow & Lin's points as Sun et al. re-plot them, less the two beyond free flight
    (depth/D <= 2.845 t* + t*^2/2), as the water entry's study takes them."""
    ex = convergence.reference("experimental")
    return [(t, d) for t, d in zip(*ex) if d <= 2.845 * t + t * t / 2]


def experiment_rms(run):
    pts = experiment_points()
    return math.sqrt(sum((at(*run, t) - d) ** 2 for t, d in pts) / len(pts))


def water_entry_runs(out):
    """Each water entry run's depth/D at WATER_T and RMS against Sun et al.'s SPH, by (model, D/dx)."""
    sph = convergence.reference("SPH")
    got = {}
    for res in ("11", "22"):
        base = run_summary(os.path.join(out, f"water_entry_off_{res}"))
        for m in MODELS:
            name = f"water_entry_{m}_{res}"
            s = run_summary(os.path.join(out, name))
            r = convergence.load(out, name) if s else None
            if not r:
                got[(m, res)] = {"missing": stopped(os.path.join(out, name))}
                continue
            got[(m, res)] = {"depth": [at(*r, t) for t in WATER_T], "rms": convergence.rms(*r, sph, 1.0),
                             "rms_exp": experiment_rms(r), "cost": cost_cells(s, base)}
    return got


def water_entry(out):
    sph, bem = convergence.reference("SPH"), convergence.reference("BEM")
    rows = ["| model | D/dx | " + " | ".join(f"depth/D, t* = {t}" for t in WATER_T)
            + " | RMS vs Sun SPH, t* 0-1.0 | RMS vs Greenhow & Lin | steps | ms/step | cost / off | ever inside |",
            "|---" * (len(WATER_T) + 8) + "|",
            "| Sun et al. 2018, delta+-SPH | 200 | " + " | ".join(f(at(*sph, t)) for t in WATER_T)
            + " | - | - | - | - | - | - |",
            "| Sun et al. 2018, BEM | - | " + " | ".join(f(at(*bem, t)) for t in WATER_T)
            + " | - | - | - | - | - | - |"]
    for (m, res), r in water_entry_runs(out).items():
        if "missing" in r:
            rows.append(f"| {m} | {res} | {r['missing']} |")
            continue
        rows.append(f"| {m} | {res} | " + " | ".join(f(v) for v in r["depth"]) + f" | {f(r['rms'], '%.4f')} | "
                    + f"{f(r['rms_exp'], '%.3f')} | " + " | ".join(r["cost"]) + " |")
    return "\n".join(rows)


def findings(out):
    """What the tables show, its numbers taken from the runs; a claim the runs no longer bear out
    is listed first, so that a rerun that changes them cannot leave the text wrong unseen."""
    db, ob, we = dam_break_runs(out), obstacle_runs(out), water_entry_runs(out)
    if any("missing" in r for g in (db, ob, we) for r in g.values()):
        return "(some runs of the study are missing: no findings)"
    wrong = []

    def claim(ok, text):
        if not ok:
            wrong.append(text)

    d = lambda m, dx: db[(m, dx)]  # noqa: E731
    ml, sps = "mixing_length", "sps"
    for dx in ("0.02", "0.01"):
        claim(d(ml, dx)["p1_rms"] > d("off", dx)["p1_rms"] and d(sps, dx)["p1_rms"] > d("off", dx)["p1_rms"],
              f"both models raise P1's error at dx = {dx} m")
    slow = {dx: [d("off", dx)["front"][2] - d(m, dx)["front"][2] for m in (ml, sps)] for dx in ("0.02", "0.01")}
    claim(all(a >= b for a, b in zip(slow["0.01"], slow["0.02"])), "each model slows the front at least as much at dx = 0.01 m as at 0.02 m")
    free = d("off, free-slip walls (to 0.55 s)", "0.01")["front"][2] - d("sps, free-slip walls (to 0.55 s)", "0.01")["front"][2]
    claim(free < 0.5 * slow["0.01"][1], "with free-slip walls sps slows the front by less than half as much")
    ob_change = max(abs(ob[(m, dx)]["P1"][0] / ob[("off", dx)]["P1"][0] - 1) for m in (ml, sps) for dx in ("0.04", "0.02"))
    we_change = max(abs(we[(m, r)]["depth"][k] - we[("off", r)]["depth"][k]) for m in (ml, sps) for r in ("11", "22")
                    for k in range(len(WATER_T)))
    claim(we_change < 0.025, "the water entry's depth moves by less than the references' 0.025 D")
    trixi = trixi_front()[2]
    claim(all(abs(d("off", dx)["front"][2] - trixi) < abs(d(m, dx)["front"][2] - trixi) for m in (ml, sps)
              for dx in ("0.02", "0.01")), "the front is nearest TrixiParticles' with the model off")
    claim(all(we[("off", r)][k] <= we[(m, r)][k] for m in (ml, sps) for r in ("11", "22") for k in ("rms", "rms_exp")),
          "the water entry's RMS against Sun et al.'s SPH and against the experiment is lowest with the model off")
    costs = [float(g[(m, k)]["cost"][2]) for g, keys in ((db, ("0.02", "0.01")), (ob, ("0.04", "0.02")), (we, ("11", "22")))
             for m in (ml, sps) for k in keys]
    e = lambda m, k: d(m, "0.01")["energy"][k]  # noqa: E731
    text = f"""**What the study shows.**

- *The dam break's wall pressure.* Both models move P1 away from De Courcy et al.'s converged
  windows: its RMS is {f(d("off", "0.02")["p1_rms"])} with the model off, {f(d(ml, "0.02")["p1_rms"])} with
  `mixing_length` and {f(d(sps, "0.02")["p1_rms"])} with `sps` at dx = 0.02 m, and {f(d("off", "0.01")["p1_rms"])},
  {f(d(ml, "0.01")["p1_rms"])}, {f(d(sps, "0.01")["p1_rms"])} at dx = 0.01 m: less at the finer spacing, as an eddy
  viscosity (C dx)^2 |S| falls with dx.
- *The surge front, and why.* The models slow the front along the floor: at t* = 2.0 it has
  reached {f(d("off", "0.01")["front"][2])} H with the model off at dx = 0.01 m (TrixiParticles
  {f(trixi_front()[2])} H), {f(d(ml, "0.01")["front"][2])} H with `mixing_length` and
  {f(d(sps, "0.01")["front"][2])} H with `sps`; the lag is {f(slow["0.02"][0])} and
  {f(slow["0.02"][1])} H at dx = 0.02 m, {f(slow["0.01"][0])} and {f(slow["0.01"][1])} H at 0.01 m:
  it does not fade with dx. It is mostly the walls' friction: with free-slip walls `sps` slows the
  front by {f(free)} H. Next to a no-slip wall the first fluid row's strain rate is of order U/dx
  (the wall's virtual particles carry about -U a spacing behind it), so nu_t ~ C^2 U dx, and the
  wall, which takes the stress of the fluid particle it meets, holds the fluid back with a stress
  nu_t |S| ~ C^2 U^2 whatever dx: a friction coefficient of a few C^2, a few hundredths with
  C = 0.1 (`mixing_length`) or Cs = 0.12 (`sps`), against about 0.003 for a turbulent boundary
  layer at these Reynolds numbers (10^6-10^7, the flat plate's 0.074 Re^-1/5). Neither model has
  a wall function (a damping of l toward the wall, or a log-law wall stress), so near a wall both
  overstate the friction at any resolution.
- *The kinetic energy.* The models take {f(100 * (1 - e(sps, 0) / e("off", 0)), "%.0f")}% of the flow's kinetic
  energy (`sps`, dx = 0.01 m) by t* = 2.0 and {f(100 * (1 - e(sps, 1) / e("off", 1)), "%.0f")}% by t* = 3.0, after the
  impact ({f(e("off", 1))} m g H with the model off, {f(e(ml, 1))} with `mixing_length`, {f(e(sps, 1))} with `sps`).
- *The obstacle and the water entry hardly move.* The obstacle's P1 peak changes by at most
  {f(100 * ob_change, "%.1f")}% at either dx: its impact lasts a few ms, too short for the eddy viscosity
  to act. The cylinder's depth moves by at most {f(we_change)} D at D/dx = 11 and 22, within the
  0.025 D by which Sun et al.'s SPH and BEM differ; its RMS against Sun et al.'s SPH goes from
  {f(we[("off", "22")]["rms"], "%.4f")} to {f(we[(ml, "22")]["rms"], "%.4f")} and {f(we[(sps, "22")]["rms"], "%.4f")} at D/dx = 22, and
  against Greenhow & Lin's points from {f(we[("off", "22")]["rms_exp"])} D to {f(we[(ml, "22")]["rms_exp"])} and
  {f(we[(sps, "22")]["rms_exp"])} D.
- *Cost.* A step costs {min(costs):.2f}-{max(costs):.2f} times as much with a model on (the strain
  rate is a pass over every pair before the fluid's sums, and the stress adds a term to each pair).
- *The default is `off`.* P1, the front and the cylinder's depth are nearest their references with
  the model off at both resolutions; P2's RMS against Buchner reads {f(d("off", "0.02")["p2_rms"])},
  {f(d(ml, "0.02")["p2_rms"])}, {f(d(sps, "0.02")["p2_rms"])} at dx = 0.02 m and
  {f(d("off", "0.01")["p2_rms"])}, {f(d(ml, "0.01")["p2_rms"])}, {f(d(sps, "0.01")["p2_rms"])} at 0.01 m (off,
  `mixing_length`, `sps`): no gain that holds at both resolutions. The wall friction
  the models add comes from the near-wall strain of a no-slip wall that no wall function tempers, and a step costs {min(costs):.2f}-{max(costs):.2f} times as much. The models
  stay for flows that need an eddy viscosity away from walls (a jet, a breaking wave's roller),
  with this caveat near walls.
"""
    if wrong:
        text = ("> **Stale.** These runs no longer bear out: " + "; ".join(wrong) +
                ". Read the tables, not the text.\n\n" + text)
    return text


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/turbulence"
    print("The dam break (P1, P2 as in its section; the front from front.csv, the kinetic energy "
          "from energy.csv):\n")
    print(dam_break(out))
    print("\nThe dam break against an obstacle:\n")
    print(obstacle(out))
    print("\nThe water entry (depth/D of the cylinder's lowest point, t* from first contact):\n")
    print(water_entry(out))
    if "--findings" in sys.argv:
        print("\n" + findings(out))


if __name__ == "__main__":
    main()
