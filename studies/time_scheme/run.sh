#!/bin/bash
# The two time schemes side by side on the DualSPHysics-like dam break (dx = 0.01 m to
# 1.0 s) and the water entry, each scheme also at two perturbed viscosities (0.0009, 0.0011 Pa s)
# so that the difference between schemes can be set against the run-to-run scatter of the flow.
# usage: studies/time_scheme/run.sh BUILD_DIR [THREADS]    (outputs in out/ts_*)
set -e
B=${1:-build}; T=${2:-1}
for S in predictor_corrector velocity_verlet; do
  for MU in 0.001 0.0009 0.0011; do
    "$B/apps/dam_break" --out "out/ts_dam_${S}_mu$MU" --overwrite --threads "$T" --set end_time=1.0 \
      --set kernel=wendland_c2 --set h_over_dx=1.414 --set kgc=false --set alpha=0.01 \
      --set output.figures=false --set time_scheme=$S --set viscosity=$MU | tail -1
  done
done
