#!/usr/bin/env bash
# The validation command: runs every case at its shipped defaults (only dx, end_time and the
# study's own one-change runs set on the command line) and writes docs/validation.md, its tables
# and its figures (docs/figures/validation/) from those runs alone.
#   studies/validate.sh BUILD [OUT=out/validate]
# A run whose folder holds summary.toml (or rc, the exit code of a run that stopped) is kept, so
# an interrupted validation resumes where it stopped; delete OUT to start again. THREADS (default
# 2) threads per run, one run at a time.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=$(cd "${1:?usage: studies/validate.sh BUILD [OUT]}" && pwd)
out=${2:-out/validate}
threads=${THREADS:-2}
PY=${PY:-/usr/bin/python3}
cd "$root"
mkdir -p "$out" docs/figures/validation
source studies/study_lib.sh
started=$(date +%s)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

run() {  # app, run name, then the app's arguments
  local app=$1 name=$2
  shift 2
  echo "== $app $name: $*"
  run_once "$out/$name" "$build/apps/$app" --out "$out/$name" --overwrite --threads "$threads" "$@"
}

# Dam break (Buchner 2002, paper section 5.1): the default walls at three resolutions to
# t* = 5.66, past the last of De Courcy et al.'s windows.
for dx in 0.02 0.01 0.005; do
  run dam_break "res_generalized_wall_$dx" --set dx=$dx --set end_time=1.4
done
# Still water: every treatment on the default case.
for b in $("$build/apps/still_water" --help | sed -n 's/.*boundary (choice.*choices: \([a-z_|]*\)).*/\1/p' | tr '|' ' '); do
  run still_water "still_water_$b" --set boundary=$b --set output.figures=false
done
# Dam break against an obstacle (paper section 5.2): the default walls at three resolutions.
for dx in 0.04 0.02 0.01; do
  run dam_break_obstacle "obstacle_dx$dx" --set dx=$dx
done
# SPHERIC Test 2 in 3D (Kleefsman et al. 2005): the default case.
run dam_break_3d d3b_default
# Water entry (paper section 5.3): the convergence study, its default run at D/dx = 22 among them.
THREADS=$threads studies/water_entry/convergence.sh "$build" "$out/water_entry"

# --- the document -------------------------------------------------------------------------------
"$PY" studies/water_entry/convergence.py "$out/water_entry" --png docs/figures/validation/water_entry_convergence.png \
  --csv docs/figures/validation/water_entry_richardson.csv > "$out/water_entry.md"
"$PY" studies/resolution/table.py --out "$out" > "$out/dam_break.md"
"$PY" studies/still_water/table.py "$out"/still_water_* > "$out/still_water.md"
obstacle_runs=()
for dx in 0.04 0.02 0.01; do obstacle_runs+=("dx = $dx m=$out/obstacle_dx$dx"); done
"$PY" studies/obstacle/compare_obstacle.py docs/figures/validation/dam_break_obstacle "${obstacle_runs[@]}" \
  > "$out/obstacle.md"
"$PY" studies/dam_break_3d/table.py "$out/d3b_default" > "$out/dam_break_3d.md"
# The figures the page shows, from the runs' own (output.figures).
for f in P1 P2 fields; do cp "$out/res_generalized_wall_0.01/$f.png" "docs/figures/validation/dam_break_$f.png" || true; done
for f in P1 H2; do cp "$out/d3b_default/$f.png" "docs/figures/validation/dam_break_3d_$f.png" || true; done
"$PY" apps/scripts/plot_fields.py "$out/obstacle_dx0.01" docs/figures/validation/dam_break_obstacle_fields.png \
  0.37 0.8 1.31 1.67 --pmax 11772 --window 0 5 0 4 \
  --title "dam break against a sharp-edged obstacle, the defaults (dx = 0.01 m): pressure [Pa]" || true
seconds=$(( $(date +%s) - started ))
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
"$PY" studies/validation_doc.py "$out" "$seconds" "$load_before" "$load_after" > docs/validation.md.new
mv docs/validation.md.new docs/validation.md
echo "wrote docs/validation.md ($seconds s)"
