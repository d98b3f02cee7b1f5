#!/usr/bin/env bash
# The dam-break runs, tables and figures of studies/treatments/results.md, in one command:
#   studies/treatments/treatments_study.sh [BUILD_DIR]        (default build; run from the repository root)
# Runs dam_break for every treatment at dx = 0.01 m (to the case's 2.5 s, into out/db_<run>) and
# dx = 0.005 m (to 1.6 s, t* = 6.5, into out/db005_<run>), where <run> is the treatment's key or
# coupled_fs (coupled_dynamic with free slip). A run already finished is kept: its folder holds
# summary.toml, or the file rc that this script writes with the exit code of a run that stopped
# (exit code 3: a fluid particle left the domain; the table then says so). Then prints the two
# tables with studies/treatments/compare_treatments.py, writes docs/figures/dam_break_treatments_dx*_{P1,P2}.png,
# the Figure 9 fields of the coupled dynamic run at dx = 0.01 m, and the Figure 8 corner of three
# treatments at first impact.
# The dx = 0.005 m runs take 30-70 minutes each on one core; RUNS and DXS choose a subset, e.g.
#   DXS=0.01 RUNS="dynamic coupled_dynamic" studies/treatments/treatments_study.sh build
set -euo pipefail
build=${1:-build}
DXS=${DXS:-"0.01 0.005"}
RUNS=${RUNS:-"dynamic coupled_dynamic coupled_fs generalized_wall ghost_mirror repulsive_lj"}
PY=${PY:-/usr/bin/python3}
app="$build/apps/dam_break"
# shellcheck source=studies/study_lib.sh
. "$(dirname "$0")/../study_lib.sh"

folder() {  # dx run -> the run's folder
  if [ "$1" = 0.01 ]; then echo "out/db_$2"; else echo "out/db${1#0.}_$2"; fi   # 0.005 -> out/db005_<run>
}
settings() {  # dx run -> the run's --set arguments
  local s=()
  [ "$1" != 0.01 ] && s+=(--set "dx=$1" --set end_time=1.6)
  case "$2" in
    coupled_fs) s+=(--set boundary=coupled_dynamic --set slip=free_slip) ;;
    *) s+=(--set "boundary=$2") ;;
  esac
  echo "${s[@]}"
}
label() {
  case "$1" in
    coupled_fs) echo "coupled_dynamic free slip" ;;
    *) echo "$1" ;;
  esac
}

for dx in $DXS; do
  entries=()
  for r in $RUNS; do
    out=$(folder "$dx" "$r")
    entries+=("$(label "$r")=$out")
    # shellcheck disable=SC2046
    run_once "$out" "$app" --out "$out" --overwrite $(settings "$dx" "$r")
  done
  "$PY" studies/treatments/compare_treatments.py "docs/figures/dam_break_treatments_dx$dx" "${entries[@]}"
done

# Figure 9: the coupled dynamic run at dx = 0.01 m writes its fields at the paper's times.
[ -f out/db_coupled_dynamic/fields.png ] && cp out/db_coupled_dynamic/fields.png docs/figures/dam_break_fields_dx0.01_coupled_dynamic.png

# Figure 8: the bottom-right corner at first impact, dx = 0.01 m.
for b in repulsive_lj dynamic coupled_dynamic; do
  [ -f "out/fig8_$b/summary.toml" ] && continue
  "$app" --out "out/fig8_$b" --overwrite --set boundary=$b --set end_time=0.72 \
    --set output.snapshot_interval=0 --set 'output.snapshot_times=[0.6, 0.63, 0.66, 0.7]'
done
"$PY" studies/treatments/plot_corner.py docs/figures/dam_break_corner_impact_dx0.01.png 0.66 \
  repulsive_lj=out/fig8_repulsive_lj dynamic=out/fig8_dynamic coupled_dynamic=out/fig8_coupled_dynamic --pmax 15000
