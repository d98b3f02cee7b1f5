#!/bin/bash
# The dam break (issue 15) on 2 threads under studies/parallel/regions.c: per parallel
# region, calls, wall seconds, and thread 0's and thread 1's seconds in its body, slowest first,
# with the outlined function's name. Build the library first (the command is in regions.c).
#   studies/parallel/regions.sh BUILD OUT [LIB]     (LIB defaults to /tmp/regions.so; THREADS=1 for one thread)
set -e
BUILD=$1; OUT=$2; LIB=${3:-/tmp/regions.so}
DAM="--set end_time=1.0 --set kernel=wendland_c2 --set h_over_dx=1.414 --set kgc=false --set alpha=0.01 --set output.figures=false"
uptime
LD_PRELOAD=$LIB "$BUILD/apps/dam_break" --out "$OUT" --overwrite --threads ${THREADS:-2} $DAM 2>"$OUT.regions" >/dev/null
grep -E '^ *[0-9]+ ' "$OUT.regions" | sort -k2 -rn | while read -r calls wall t0 t1 lib offset; do
  name=$(nm -C "$lib" 2>/dev/null | grep -i "^0*$offset " | head -1 | cut -d' ' -f3- | cut -c1-80)
  printf '%8s %9s %9s %9s  %s\n' "$calls" "$wall" "$t0" "$t1" "$name"
done
grep '^TOTAL' "$OUT.regions"
grep -E '^(steps|wall_seconds) ' "$OUT/summary.toml"
