#!/bin/bash
# Time to solution of the two time schemes on the idle machine, same binary, alternated run by run
# (issue 15's targets): the issue's DualSPHysics-like dam break to 1.0 s (predictor-corrector and
# velocity Verlet on 2 threads, velocity Verlet on 1), RUNS times; then the water entry's bench on
# 1 and 2 threads, the README's first command's run, and the paper-resolution water entry to 0.26 s.
# usage: studies/time_scheme/timing.sh BUILD_DIR [RUNS]     (outputs in out/tt_*; prints a summary)
set -e
B=${1:-build}; RUNS=${2:-3}
DAM="--set end_time=1.0 --set kernel=wendland_c2 --set h_over_dx=1.414 --set kgc=false --set alpha=0.01 --set output.figures=false"
uptime
for r in $(seq 1 "$RUNS"); do
  for v in pc_t2 vv_t2 vv_t1; do
    case $v in pc_*) S=predictor_corrector;; *) S=velocity_verlet;; esac
    T=${v#*_t}
    "$B/apps/dam_break" --out "out/tt_dam_${v}_r$r" --overwrite --threads "$T" $DAM --set time_scheme=$S > /dev/null 2>&1
    echo "dam_break $v run $r: $(grep -E '^wall_seconds' out/tt_dam_${v}_r$r/summary.toml)"
  done
done
if [ -z "$SKIP_WATER_ENTRY" ]; then
  "$B/apps/bench" --case water_entry --steps 150 2>&1 | grep -E "threads|particle_steps"
  /usr/bin/time -f "README first command's run: %e s" "$B/apps/water_entry" --out out/tt_we_default --overwrite > /dev/null
  grep -E "wall_seconds|^steps" out/tt_we_default/summary.toml; grep rms out/tt_we_default/validation.toml
  /usr/bin/time -f "paper water entry: %e s" "$B/apps/water_entry" data/cases/water_entry_paper.toml --out out/tt_we_paper \
    --overwrite --threads 2 --set end_time=0.26 > /dev/null
  grep -E "wall_seconds|^steps|threads" out/tt_we_paper/summary.toml; grep rms out/tt_we_paper/validation.toml
  /usr/bin/time -v "$B/apps/bench" --case water_entry data/cases/water_entry_paper.toml --steps 20 --threads 1 2>&1 | grep -E "Maximum resident|particles"
fi
uptime
