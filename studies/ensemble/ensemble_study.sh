#!/usr/bin/env bash
# How far a dam-break figure moves when the flow is nudged by a physically negligible amount:
#   studies/ensemble/ensemble_study.sh [BUILD_DIR]          (default build; run from the repository root)
# For each option set below, runs the dam break at dx = 0.02 m to t* = 6 five times, with the
# fluid's dynamic viscosity 0, 0.0005, 0.001 (the default), 0.0011 and 0.002 Pa s. At this flow's
# Reynolds number (about 10^6) the difference is far below what the artificial viscosity adds
# (alpha c0 h / 8 is about 10^4 times water's kinematic viscosity), so the five runs are one
# experiment repeated: the spread of a figure over them is its run-to-run scatter. Runs go into
# out/ens_<set>_<viscosity>, two at a time; a finished run (summary.toml or rc) is kept. Prints
# the table of studies/treatments/compare_treatments.py over all of them, set by set.
# SETS chooses a subset, e.g. SETS="dynamic coupled_dynamic" studies/ensemble/ensemble_study.sh build
set -euo pipefail
build=${1:-build}
SETS=${SETS:-"dynamic coupled_dynamic coupled_fs coupled_contact coupled_hydrostatic coupled_fs_contact coupled_no_wall_av"}
VISCOSITIES=${VISCOSITIES:-"0 0.0005 0.001 0.0011 0.002"}
PY=${PY:-/usr/bin/python3}
app="$build/apps/dam_break"
# shellcheck source=studies/study_lib.sh
. "$(dirname "$0")/../study_lib.sh"

options() {  # set -> its --set arguments
  case "$1" in
    coupled_fs) echo --set boundary=coupled_dynamic --set slip=free_slip ;;
    coupled_contact) echo --set boundary=coupled_dynamic --set repulsion=contact ;;
    coupled_hydrostatic) echo --set boundary=coupled_dynamic --set virtual_pressure=hydrostatic ;;
    coupled_fs_contact) echo --set boundary=coupled_dynamic --set slip=free_slip --set repulsion=contact ;;
    coupled_no_wall_av) echo --set boundary=coupled_dynamic --set wall_artificial_viscosity=false ;;
    *) echo --set "boundary=$1" ;;
  esac
}

run() {  # set viscosity: one run, its log in out/ens_<set>_<viscosity>.log
  local out="out/ens_$1_$2"
  mkdir -p out
  # shellcheck disable=SC2046
  run_once "$out" "$app" --out "$out" --overwrite --threads 1 $(options "$1") --set "viscosity=$2" \
    --set dx=0.02 --set end_time=1.48 --set output.figures=false --set output.snapshot_interval=0.05 \
    > "$out.log" 2>&1
}

entries=()
jobs_running=0
for s in $SETS; do
  for v in $VISCOSITIES; do
    entries+=("${s}, viscosity ${v}=out/ens_${s}_${v}")
    run "$s" "$v" &
    jobs_running=$((jobs_running + 1))
    if [ "$jobs_running" -ge 2 ]; then wait -n || true; jobs_running=$((jobs_running - 1)); fi
  done
done
wait
"$PY" studies/treatments/compare_treatments.py /tmp/ensemble_study "${entries[@]}"
