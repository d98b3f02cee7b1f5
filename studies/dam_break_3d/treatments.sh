#!/bin/bash
# The 3D dam break's walls compared (issue 41, item 3): every 3D treatment at the shipped defaults
# but `boundary`, to 2 s, at dx = 0.05, 0.04, 0.03 and 0.02 m, into OUT/<boundary>_<dx>; then the
# table of studies/dam_break_3d/treatments.py. Runs already finished are kept (study_lib.sh).
#   studies/dam_break_3d/treatments.sh BUILD [OUT=out/d3_treatments]
# Environment: RUNS chooses a subset ("generalized_wall:0.05 dynamic:0.03 ..."); THREADS (default
# 2) threads per run, one run at a time.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:?usage: treatments.sh BUILD [OUT]}" && pwd)
out=${2:-out/d3_treatments}
threads=${THREADS:-2}
cd "$root"
source studies/study_lib.sh
if [ -z "${RUNS:-}" ]; then
  RUNS=""
  for b in $("$build/apps/dam_break_3d" --help | sed -n 's/.*boundary (choice.*choices: \([a-z_|]*\)).*/\1/p' | tr '|' ' '); do
    for dx in 0.05 0.04 0.03 0.02; do RUNS="$RUNS $b:$dx"; done
  done
fi
mkdir -p "$out"
for r in $RUNS; do
  b=${r%%:*} dx=${r##*:}
  echo "== $b dx = $dx"
  run_once "$out/${b}_$dx" "$build/apps/dam_break_3d" --out "$out/${b}_$dx" --overwrite --threads "$threads" \
    --set boundary="$b" --set dx="$dx" --set end_time=2.0 --set output.figures=false > "$out/${b}_$dx.log" 2>&1
  tail -n 1 "$out/${b}_$dx.log"
done
/usr/bin/python3 studies/dam_break_3d/treatments.py "$out"/*_0.0*[0-9]
