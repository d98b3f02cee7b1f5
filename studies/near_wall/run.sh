#!/usr/bin/env bash
# One change at a time from our default settings toward TrixiParticles' set-up, for the
# pressure-based fixed walls (generalized_wall, dynamic) in the default dam break at dx = 0.01 m
# to t = 1.5 s (t* = 6.1): which setting lets fluid through, and which leaves the wall pressure
# near the floor inconsistent with the water above after the surge (studies/near_wall/README.md).
#   studies/near_wall/run.sh [BUILD_DIR]          (from the repository root; default build)
# Runs go to out/nw_<treatment>_<variant>; a finished run is kept (studies/study_lib.sh). Then
# prints, per run, the crossings, the stop time, P1's window means against De Courcy et al.
# (studies/near_wall/table.py) and the near-wall profiles (studies/near_wall/near_wall.py).
# TREATMENTS and VARIANTS choose a subset, e.g. TREATMENTS=gw VARIANTS="default free_slip".
# Every variant but `contact` runs without generalized_wall's contact spring (wall_contact = off),
# as the table was measured before the spring became the dam break's default.
set -euo pipefail
build=${1:-build}
PY=${PY:-/usr/bin/python3}
TREATMENTS=${TREATMENTS:-"gw dyn"}
VARIANTS=${VARIANTS:-"default free_slip no_wall_av no_kgc contact molteni h2 trixi"}  # free_slip and contact are no-ops for dynamic
# shellcheck source=studies/study_lib.sh
. studies/study_lib.sh
PROBES='probes=[{name="P1", at=[3.22, 0.16], normal=[-1.0, 0.0]}, {name="P2", at=[3.22, 0.584], normal=[-1.0, 0.0]},
 {name="P1_buchner", at=[3.22, 0.12], normal=[-1.0, 0.0]}, {name="W6", at=[3.22, 0.006], normal=[-1.0, 0.0]},
 {name="W30", at=[3.22, 0.03], normal=[-1.0, 0.0]}, {name="W60", at=[3.22, 0.06], normal=[-1.0, 0.0]},
 {name="F2.0", at=[2.0, 0.0], normal=[0.0, 1.0]}, {name="F2.6", at=[2.6, 0.0], normal=[0.0, 1.0]},
 {name="F3.1", at=[3.1, 0.0], normal=[0.0, 1.0]}]'
treatment() { case "$1" in gw) echo generalized_wall ;; dyn) echo dynamic ;; cd) echo coupled_dynamic ;; esac; }
variant() {  # the one change, as --set arguments
  case "$1" in
    default) echo "--set kgc=true" ;;  # the defaults before this study (KGC on)
    free_slip) echo "--set kgc=true --set slip=free_slip" ;;
    no_wall_av) echo "--set kgc=true --set wall_artificial_viscosity=false" ;;
    no_kgc) echo "--set kgc=false" ;;
    contact) echo "--set kgc=false --set wall_contact=on" ;;  # the default since (generalized_wall's contact spring)
    molteni) echo "--set kgc=true --set density_diffusion=molteni" ;;
    h2) echo "--set kgc=true --set h_over_dx=2.0" ;;
    trixi) echo "--set kgc=false --set slip=free_slip --set wall_artificial_viscosity=false --set density_diffusion=molteni --set h_over_dx=2.0 --set c0=48.5 --set alpha=0.02" ;;
  esac
}
runs=()
for tr in $TREATMENTS; do
  for v in $VARIANTS; do
    out="out/nw_${tr}_$v"
    runs+=("$out")
    # shellcheck disable=SC2046
    run_once "$out" "$build/apps/dam_break" --out "$out" --overwrite --set "boundary=$(treatment "$tr")" \
      --set end_time=1.5 --set output.figures=false --set "$PROBES" --set wall_contact=off $(variant "$v")
  done
done
"$PY" studies/near_wall/table.py "${runs[@]}"
"$PY" studies/near_wall/near_wall.py "${runs[@]}"
