#!/usr/bin/env bash
# The turbulence models measured on the cases, one change at a time: every case at its shipped
# defaults with turbulence = off, mixing_length and sps, at two resolutions each:
#   the dam break at dx = 0.02 and 0.01 m to 1.4 s (t* = 5.66),
#   the dam break against an obstacle at dx = 0.04 and 0.02 m to its 1.7 s,
#   the water entry at D/dx = 11 and 22 (dx = 0.01 and 0.005 m) to t sqrt(g/D) = 1.93;
# and the dam break at dx = 0.01 m with free-slip walls, off and sps, to 0.55 s (the surge
# front's run along the floor): how much of what the model does to the front is wall friction.
# Tables: /usr/bin/python3 studies/turbulence/table.py OUT (studies/validate.sh prints them into
# docs/validation.md).
#   studies/turbulence/run.sh BUILD [OUT=out/turbulence]
# A run whose folder holds summary.toml (or rc, a stopped run's exit code) is kept, so an
# interrupted study resumes. THREADS (default 2) threads per run, one run at a time.
set -euo pipefail
build=${1:?usage: studies/turbulence/run.sh BUILD [OUT]}
out=${2:-out/turbulence}
threads=${THREADS:-2}
source "$(dirname "$0")/../study_lib.sh"  # run_once: keeps a finished or stopped run

run() {  # app, run name, then the app's arguments
  local app=$1 name=$2
  shift 2
  echo "== $app $name: $*"
  run_once "$out/$name" "$build/apps/$app" --out "$out/$name" --overwrite --threads "$threads" \
    --set output.figures=false --set output.snapshot_interval=0 --set 'output.snapshot_times=[]' "$@"
}

models="off mixing_length sps"
for dx in 0.02 0.01; do
  for m in $models; do run dam_break "dam_break_${m}_$dx" --set dx=$dx --set end_time=1.4 --set turbulence=$m; done
done
for m in off sps; do
  run dam_break "dam_break_${m}_free_slip_0.01" --set dx=0.01 --set end_time=0.55 --set slip=free_slip --set turbulence=$m
done
for dx in 0.04 0.02; do
  for m in $models; do run dam_break_obstacle "obstacle_${m}_$dx" --set dx=$dx --set turbulence=$m; done
done
for d in 11:0.01 22:0.005; do
  for m in $models; do
    run water_entry "water_entry_${m}_${d%%:*}" --set dx=${d#*:} --set end_time=0.205 --set turbulence=$m
  done
done
