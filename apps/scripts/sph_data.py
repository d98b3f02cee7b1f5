"""Shared helpers of the plot scripts: the experiment folder, a CSV reader that skips the
'# source:' lines of the data files, the peer code's dam-break P1 series, and a water entry's
time of first contact."""
import csv
import os

G, RHO = 9.81, 1000.0


def _experiments():
    """The experiment folder: SPH_DATA_DIR/experiments if the apps set it, else beside the scripts
    as installed (share/sph/scripts -> share/sph/data) or as in the source tree (apps/scripts ->
    data)."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [os.path.join(os.environ["SPH_DATA_DIR"], "experiments")] if os.environ.get("SPH_DATA_DIR") else []
    candidates += [os.path.join(here, "..", "data", "experiments"), os.path.join(here, "..", "..", "data", "experiments")]
    for c in candidates:
        if os.path.isdir(c):
            return os.path.normpath(c)
    return os.path.normpath(candidates[-1])


DATA = _experiments()


def read_csv(path):
    """Columns of a CSV with a header line, as {name: [floats]}; '#' lines are skipped."""
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(rows[0])}


# An independent weakly compressible SPH code's own reference run of the dam break, read at the
# experiment's P1 height (TrixiParticles.jl, H/dx = 40, Adami 2012 walls; see the file's source
# line): columns time (t*) and p (p*).
PEER_P1 = "damb_trixiparticles_wcsph_h40_y0.16.csv"
PEER_P1_LABEL = "TrixiParticles WCSPH, H/dx = 40, at y = 0.16 m"


def read_peer_p1():
    """The peer's P1 series as (t*, p*) lists."""
    p = read_csv(os.path.join(DATA, PEER_P1))
    return p["time"], p["p"]


def contact_time(t, depth):
    """When a water entry's lowest point reaches the undisturbed surface (penetration.csv: depth
    0), interpolated linearly between the samples around it; the first sample's time when the
    series starts at depth 0 (body.gap = 0). As app::contact_time (apps/cases/water_entry_case)."""
    if not t or depth[0] > 0:
        raise ValueError("penetration series starts below the surface (body.gap < 0) or is empty")
    for k, d in enumerate(depth):
        if d >= 0:
            if k == 0:
                return t[0]
            return t[k - 1] + (t[k] - t[k - 1]) * (-depth[k - 1]) / (d - depth[k - 1])
    raise ValueError("the body never reaches the surface")


def window_means(ts, ps, windows):
    """Mean of ps over the samples with lo <= t < hi for each (lo, hi) of windows; None for a window
    the series does not reach to its end (its last time before hi - 0.01) or has no sample in."""
    out = []
    for lo, hi in windows:
        ys = [p for t, p in zip(ts, ps) if lo <= t < hi]
        out.append(sum(ys) / len(ys) if ys and max(ts) >= hi - 0.01 else None)
    return out
