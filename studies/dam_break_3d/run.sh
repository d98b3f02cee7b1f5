#!/bin/bash
# The 3D dam break's validation runs (issue 18): SPHERIC Test 2 to the benchmark's 6 s at
# dx = 0.05, 0.04, 0.03 m with the case's default walls (dynamic) and with coupled_dynamic, one
# thread each, into out/d3b_dx<dx>_<boundary>. Runs already finished are kept (study_lib.sh).
#   studies/dam_break_3d/run.sh [BUILD_DIR]      then   studies/dam_break_3d/table.py
# Environment: RUNS chooses a subset ("0.05:dynamic 0.04:coupled_dynamic ..."); JOBS (default 1)
# runs at once; SCHEME sets time_scheme (the runs in docs/dam_break_3d.md were made with
# predictor_corrector, the default before 2026-12-17, night; table.py labels velocity Verlet runs). Wall times on one core of the project's machine with another run on the other core
# (2026-12-17 build; summary.toml): dx = 0.05 m 5 minutes (dynamic) and 10 (coupled_dynamic),
# 0.04 m 13 and 23, 0.03 m 34 (dynamic) and 74 (coupled_dynamic, 2026-12-18, partly stopped; RUNS="0.03:coupled_dynamic").
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
RUNS=${RUNS:-"0.05:dynamic 0.05:coupled_dynamic 0.04:dynamic 0.04:coupled_dynamic 0.03:dynamic"}
JOBS=${JOBS:-1}
cd "$root"
mkdir -p out
SCHEME_SET=${SCHEME:+--set time_scheme=$SCHEME}
export build root SCHEME_SET
echo $RUNS | tr ' ' '\n' | tr ':' ' ' | xargs -P "$JOBS" -L 1 bash -c '
  source "$root/studies/study_lib.sh"
  out=out/d3b_dx$0_$1
  if [ -f "$out/summary.toml" ] || [ -f "$out/rc" ]; then echo "$out: kept"; exit 0; fi
  run_once "$out" "$build/apps/dam_break_3d" --out "$out" --overwrite --threads 1 --set dx=$0 --set boundary=$1 \
    --set end_time=6.0 $SCHEME_SET > "$out.log" 2>&1
  echo "$out: $(tail -n 1 "$out.log")"'
