#!/bin/bash
# The 3D dam break's walls compared: the 3D treatments at the shipped defaults
# but `boundary`, and variants of generalized_wall (options(), below), to 2 s, at dx = 0.05 to
# 0.02 m, into OUT/<name>_<dx>; then the table of studies/dam_break_3d/treatments.py. Runs already
# finished are kept (study_lib.sh).
#   studies/dam_break_3d/treatments.sh BUILD [OUT=out/d3_treatments]
# Environment: RUNS chooses a subset ("generalized_wall:0.05 generalized_wall_2d:0.04 ..."; the
# variants are in options(), below); THREADS (default 2) threads per run, one run at a time.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:?usage: treatments.sh BUILD [OUT]}" && pwd)
out=${2:-out/d3_treatments}
threads=${THREADS:-2}
cd "$root"
source studies/study_lib.sh
# The runs of docs/dam_break_3d.md, *The walls in 3D* (its generalized_wall rows are the
# validation command's runs, linked into OUT as generalized_wall_<dx>; without the links they are
# made here).
RUNS=${RUNS:-"dynamic:0.05 dynamic:0.04 dynamic:0.03 dynamic:0.02 coupled_dynamic:0.05 coupled_dynamic:0.04
  repulsive_lj:0.05 repulsive_lj:0.04 generalized_wall:0.05 generalized_wall:0.04 generalized_wall:0.03
  generalized_wall:0.02 generalized_wall_spring_av:0.05 generalized_wall_spring_av:0.04
  generalized_wall_spring_av:0.03 generalized_wall_spring_av:0.02 generalized_wall_2d:0.05 generalized_wall_2d:0.04
  generalized_wall_2d_no_tension:0.05 generalized_wall_2d_no_tension:0.04 generalized_wall_wall_velocity:0.05
  generalized_wall_no_wall_av:0.05"}
mkdir -p "$out"
# A treatment at the case's defaults for it, or one of these variants of it:
options() {
  case "$1" in
    # generalized_wall with each wall particle's contact spring (wall_contact = on), the no-slip
    # velocity in the continuity sum and the wall's artificial viscosity.
    generalized_wall_spring_av) echo --set boundary=generalized_wall --set wall_contact=on \
      --set continuity_velocity=no_slip --set wall_artificial_viscosity=true ;;
    # The particles' spring with the 2D dam break's settings: the wall's own velocity in the
    # continuity sum, no wall artificial viscosity.
    generalized_wall_2d) echo --set boundary=generalized_wall --set wall_contact=on --set continuity_velocity=wall \
      --set wall_artificial_viscosity=false ;;
    # The same, and the fluid's tension kept out of the wall pairs (wall_tension = false).
    generalized_wall_2d_no_tension) echo --set boundary=generalized_wall --set wall_contact=on \
      --set continuity_velocity=wall --set wall_artificial_viscosity=false --set wall_tension=false ;;
    # The particles' spring and one of the two 2D settings at a time.
    generalized_wall_wall_velocity) echo --set boundary=generalized_wall --set wall_contact=on \
      --set continuity_velocity=wall --set wall_artificial_viscosity=true ;;
    generalized_wall_no_wall_av) echo --set boundary=generalized_wall --set wall_contact=on \
      --set continuity_velocity=no_slip --set wall_artificial_viscosity=false ;;
    *) echo --set boundary="$1" ;;
  esac
}
for r in $RUNS; do
  b=${r%%:*} dx=${r##*:}
  echo "== $b dx = $dx"
  run_once "$out/${b}_$dx" "$build/apps/dam_break_3d" --out "$out/${b}_$dx" --overwrite --threads "$threads" \
    $(options "$b") --set dx="$dx" --set end_time=2.0 --set output.figures=false > "$out/${b}_$dx.log" 2>&1
  tail -n 1 "$out/${b}_$dx.log"
done
/usr/bin/python3 studies/dam_break_3d/treatments.py "$out"/*_0.0*[0-9]
