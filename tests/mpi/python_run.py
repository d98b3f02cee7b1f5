"""sph.run over the ranks mpirun started (tests/mpi/app_runs.sh, scenario python):

    [mpirun -np N] python3 python_run.py OUT

runs the dam break at dx = 0.04 m to 0.3 s into OUT. Every rank must return the same Result,
read from the files rank 0 wrote (its summary names the ranks the run had).
"""
import sys

import sph

rank, size = sph.ranks()
result = sph.run("dam_break", out=sys.argv[1], overwrite=True, dx=0.04, end_time=0.3,
                 **{"output.figures": False, "output.checkpoint_interval": 0.1})
assert result.code == 0, result.failure
assert result.summary["ranks"] == size, (rank, result.summary.get("ranks"))
assert len(result.probes["t"]) > 0
if rank == 0:
    print(f"sph.run on {size} rank(s): {result.summary['steps']} steps")
