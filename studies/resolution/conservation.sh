#!/bin/bash
# The conservation check of issue 16, item 4: the dam break with wall_loads = true (the fluid's
# force on the right wall from the pair reactions, the pressure read along the wall integrated,
# the fluid's momentum) for dynamic, coupled_dynamic and generalized_wall, into out/cons_<b>_<dx>:
# run.sh's runs with that key added.
#   studies/resolution/conservation.sh [BUILD_DIR]    then   studies/resolution/conservation.py out/cons_*
here=$(cd "$(dirname "$0")" && pwd)
PREFIX=cons EXTRA="--set wall_loads=true" TREATMENTS=${TREATMENTS:-"dynamic coupled_dynamic generalized_wall"} \
  DXS=${DXS:-"0.02 0.01"} exec "$here/run.sh" "$@"
