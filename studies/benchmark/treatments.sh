#!/bin/bash
# The dam break's time to solution with each boundary treatment, builds alternated run by run.
#   studies/benchmark/treatments.sh NAME=BUILD_DIR [NAME=BUILD_DIR ...]
# Environment: TREATMENTS (default: every treatment the dam break offers), END (default 1.0 s),
# THREADS (default 2), RUNS (default 1), OUT (default /tmp/treatments). Prints one line per run:
# build, treatment, wall seconds, steps, neighbour lists built, fluid ever inside. The machine
# must be otherwise idle (the load average is printed before and after).
set -u
END=${END:-1.0}
THREADS=${THREADS:-2}
RUNS=${RUNS:-1}
OUT=${OUT:-/tmp/treatments}
mkdir -p "$OUT"
first=${1#*=}
TREATMENTS=${TREATMENTS:-$("$first/apps/dam_break" --help 2>&1 |
  sed -n 's/.*boundary (choice, default: [a-z_]*, choices: \([a-z_|]*\)).*/\1/p' | tr '|' ' ')}
cat /proc/loadavg
for r in $(seq "$RUNS"); do
  for tr in $TREATMENTS; do
    for nb in "$@"; do
      name=${nb%%=*}; dir=${nb#*=}
      o=$OUT/${name}_${tr}
      "$dir/apps/dam_break" --out "$o" --overwrite --threads "$THREADS" --set boundary="$tr" \
        --set end_time="$END" --set output.figures=false > "$o.log" 2>&1
      get() { sed -n "s/^$1 = //p" "$o/summary.toml"; }
      printf '%-10s %-18s run %d: %8.1f s wall, %6s steps, %5s lists, %s inside\n' "$name" "$tr" "$r" \
        "$(get wall_seconds)" "$(get steps)" "$(get neighbour_builds)" "$(get fluid_ever_inside)"
    done
  done
done
cat /proc/loadavg
