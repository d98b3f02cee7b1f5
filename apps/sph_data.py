"""Shared helpers of the plot scripts: the experiment folder and a CSV reader that skips the
'# source:' lines of the data files."""
import csv
import os

G, RHO = 9.81, 1000.0
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "experiments")


def read_csv(path):
    """Columns of a CSV with a header line, as {name: [floats]}; '#' lines are skipped."""
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(rows[0])}
