# Sourced by the study scripts (apps/*_study.sh): runs kept between invocations.
#
# run_once OUT COMMAND [ARGS...]
#   Runs COMMAND unless OUT already holds a finished run: its summary.toml, or the file rc that
#   this function writes with COMMAND's exit code when the run stopped (exit code 3: a fluid
#   particle left the domain; the tables then say where it stopped). COMMAND writes into OUT,
#   and OUT/commit then holds the commit the run was made at (the tables' provenance).
run_once() {
  local out=$1 rc=0
  shift
  [ -f "$out/summary.toml" ] || [ -f "$out/rc" ] && return 0
  mkdir -p "$(dirname "$out")"
  "$@" || rc=$?
  if [ "$rc" != 0 ]; then mkdir -p "$out" && echo "$rc" > "$out/rc"; fi
  [ -d "$out" ] && git rev-parse --short HEAD > "$out/commit" 2>/dev/null
  return 0
}
