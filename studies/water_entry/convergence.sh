#!/usr/bin/env bash
# Water entry convergence study: the shipped default at D/dx = 11, 22, 44 (to t sqrt(g/D) = 1.9);
# in a tank half as long (1.0 m, water 0.5 m deep, so the finest run fits) at D/dx = 22 to 1.9 and
# at 22, 44, 88 to t sqrt(g/D) = 1.0; then one change at a time at D/dx = 22 (among them the
# 1.0 m x 0.3 m tank other codes use). Tables and figure:
#   /usr/bin/python3 studies/water_entry/convergence.py OUT
# usage: studies/water_entry/convergence.sh BUILD [OUT=out/wec] [GROUP...]
# GROUP: base narrow changes (default: all, in that order). Each run is skipped when its
# summary.toml exists, so an interrupted study resumes where it stopped.
set -euo pipefail
build=${1:?usage: convergence.sh BUILD [OUT] [GROUP...]}
out=${2:-out/wec}
shift $(( $# >= 2 ? 2 : 1 ))
groups=${*:-base narrow changes}
app="$build/apps/water_entry"
threads=${THREADS:-2}
T19=0.205   # t sqrt(g/D) = 1.93 for D = 0.11 m
T10=0.11    # t sqrt(g/D) = 1.04
small=(--set water.length=1.0 --set water.depth=0.3 --set tank.height=0.7 --set body.x=0.5)
narrow=(--set water.length=1.0 --set body.x=0.5)

source "$(dirname "$0")/../study_lib.sh"  # run_once: keeps a finished or stopped run

run() {  # name, then the app's arguments
  local name=$1 lock="$out/$1.lock"; shift
  if [[ -f "$out/$name/summary.toml" || -f "$out/$name/rc" ]]; then echo "skip $name (done)"; return; fi
  # A run another invocation of this study is making (its process alive) is left to it.
  mkdir -p "$out"
  if ! mkdir "$lock" 2>/dev/null; then
    if kill -0 "$(cat "$lock/pid" 2>/dev/null)" 2>/dev/null; then echo "skip $name (running elsewhere)"; return; fi
  fi
  echo $$ > "$lock/pid"
  echo "== $name: $*"
  run_once "$out/$name" "$app" --out "$out/$name" --overwrite --threads "$threads" --set output.figures=false \
    --set output.snapshot_interval=0 --set 'output.snapshot_times=[]' "$@"
  rm -rf "$lock"
}

for g in $groups; do
  case $g in
    base)
      run base_11 --set dx=0.01 --set end_time=$T19
      run base_22 --set dx=0.005 --set end_time=$T19
      run base_44 --set dx=0.0025 --set end_time=$T19 ;;
    narrow)
      run narrow_22 --set dx=0.005 --set end_time=$T19 "${narrow[@]}"
      run narrow_44 --set dx=0.0025 --set end_time=$T10 "${narrow[@]}"
      run narrow_88 --set dx=0.00125 --set end_time=$T10 "${narrow[@]}" ;;
    changes)
      run small_22 --set dx=0.005 --set end_time=$T19 "${small[@]}"
      run c0_80_22 --set dx=0.005 --set end_time=$T19 --set c0=80
      run pc_22 --set dx=0.005 --set end_time=$T19 --set time_scheme=predictor_corrector
      run strict_22 --set dx=0.005 --set end_time=$T19 --set repulsion=always --set virtual_pressure=interpolated
      run gw_22 --set dx=0.005 --set end_time=$T19 --set boundary=generalized_wall
      run deep_22 --set dx=0.005 --set end_time=$T19 --set water.depth=1.0 --set tank.height=1.5
      run gap_22 --set dx=0.005 --set end_time=$T19 --set body.gap=0.0025
      run alpha_0.04_22 --set dx=0.005 --set end_time=$T19 --set alpha=0.04
      run alpha_0.02_22 --set dx=0.005 --set end_time=$T19 --set alpha=0.02
      run density_1050_22 --set dx=0.005 --set end_time=$T19 --set body.density=1050
      run rs_0.5_22 --set dx=0.005 --set end_time=$T19 --set repulsion_scale=0.5 ;;
    *) echo "unknown group $g" >&2; exit 2 ;;
  esac
done
