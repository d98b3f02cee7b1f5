#!/usr/bin/env python3
"""The 3D dam break's convergence in dx against the experiment, from the runs
of studies/validate.sh's dam_break_3d section.

usage: convergence.py FIGURE_DIR RUN [RUN ...]

Each RUN is a dam_break_3d output folder (probes.csv, heights.csv, case.toml, summary.toml); they
are read to t = 2 s (a longer run is cut there), sorted by dx, coarsest first. Prints, as
Markdown:
- per probe (P1-P8 on the box, H1-H4 water heights): the peak of the 10 ms centred running mean
  and its time, the mean over 0.5-1.0 s (after the impact, before the return wave), and the RMS of
  the run's 10 ms mean less the experiment's at the experiment's samples to 2 s;
- the front's arrival at H3 (first reading > 0.01 m) and at the box (P1 first > 1 kPa);
- the trend with dx of P1's peak and of each height's RMS, stated from the numbers.
Writes FIGURE_DIR/dam_break_3d_conv_<probe>.png: the probe's 10 ms mean at every dx against the
experiment's.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
EXPERIMENT = os.path.join(ROOT, "data", "experiments", "spheric_test2_kleefsman2005_exp.csv")
END = 2.0  # [s]: the runs' common end
WINDOW = 0.01  # [s]: the running mean of docs/validation.md's 3D tables (plot_dam_break_3d.py)
MEAN = (0.5, 1.0)  # [s]: after the first impact, before the wave reflected by the left wall returns
PROBES = [f"P{k}" for k in range(1, 9)] + [f"H{k}" for k in range(1, 5)]


def load(path):
    """{column: array} of a CSV whose comment lines start with '#'; names cut at '_' (H1_m -> H1)."""
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    header = [name.split("_")[0] for name in lines[0].strip().split(",")]
    rows = np.loadtxt(lines[1:], delimiter=",", ndmin=2)
    return {h: rows[:, i] for i, h in enumerate(header)}


def keys(run, name):
    """A key of the run's case.toml, as text."""
    with open(os.path.join(run, name)) as f:
        out = {}
        for line in f:
            line = line.split("#")[0]
            if "=" in line and not line.startswith("["):
                k, v = line.split("=", 1)
                out.setdefault(k.strip(), v.strip().strip('"'))
    return out


def running_mean(t, v, window):
    """Centred running mean over `window` seconds (samples need not be uniform)."""
    c = np.concatenate([[0.0], np.cumsum(v)])
    lo = np.searchsorted(t, t - window / 2, side="left")
    hi = np.searchsorted(t, t + window / 2, side="right")
    return (c[hi] - c[lo]) / (hi - lo)


def first(t, mask):
    return float(t[np.argmax(mask)]) if mask.any() else float("nan")


def series(run):
    """Time and every probe's and gauge's samples to END."""
    data = load(os.path.join(run, "probes.csv"))
    h = load(os.path.join(run, "heights.csv"))
    for k in h:
        if k != "t":
            data[k] = h[k]  # sampled with the probes: the same times
    n = np.searchsorted(data["t"], END + 1e-9, side="right")
    return {k: v[:n] for k, v in data.items()}


def measures(t, v, exp_t=None, exp_mean=None):
    m = running_mean(t, v, WINDOW)
    j = int(np.argmax(m))
    window = (t >= MEAN[0]) & (t <= MEAN[1])
    out = {"peak": m[j], "peak_t": t[j], "mean": float(v[window].mean())}
    if exp_t is not None:
        out["rms"] = float(np.sqrt(np.mean((np.interp(exp_t, t, m) - exp_mean) ** 2)))
    return out


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    figdir, runs = sys.argv[1], sys.argv[2:]
    runs = [r for r in runs if os.path.exists(os.path.join(r, "probes.csv"))]
    runs.sort(key=lambda r: -float(keys(r, "case.toml")["dx"]))
    if not runs:
        sys.exit("convergence.py: no run with a probes.csv")
    exp = load(EXPERIMENT)
    n = np.searchsorted(exp["t"], END, side="right")
    exp = {k: v[:n] for k, v in exp.items()}
    emean = {k: running_mean(exp["t"], exp[k], WINDOW) for k in PROBES}
    ref = {k: measures(exp["t"], exp[k]) for k in PROBES}
    data = [(r, keys(r, "case.toml"), keys(r, "summary.toml"), series(r)) for r in runs]
    got = {k: [measures(s["t"], s[k], exp["t"], emean[k]) for _, _, _, s in data] for k in PROBES}
    dxs = [c["dx"] for _, c, _, _ in data]

    print("| dx [m] | folder | particles (fluid) | boundary | scheme | end [s] | ever inside |")
    print("|---|---|---|---|---|---|---|")
    for r, c, s, _ in data:
        print(f"| {c['dx']} | `{r}` | {s.get('particles')} ({s.get('fluid_particles')}) | {c.get('boundary')} | "
              f"{c.get('time_scheme')} | {float(s.get('end_time', 'nan')):.2f} | {s.get('fluid_ever_inside')} |")
    print()
    print(f"Each cell: peak of the 10 ms mean at its time / mean over {MEAN[0]}-{MEAN[1]} s / RMS of the 10 ms "
          f"mean less the experiment's, to {END} s (kPa for pressures, m for heights):")
    print()
    print("| probe | experiment | " + " | ".join(f"dx = {d} m" for d in dxs) + " |")
    print("|---" * (len(dxs) + 2) + "|")
    for k in PROBES:
        scale = 1000.0 if k.startswith("P") else 1.0
        fmt = "{:.2f}" if k.startswith("P") else "{:.3f}"
        e = ref[k]
        cells = [f"{fmt.format(e['peak'] / scale)} at {e['peak_t']:.3f} / {fmt.format(e['mean'] / scale)}"]
        for g in got[k]:
            cells.append(f"{fmt.format(g['peak'] / scale)} at {g['peak_t']:.3f} / {fmt.format(g['mean'] / scale)}"
                         f" / {fmt.format(g['rms'] / scale)}")
        print(f"| {k} | " + " | ".join(cells) + " |")
    print()
    # The front's arrival: H3 wet, then the box.
    events = [("H3 wet (> 0.01 m)", "H3", 0.01), ("P1 > 1 kPa", "P1", 1000.0)]
    print("| arrival [s] | experiment | " + " | ".join(f"dx = {d} m" for d in dxs) + " |")
    print("|---" * (len(dxs) + 2) + "|")
    arrivals = {}
    for label, k, level in events:
        te = first(exp["t"], exp[k] > level)
        times = [first(s["t"], s[k] > level) for _, _, _, s in data]
        arrivals[label] = (te, times)
        cells = [f"{t:.3f} ({t - te:+.3f})" for t in times]
        print(f"| {label} | {te:.3f} | " + " | ".join(cells) + " |")
    print()
    # Each pair of neighbouring dx extrapolated to dx -> 0 at first order (the lag about in
    # proportion to dx): f(0) = f2 + (f2 - f1) / (dx1 / dx2 - 1). The CI test does this with the
    # pair 0.05/0.04 m; the pairs' spread is its extrapolation's error.
    if len(data) > 1:
        pairs = [(i, i + 1) for i in range(len(data) - 1)]
        print("| arrival, extrapolated to dx -> 0 [s] | experiment | " +
              " | ".join(f"from dx = {dxs[a]}, {dxs[b]} m" for a, b in pairs) + " |")
        print("|---" * (len(pairs) + 2) + "|")
        for label, (te, times) in arrivals.items():
            cells = []
            for a, b in pairs:
                r = float(dxs[a]) / float(dxs[b])
                f0 = times[b] + (times[b] - times[a]) / (r - 1)
                cells.append(f"{f0:.3f} ({f0 - te:+.3f})")
            print(f"| {label} | {te:.3f} | " + " | ".join(cells) + " |")
        print()
    # The trend, stated from the numbers.
    def trend(values):
        d = np.diff(values)
        if (d < 0).all():
            return "falls at every refinement"
        if (d > 0).all():
            return "rises at every refinement"
        return "does not change monotonically with dx"

    dx_text = ", ".join(dxs) + " m"
    for k in ("P1", "P3"):
        peaks = [g["peak"] / 1000 for g in got[k]]
        print(f"- {k}'s peak at dx = {dx_text}: " + ", ".join(f"{p:.1f}" for p in peaks) +
              f" kPa (experiment {ref[k]['peak'] / 1000:.1f}): it {trend(peaks)}, "
              f"{peaks[-1] / (ref[k]['peak'] / 1000):.1f} times the experiment's at the finest.")
    for k in ("P1", "P3"):
        means = [g["mean"] / 1000 for g in got[k]]
        print(f"- {k}'s mean over {MEAN[0]}-{MEAN[1]} s: " + ", ".join(f"{m:.2f}" for m in means) +
              f" kPa (experiment {ref[k]['mean'] / 1000:.2f}).")
    for k in ("H1", "H2", "H3", "H4"):
        rms = [g["rms"] for g in got[k]]
        print(f"- {k}'s RMS: " + ", ".join(f"{r:.3f}" for r in rms) + f" m: it {trend(rms)}.")

    os.makedirs(figdir, exist_ok=True)
    for k in PROBES:
        scale, unit = (1000.0, "p [kPa]") if k.startswith("P") else (1.0, "water height [m]")
        fig, ax = plt.subplots(figsize=(8, 3.6))
        ax.plot(exp["t"], emean[k] / scale, color="k", lw=1.2, label="experiment (Kleefsman et al. 2005), 10 ms mean")
        for i, (_, c, _, s) in enumerate(data):
            ax.plot(s["t"], running_mean(s["t"], s[k], WINDOW) / scale, lw=0.9, color=f"C{i}",
                    label=f"dx = {c['dx']} m")
        ax.set_xlim(0, END)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(unit)
        ax.set_title(f"SPHERIC Test 2, {k}: the shipped defaults at {len(data)} spacings (10 ms means)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(figdir, f"dam_break_3d_conv_{k}.png"), dpi=100)
        plt.close(fig)


if __name__ == "__main__":
    main()
