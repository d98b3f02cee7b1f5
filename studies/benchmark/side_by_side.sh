#!/bin/bash
# Issue 15's timings, builds side by side: each run of each case once per build, the builds
# alternated run by run, so a change in the machine's state falls on all of them alike.
#   studies/benchmark/side_by_side.sh NAME=BUILD_DIR [NAME=BUILD_DIR ...]
# e.g. a baseline in a worktree:  git worktree add /tmp/base <commit> && cmake -S /tmp/base -B
# /tmp/base/build -DCMAKE_BUILD_TYPE=Release && cmake --build /tmp/base/build -j2 --target bench
# dam_break, then   studies/benchmark/side_by_side.sh before=/tmp/base/build after=build
# Environment: RUNS (default 3), OUT (default /tmp/side_by_side). Prints one line per run: the
# DualSPHysics-like dam break to 1.0 s on 2 threads (wall seconds, peak RSS), then the water
# entry's bench (particle-steps/s on 1 and 2 threads). Check `uptime` before: the machine must
# be otherwise idle. Take the medians.
set -u
RUNS=${RUNS:-3}
OUT=${OUT:-/tmp/side_by_side}
mkdir -p "$OUT"
uptime
DB="--threads 2 --set end_time=1.0 --set kernel=wendland_c2 --set h_over_dx=1.414 --set kgc=false --set alpha=0.01 --set time_scheme=velocity_verlet --set output.figures=false --overwrite"
for r in $(seq "$RUNS"); do
  for nb in "$@"; do
    name=${nb%%=*}; dir=${nb#*=}
    /usr/bin/time -f "$name dam_break run $r: %e s wall, peak RSS %M KB" "$dir/apps/dam_break" --out "$OUT/db_${name}_$r" $DB \
      > /dev/null 2> "$OUT/db_${name}_$r.err"
    tail -n 1 "$OUT/db_${name}_$r.err"
  done
done
for r in $(seq "$RUNS"); do
  for nb in "$@"; do
    name=${nb%%=*}; dir=${nb#*=}
    echo "$name water_entry bench run $r: $("$dir/apps/bench" --case water_entry --steps 150 2>&1 |
      grep -E 'particle_steps_per_second_threads|wall_seconds' | tr '\n' ' ')"
  done
done
uptime
