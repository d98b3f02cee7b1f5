#!/usr/bin/env python3
"""Probes and water heights of one dam_break_3d run against the SPHERIC Test 2 experiment.

usage: plot_dam_break_3d.py OUT_DIR [FIGURE_DIR [PREFIX]]
Writes FIGURE_DIR (default OUT_DIR)/PREFIXP1.png ... P8.png and H1.png ... H4.png (each run's probe
against Kleefsman et al. 2005's MARIN measurement), and OUT_DIR/validation.csv: per probe the peak
of its 10 ms centred running mean and its time, the mean over the 1.5 s after impact, for the run
and the experiment, and the RMS of the difference of the two 10 ms means at the experiment's
samples (1 ms) up to the run's end. Impact: the first time P1's 10 ms mean exceeds 2 kPa, in
each series separately (the experiment's is 0.40 s); the 1.5 s window starts there for every
probe of that series.
"""
import bisect
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from sph_data import DATA, read_csv  # noqa: E402

EXPERIMENT = "spheric_test2_kleefsman2005_exp.csv"
WINDOW = 0.01  # running-mean window [s]: the water-hammer spikes of a weakly compressible run
AFTER = 1.5  # [s] of the mean after impact
IMPACT = 2000.0  # [Pa] on P1's running mean


def running_mean(t, v, window):
    """Centred running mean over `window` seconds (two pointers; samples need not be uniform)."""
    out, lo, hi, s = [], 0, 0, 0.0
    for ti in t:
        while hi < len(t) and t[hi] <= ti + window / 2:
            s += v[hi]
            hi += 1
        while t[lo] < ti - window / 2:
            s -= v[lo]
            lo += 1
        out.append(s / (hi - lo))
    return out


def interp(t, v, x):
    k = bisect.bisect_left(t, x)
    if k <= 0:
        return v[0]
    if k >= len(t):
        return v[-1]
    a = (x - t[k - 1]) / (t[k] - t[k - 1])
    return v[k - 1] + a * (v[k] - v[k - 1])


def impact_time(t, p1m):
    for ti, p in zip(t, p1m):
        if p > IMPACT:
            return ti
    return None


def window_mean(t, v, t0, t1):
    vals = [x for ti, x in zip(t, v) if t0 <= ti <= t1]
    return sum(vals) / len(vals) if vals else float("nan")


def main():
    out = sys.argv[1]
    figdir = sys.argv[2] if len(sys.argv) > 2 else out
    prefix = sys.argv[3] if len(sys.argv) > 3 else ""
    os.makedirs(figdir, exist_ok=True)
    exp = read_csv(os.path.join(DATA, EXPERIMENT))
    run = read_csv(os.path.join(out, "probes.csv"))
    heights_file = os.path.join(out, "heights.csv")
    if os.path.exists(heights_file):
        h = read_csv(heights_file)
        for k in h:
            if k != "t":
                run[k] = h[k]  # sampled with the probes: the same times
    t_end = run["t"][-1]
    title = ""
    case = os.path.join(out, "case.toml")
    if os.path.exists(case):  # the run's dx and boundary, for the figure titles
        keys = dict(l.split("#")[0].split("=", 1) for l in open(case) if "=" in l.split("#")[0] and not l.startswith("["))
        keys = {k.strip(): v.strip().strip('"') for k, v in keys.items()}
        title = f"dx = {keys.get('dx', '?')} m, {keys.get('boundary', '?')}"
    names = [k for k in run if k != "t"]
    means = {k: running_mean(run["t"], run[k], WINDOW) for k in names}
    emeans = {k: running_mean(exp["t"], exp[k], WINDOW) for k in names if k in exp}
    ti_run = impact_time(run["t"], means["P1"]) if "P1" in means else None
    ti_exp = impact_time(exp["t"], emeans["P1"])
    rows = ["probe,unit,peak,peak_time,mean_after_impact,exp_peak,exp_peak_time,exp_mean_after_impact,rms,rms_until"]
    for k in names:
        pressure = k.startswith("P")
        scale, unit = (1000.0, "kPa") if pressure else (1.0, "m")
        m = means[k]
        j = max(range(len(m)), key=lambda i: m[i])
        fig, ax = plt.subplots(figsize=(8, 3.8))
        if k in exp:
            em = emeans[k]
            # The experiment up to the run's end, for the peak, the RMS and the mean alike.
            n = bisect.bisect_right(exp["t"], t_end)
            je = max(range(n), key=lambda i: em[i])
            diff = [interp(run["t"], m, te) - em[i] for i, te in enumerate(exp["t"][:n])]
            rms = (sum(d * d for d in diff) / len(diff)) ** 0.5
            emean = window_mean(exp["t"], exp[k], ti_exp, ti_exp + AFTER) if ti_exp is not None else float("nan")
            ax.plot(exp["t"][:n], [x / scale for x in exp[k][:n]], color="0.6", lw=0.6,
                    label="experiment (Kleefsman et al. 2005)")
            ax.plot(exp["t"][:n], [x / scale for x in em[:n]], color="k", lw=0.9, label="experiment, 10 ms mean")
            eref = (em[je], exp["t"][je], emean)
        else:
            rms, eref = float("nan"), (float("nan"),) * 3
        rmean = window_mean(run["t"], run[k], ti_run, ti_run + AFTER) if ti_run is not None else float("nan")
        ax.plot(run["t"], [x / scale for x in run[k]], color="C0", lw=0.5, alpha=0.5, label="SPH")
        ax.plot(run["t"], [x / scale for x in m], color="C3", lw=1.0, label="SPH, 10 ms mean")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(("p [kPa]" if pressure else "water height [m]"))
        ax.set_title(f"SPHERIC Test 2, {k}" + (f" ({title})" if title else ""))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(figdir, f"{prefix}{k}.png"), dpi=110)
        plt.close(fig)
        rows.append(",".join([k, "Pa" if pressure else "m"] + [f"{x:.6g}" for x in
                                                               (m[j], run["t"][j], rmean) + eref + (rms, t_end)]))
    with open(os.path.join(out, "validation.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
