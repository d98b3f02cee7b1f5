#!/usr/bin/env bash
# How much the P1 peak moves for reasons other than dx (docs/dam_break_obstacle.md): coupled_dynamic
# at dx = 0.04 and 0.02 m to t = 0.6 s, as the validation test runs it, with one change each, into
# out/obst_var/<dx>_<change>; then the table of compare_obstacle.py.
#   studies/obstacle/variants.sh [BUILD_DIR]     (run from the repository root; about 10 minutes on one core)
set -euo pipefail
build=${1:-build}
PY=${PY:-/usr/bin/python3}
runs=()
for dx in 0.04 0.02; do
  for v in none output.probe_interval=1e-4 cfl_sound=0.15 c0=101 h_over_dx=1.3; do
    out=out/obst_var/${dx}_${v%%=*}
    runs+=("$v, dx $dx=$out")
    [ -f "$out/summary.toml" ] && continue
    extra=()
    [ "$v" != none ] && extra=(--set "$v")
    "$build/apps/dam_break_obstacle" --out "$out" --overwrite --set boundary=coupled_dynamic --set dx=$dx \
      --set end_time=0.6 --set output.figures=false --set output.snapshot_interval=0 \
      --set 'output.snapshot_times=[]' "${extra[@]}" --threads 1 > "$out.log" 2>&1
  done
done
"$PY" studies/obstacle/compare_obstacle.py /tmp/obst_var "${runs[@]}"
