#!/bin/bash
# Ranks against threads (docs/parallel.md, *Speed*): each case on 1 rank x 2 threads and on
# 2 ranks x 1 thread, for each build, alternated run by run so that a change in the machine's
# state falls on all of them alike.
#   studies/benchmark/ranks.sh NAME=BUILD_DIR [NAME=BUILD_DIR ...]
# BUILD_DIR is a build configured with -DSPH_MPI=ON. A baseline in a worktree:
#   git worktree add /tmp/base <commit> && cmake -S /tmp/base -B /tmp/base/build
#   -DCMAKE_BUILD_TYPE=Release -DSPH_MPI=ON && cmake --build /tmp/base/build -j2 --target
#   dam_break_3d water_entry
# Environment: RUNS (default 2), OUT (default /tmp/ranks), CASES (default "3d water_entry").
# Prints the load before and after, and one line per run: wall seconds of the run, steps, and
# rank 0's phases from its summary.toml. Nothing else should run on the machine meanwhile.
set -u
RUNS=${RUNS:-2}
OUT=${OUT:-/tmp/ranks}
CASES=${CASES:-"3d water_entry"}
MPI=(mpirun --oversubscribe --mca btl self,vader)
[ "$(id -u)" = 0 ] && MPI+=(--allow-run-as-root)
COMMON="--set output.figures=false --set output.snapshot_interval=0 --set output.checkpoint_interval=10 --overwrite"
mkdir -p "$OUT"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
summary() {  # out-dir: steps and phases of rank 0's summary
  local s=$1/summary.toml
  [ -f "$s" ] || { echo "(no summary)"; return; }
  awk -F' = ' '/^steps =/{st=$2} /^neighbour_builds =/ && !nb {nb=$2} /^\[/{p=($0=="[phases]"); next}
    p && NF==2 {printf "%s %.1f, ", $1, $2} /^halo =/{halo=$2} /^owned =/{own=$2}
    END {printf "| steps %s, list builds %s", st, nb; if (own) printf ", owned %s, halo %s", own, halo}' "$s"
}
for r in $(seq "$RUNS"); do
  for c in $CASES; do
    case $c in
      3d) app=dam_break_3d; args="--set boundary=dynamic --set dx=0.03 --set end_time=0.1" ;;
      water_entry) app=water_entry; args="--set end_time=0.03" ;;
      *) echo "unknown case '$c' (3d, water_entry)"; exit 2 ;;
    esac
    for nb in "$@"; do
      name=${nb%%=*}; dir=${nb#*=}
      for layout in 1x2 2x1; do
        out="$OUT/${c}_${name}_${layout}_$r"
        start=$(date +%s.%N)
        if [ $layout = 1x2 ]; then
          OMP_NUM_THREADS=2 "$dir/apps/$app" --threads 2 --out "$out" $args $COMMON > "$out.log" 2>&1
        else
          OMP_NUM_THREADS=1 "${MPI[@]}" -np 2 "$dir/apps/$app" --threads 1 --out "$out" $args $COMMON > "$out.log" 2>&1
        fi
        rc=$?
        wall=$(echo "$(date +%s.%N) - $start" | bc)
        printf '%s %s %s run %s: rc %s, %.1f s | %s\n' "$c" "$name" "$layout" "$r" "$rc" "$wall" "$(summary "$out")"
      done
    done
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
