#!/usr/bin/env bash
# The validation command: runs every case at its shipped defaults (only dx, end_time and the
# study's own one-change runs set on the command line) and writes docs/validation.md, its tables
# and its figures (docs/figures/validation/) from those runs alone.
#   studies/validate.sh BUILD [OUT=out/validate] [SECTION ...]
# SECTION: water_entry dam_break obstacle still_water dam_break_3d turbulence. With none, every
# section's runs are made and the page is written whole; with some, only their runs are made and
# only their sections of the page are written again (each section names the commit its runs were
# made at).
# A run whose folder holds summary.toml (or rc, the exit code of a run that stopped) is kept, so
# an interrupted validation resumes where it stopped; delete OUT to start again. THREADS (default
# 2) threads per run, one run at a time.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
build=$(cd "${1:?usage: studies/validate.sh BUILD [OUT]}" && pwd)
out=${2:-out/validate}
shift $(( $# >= 2 ? 2 : 1 ))
sections=${*:-water_entry dam_break obstacle still_water dam_break_3d turbulence}
want() { [[ " $sections " == *" $1 "* ]]; }
for s in $sections; do
  case $s in water_entry|dam_break|obstacle|still_water|dam_break_3d|turbulence) ;;
    *) echo "validate.sh: no section '$s' (sections: water_entry dam_break obstacle still_water dam_break_3d turbulence)" >&2; exit 2 ;;
  esac
done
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
if want dam_break; then
  for dx in 0.02 0.01 0.005; do
    run dam_break "res_generalized_wall_$dx" --set dx=$dx --set end_time=1.4
  done
fi
# Still water: every treatment on the default case.
if want still_water; then
  for b in $("$build/apps/still_water" --help | sed -n 's/.*boundary (choice.*choices: \([a-z_|]*\)).*/\1/p' | tr '|' ' '); do
    run still_water "still_water_$b" --set boundary=$b --set output.figures=false
  done
fi
# Dam break against an obstacle (paper section 5.2): the default walls at three resolutions.
if want obstacle; then
  for dx in 0.04 0.02 0.01; do
    run dam_break_obstacle "obstacle_dx$dx" --set dx=$dx
  done
fi
# SPHERIC Test 2 in 3D (Kleefsman et al. 2005): the default case to the benchmark's 6 s, and the
# convergence in dx to 2 s (past the impact, the return wave and the box's second loading).
if want dam_break_3d; then
  run dam_break_3d d3b_default
  for dx in 0.05 0.03 0.02; do run dam_break_3d "d3b_dx$dx" --set dx=$dx --set end_time=2.0; done
fi
# Water entry (paper section 5.3): the convergence study, its default run at D/dx = 22 among them.
if want water_entry; then THREADS=$threads studies/water_entry/convergence.sh "$build" "$out/water_entry"; fi
# The turbulence models, one change at a time on the dam break, the obstacle and the water entry.
if want turbulence; then THREADS=$threads studies/turbulence/run.sh "$build" "$out/turbulence"; fi

# --- the document -------------------------------------------------------------------------------
if want water_entry; then
  "$PY" studies/water_entry/convergence.py "$out/water_entry" --png docs/figures/validation/water_entry_convergence.png \
    --csv docs/figures/validation/water_entry_richardson.csv > "$out/water_entry.md"
fi
if want dam_break; then
  "$PY" studies/resolution/table.py --out "$out" > "$out/dam_break.md"
  for f in P1 P2 fields; do cp "$out/res_generalized_wall_0.01/$f.png" "docs/figures/validation/dam_break_$f.png" || true; done
fi
if want still_water; then "$PY" studies/still_water/table.py "$out"/still_water_* > "$out/still_water.md"; fi
if want obstacle; then
  obstacle_runs=()
  for dx in 0.04 0.02 0.01; do obstacle_runs+=("dx = $dx m=$out/obstacle_dx$dx"); done
  "$PY" studies/obstacle/compare_obstacle.py docs/figures/validation/dam_break_obstacle "${obstacle_runs[@]}" \
    > "$out/obstacle.md"
  "$PY" apps/scripts/plot_fields.py "$out/obstacle_dx0.01" docs/figures/validation/dam_break_obstacle_fields.png \
    0.37 0.8 1.31 1.67 --pmax 11772 --window 0 5 0 4 \
    --title "dam break against a sharp-edged obstacle, the defaults (dx = 0.01 m): pressure [Pa]" || true
fi
if want dam_break_3d; then
  "$PY" studies/dam_break_3d/table.py "$out/d3b_default" > "$out/dam_break_3d.md"
  for f in P1 H2; do cp "$out/d3b_default/$f.png" "docs/figures/validation/dam_break_3d_$f.png" || true; done
  "$PY" studies/dam_break_3d/convergence.py docs/figures/validation "$out/d3b_dx0.05" "$out/d3b_default" \
    "$out/d3b_dx0.03" "$out/d3b_dx0.02" > "$out/dam_break_3d_convergence.md"
fi
if want turbulence; then "$PY" studies/turbulence/table.py "$out/turbulence" > "$out/turbulence.md"; fi
seconds=$(( $(date +%s) - started ))
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
# With every section named, the page is written whole; else the other sections are kept from it.
all=(water_entry dam_break obstacle still_water dam_break_3d turbulence)
named=()
[ "$sections" = "${all[*]}" ] || named=($sections)
"$PY" studies/validation_doc.py "$out" "$seconds" "$load_before" "$load_after" "${named[@]}" > docs/validation.md.new
mv docs/validation.md.new docs/validation.md
echo "wrote docs/validation.md ($seconds s)"
