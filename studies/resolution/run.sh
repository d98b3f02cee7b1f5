#!/bin/bash
# The dam break's resolution study (issue 16): every treatment at dx = 0.02, 0.01, 0.005 m
# (H/dx = 30, 60, 120) to t = 1.4 s (t* = 5.66, past the last window), two runs at a time on one
# thread each, into out/res_<treatment>_<dx>. Runs already finished are kept (study_lib.sh).
#   studies/resolution/run.sh [BUILD_DIR]        then   studies/resolution/table.py
# Environment: TREATMENTS, DXS choose a subset; JOBS (default 2) runs at once; PREFIX (default
# res) names the runs out/<PREFIX>_<treatment>_<dx>; EXTRA adds case keys (conservation.sh).
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
TREATMENTS=${TREATMENTS:-"generalized_wall dynamic coupled_dynamic repulsive_lj ghost_mirror"}
DXS=${DXS:-"0.02 0.01 0.005"}
JOBS=${JOBS:-2}
PREFIX=${PREFIX:-res}
EXTRA=${EXTRA:-}
cd "$root"
mkdir -p out
jobs_list() {
  # finest first, so the longest runs start first and the two cores stay busy to the end
  for dx in $(echo $DXS | tr ' ' '\n' | sort -n); do
    for b in $TREATMENTS; do echo "$b $dx"; done
  done
}
export build root PREFIX EXTRA
jobs_list | xargs -P "$JOBS" -L 1 bash -c '
  source "$root/studies/study_lib.sh"
  out=out/${PREFIX}_$0_$1
  # A finished run is kept, and so is its log (the redirection below would empty it).
  if [ -f "$out/summary.toml" ] || [ -f "$out/rc" ]; then echo "$out: kept"; exit 0; fi
  run_once "$out" "$build/apps/dam_break" --out "$out" --overwrite --threads 1 --set boundary=$0 --set dx=$1 \
    --set end_time=1.4 --set output.figures=false $EXTRA > "$out.log" 2>&1
  echo "$out: $(tail -n 1 "$out.log")"'
