#!/usr/bin/env bash
# The near-wall screening at dx = 0.02 m (H/dx = 30), every option set of the fixed-wall choice to
# t = 1.5 s on one thread (about 30 s each): the table of studies/near_wall/results.md, "Near the
# floor after the surge", second table.
#   studies/near_wall/screen.sh [BUILD_DIR]          (from the repository root; default build)
# Runs go to out/s02_<name> and are kept (studies/study_lib.sh); then prints studies/near_wall/table.py
# for all of them and the still-water check of the new default.
set -euo pipefail
build=${1:-build}
PY=${PY:-/usr/bin/python3}
# shellcheck source=studies/study_lib.sh
. studies/study_lib.sh
PROBES='probes=[{name="P1", at=[3.22, 0.16], normal=[-1.0, 0.0]}, {name="P2", at=[3.22, 0.584], normal=[-1.0, 0.0]},
 {name="P1_buchner", at=[3.22, 0.12], normal=[-1.0, 0.0]}, {name="W6", at=[3.22, 0.006], normal=[-1.0, 0.0]},
 {name="W30", at=[3.22, 0.03], normal=[-1.0, 0.0]}, {name="W60", at=[3.22, 0.06], normal=[-1.0, 0.0]}]'
runs=()
while read -r name args; do
  runs+=("out/s02_$name")
  # shellcheck disable=SC2086
  run_once "out/s02_$name" "$build/apps/dam_break" --out "out/s02_$name" --overwrite --threads 1 --set dx=0.02 \
    --set end_time=1.5 --set output.figures=false --set "$PROBES" --set wall_contact=off $args
done <<LIST
dyn_default --set boundary=dynamic --set kgc=true
dyn_kgcwalls_off --set boundary=dynamic --set kgc=true --set kgc_walls=false
dyn_walldiff --set boundary=dynamic --set kgc=true --set wall_diffusion=on
dyn_kgcwalls_off_walldiff --set boundary=dynamic --set kgc=true --set kgc_walls=false --set wall_diffusion=on
dyn_no_kgc --set boundary=dynamic --set kgc=false
gw_default --set boundary=generalized_wall --set kgc=true
gw_kgcwalls_off --set boundary=generalized_wall --set kgc=true --set kgc_walls=false
gw_kgc_det09 --set boundary=generalized_wall --set kgc=true --set kgc_min_determinant=0.9
gw_no_kgc --set boundary=generalized_wall --set kgc=false
gw_no_kgc_contact --set boundary=generalized_wall --set kgc=false --set wall_contact=on
gw_no_kgc_h2 --set boundary=generalized_wall --set kgc=false --set h_over_dx=2.0
gw_no_kgc_noav --set boundary=generalized_wall --set kgc=false --set wall_artificial_viscosity=false
gw_no_kgc_fs_noav --set boundary=generalized_wall --set kgc=false --set slip=free_slip --set wall_artificial_viscosity=false
gw_no_kgc_fs_noav_notension --set boundary=generalized_wall --set kgc=false --set slip=free_slip --set wall_artificial_viscosity=false --set wall_tension=false
cd_default --set boundary=coupled_dynamic --set kgc=true
cd_no_kgc --set boundary=coupled_dynamic --set kgc=false
cd_contact_no_kgc --set boundary=coupled_dynamic --set repulsion=contact --set kgc=false
gm_no_kgc --set boundary=ghost_mirror --set kgc=false
lj_no_kgc --set boundary=repulsive_lj --set kgc=false
LIST
"$PY" studies/near_wall/table.py "${runs[@]}"
# Still water with the new default's options (the bottom probe 1.5 dx above the floor's centre).
run_once out/sw02_gw_no_kgc "$build/apps/still_water" --out out/sw02_gw_no_kgc --overwrite --threads 1 \
  --set boundary=generalized_wall --set kgc=false --set dx=0.02 --set water.depth=0.3 --set tank.length=0.6 \
  --set tank.height=0.4 --set output.figures=false --set 'probes=[{name="bottom", at=[0.3, 0.0], normal=[0.0, 1.0]}]'
awk -F, 'NR>1 && $1>=1.5 {s+=$2; n++} END {e=1000*9.81*0.27; printf "still water bottom error %.2f%%\n", 100*(s/n-e)/e}' out/sw02_gw_no_kgc/probes.csv
awk -F, 'NR>1 && $1>=1.5 {s+=$3; n++} END {printf "still water near-wall noise %.4f\n", s/n}' out/sw02_gw_no_kgc/walls.csv
run_once out/sw02_cd_no_kgc "$build/apps/still_water" --out out/sw02_cd_no_kgc --overwrite --threads 1 \
  --set boundary=coupled_dynamic --set kgc=false --set dx=0.02 --set water.depth=0.3 --set tank.length=0.6 \
  --set tank.height=0.4 --set output.figures=false --set 'probes=[{name="bottom", at=[0.3, 0.0], normal=[0.0, 1.0]}]'
awk -F, 'NR>1 && $1>=1.5 {s+=$2; n++} END {e=1000*9.81*0.27; printf "coupled_dynamic still water bottom error %.2f%%\n", 100*(s/n-e)/e}' out/sw02_cd_no_kgc/probes.csv
