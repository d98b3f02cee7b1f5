#!/bin/bash
# The speed on a machine that is not idle: the water entry to t = 0.03 s on 1 and 2 threads,
# beside 0, 1 and 2 busy processes (`yes > /dev/null`), under OpenMP's default wait policy and
# OMP_WAIT_POLICY=passive, builds alternated run by run.
#   studies/benchmark/loaded.sh NAME=BUILD_DIR [NAME=BUILD_DIR ...]
# Environment: RUNS (default 3), BUSY (default "0 1 2"), OUT (default /tmp/loaded).
# Prints one line per run: busy processes, policy, build, threads, run, wall seconds. Take the
# medians; the machine must be otherwise idle.
set -u
RUNS=${RUNS:-3}
BUSY=${BUSY:-0 1 2}
OUT=${OUT:-/tmp/loaded}
mkdir -p "$OUT"
cat /proc/loadavg
for busy in $BUSY; do
  pids=()
  for _ in $(seq "$busy"); do yes > /dev/null & pids+=($!); done
  for r in $(seq "$RUNS"); do
    for policy in default passive; do
      for nb in "$@"; do
        name=${nb%%=*}; dir=${nb#*=}
        for t in 1 2; do
          env=(); [ "$policy" = passive ] && env=(OMP_WAIT_POLICY=passive)
          env "${env[@]}" /usr/bin/time -o "$OUT/time" -f %e "$dir/apps/water_entry" --out "$OUT/run" --overwrite \
            --threads "$t" --set end_time=0.03 --set output.figures=false > /dev/null 2>&1
          echo "busy=$busy policy=$policy build=$name threads=$t run=$r $(cat "$OUT/time") s"
        done
      done
    done
  done
  [ ${#pids[@]} -gt 0 ] && kill "${pids[@]}"
  wait 2> /dev/null
done
cat /proc/loadavg
