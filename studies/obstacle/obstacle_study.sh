#!/usr/bin/env bash
# The runs, table and figures of docs/dam_break_obstacle.md, in one command:
#   studies/obstacle/obstacle_study.sh [BUILD_DIR]        (default build; run from the repository root)
# Runs dam_break_obstacle for every dx in DXS and boundary in TREATMENTS into
# out/obst_dx<dx>_<boundary> (a run whose folder already holds probes.csv up to t = 1.7 s is
# kept), then prints the table and writes docs/figures/dam_break_obstacle_{P1,P2}.png and the
# pressure fields at the paper's Figure 12 times for each treatment at every dx <= 0.01 m.
# The dx = 0.005 m runs take 1-2 hours each on one core; DXS="0.04 0.02 0.01" leaves them out.
# Runs at dx <= 0.01 m go in two legs (to 0.85 s, then --restart to 1.7 s), each under about
# 10 minutes on one core; the first leg's summary.toml is kept as summary_leg1.toml and the table
# adds its steps and wall time.
set -euo pipefail
build=${1:-build}
DXS=${DXS:-"0.04 0.02 0.01 0.005"}
TREATMENTS=${TREATMENTS:-"coupled_dynamic dynamic"}
PY=${PY:-/usr/bin/python3}
app="$build/apps/dam_break_obstacle"
done_run() {  # the run in $1 reached t = 1.7 s
  [ -f "$1/summary.toml" ] && awk -F' = ' '$1 == "end_time" && $2 + 0 >= 1.6999 {ok = 1} END {exit !ok}' "$1/summary.toml"
}
runs=()
for dx in $DXS; do
  for b in $TREATMENTS; do
    out="out/obst_dx${dx}_$b"
    runs+=("$b, dx $dx=$out")
    done_run "$out" && continue
    if awk "BEGIN {exit !($dx <= 0.01)}"; then
      "$app" --out "$out" --overwrite --set dx="$dx" --set boundary="$b" --set end_time=0.85 --set output.figures=false
      cp "$out/summary.toml" "$out/summary_leg1.toml"
      "$app" --restart "$out" --set end_time=1.7
    else
      "$app" --out "$out" --overwrite --set dx="$dx" --set boundary="$b"
    fi
  done
done
"$PY" studies/obstacle/compare_obstacle.py docs/figures/dam_break_obstacle "${runs[@]}"
for dx in $DXS; do
  awk "BEGIN {exit !($dx <= 0.01)}" || continue
  for b in $TREATMENTS; do
    "$PY" apps/scripts/plot_fields.py "out/obst_dx${dx}_$b" "docs/figures/dam_break_obstacle_fields_dx${dx}_$b.png" \
      0.37 0.8 1.31 1.67 --pmax 11772 --window 0 5 0 4 \
      --title "dam break against a sharp-edged obstacle, dx = $dx m, boundary $b: pressure [Pa]"
  done
done
