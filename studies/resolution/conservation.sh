#!/bin/bash
# The conservation check of issue 16, item 4: the dam break with wall_loads = true (the fluid's
# force on the right wall from the pair reactions, the pressure read along the wall integrated,
# the fluid's momentum) for dynamic, coupled_dynamic and generalized_wall, into out/cons_<b>_<dx>.
#   studies/resolution/conservation.sh [BUILD_DIR]    then   studies/resolution/conservation.py out/cons_*
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
TREATMENTS=${TREATMENTS:-"dynamic coupled_dynamic generalized_wall"}
DXS=${DXS:-"0.02 0.01"}
cd "$root"
mkdir -p out
source studies/study_lib.sh
for dx in $DXS; do for b in $TREATMENTS; do
  out=out/cons_${b}_${dx}
  run_once "$out" "$build/apps/dam_break" --out "$out" --overwrite --threads 1 --set boundary=$b --set dx=$dx \
    --set end_time=1.4 --set wall_loads=true --set output.figures=false > "$out.log" 2>&1
  echo "$out: $(tail -n 1 "$out.log")"
done; done
