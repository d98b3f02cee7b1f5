#!/bin/bash
# How far the 3D dam break's first impact moves when the flow is nudged by a physically negligible
# amount (issue 41, item 1): the case to 0.6 s (past P1's and P3's first peaks) five times each,
# with the fluid's dynamic viscosity 0, 0.0005, 0.001 (the default), 0.0011 and 0.002 Pa s. At this
# flow's Reynolds number (about 10^6) the change is far below what the artificial viscosity adds,
# so the five runs are one experiment repeated, as studies/ensemble does for the 2D dam break: the
# spread of a peak over them is its run-to-run scatter. Each SET (below) at each DX; runs go into
# OUT/<set>_<dx>_<viscosity> and are kept once finished (study_lib.sh); then the table of
# studies/dam_break_3d/spike_table.py.
#   studies/dam_break_3d/spike_ensemble.sh BUILD [OUT=out/d3_spike]
# Environment: SETS (default "fitted lattice"), DXS (default "0.04"), THREADS (default 2).
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:?usage: spike_ensemble.sh BUILD [OUT]}" && pwd)
out=${2:-out/d3_spike}
threads=${THREADS:-2}
cd "$root"
source studies/study_lib.sh
options() {  # set -> its --set arguments
  case "$1" in
    fitted) echo ;;                                                   # the shipped defaults
    lattice) echo --set column.fill=lattice ;;                        # the particles DualSPHysics was run on
    lattice_no_tension) echo --set column.fill=lattice --set wall_tension=false ;;
    fitted_no_tension) echo --set wall_tension=false ;;
    lattice_pc) echo --set column.fill=lattice --set time_scheme=predictor_corrector ;;
    *) echo "spike_ensemble.sh: no set '$1'" >&2; exit 2 ;;
  esac
}
for set in ${SETS:-fitted lattice}; do
  for dx in ${DXS:-0.04}; do
    for mu in 0 0.0005 0.001 0.0011 0.002; do
      o=$out/${set}_${dx}_$mu
      run_once "$o" "$build/apps/dam_break_3d" --out "$o" --overwrite --threads "$threads" --set dx=$dx \
        --set end_time=0.6 --set viscosity=$mu --set output.figures=false --set output.snapshot_interval=0 \
        --set output.checkpoint_interval=10 $(options "$set") > "$o.log" 2>&1
      echo "$o: $(tail -n 1 "$o.log")"
    done
  done
done
/usr/bin/python3 studies/dam_break_3d/spike_table.py "$out"
