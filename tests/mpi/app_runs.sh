#!/usr/bin/env bash
# A case app over several ranks against one process (ctest, label mpi; docs/parallel.md):
#   app_runs.sh MPIEXEC APP WORKDIR SCENARIO [--set key=value ...]
# SCENARIO:
#   ranks    the app on 1 and on 2 ranks: probes.csv (and front.csv where the case writes it) and
#            the final checkpoint agree within round-off amplified by the flow (compare_runs.py)
#   restart  2 ranks to half the end, then --restart on 1 rank, and 1 rank to half, then 2 ranks:
#            each ends as the uninterrupted 1-rank run does
#   kill     2 ranks killed with SIGKILL after their first checkpoint, resumed with --restart on 2
#            ranks: ends as the uninterrupted 2-rank run does
#   bad      bad input on 2 ranks: exit 2 and the message once (holding $EXPECT where it is set)
#   python   APP is the Python interpreter and the first argument a script (python_run.py) that
#            runs a case into the folder it is given: on 1 and 2 ranks, compared as in `ranks`
#   bench    apps/bench on 1 and 2 ranks, its arguments as given: the same particles, steps and
#            simulated time, and a line for each rank
#   example  a program of one's own (apps/examples, sph::launched_ranks) on 1 and 2 ranks, its
#            arguments as given and --out its CSV file: the CSVs agree as in `ranks`
set -u
mpiexec=$1 app=$2 work=$3 scenario=$4; shift 4
here=$(cd "$(dirname "$0")" && pwd)
mpi=("$mpiexec" --allow-run-as-root --oversubscribe --mca btl self,vader)
export OMP_NUM_THREADS=1
rm -rf "$work"; mkdir -p "$work"
end=$(printf '%s\n' "$@" | sed -n 's/^end_time=//p' | tail -n 1)
run() {  # ranks out args...
  local ranks=$1 out=$2; shift 2
  if [ "$ranks" = 1 ]; then "$app" --out "$out" --set output.figures=false "$@" >"$out.log" 2>&1
  else "${mpi[@]}" -np "$ranks" "$app" --out "$out" --set output.figures=false "$@" >"$out.log" 2>&1; fi
  local rc=$?; [ $rc -eq 0 ] || { echo "run on $ranks ranks ($out) exited $rc:"; tail -n 5 "$out.log"; exit 1; }
}
restart() {  # ranks dir args...
  local ranks=$1 dir=$2; shift 2
  if [ "$ranks" = 1 ]; then "$app" --restart "$dir" "$@" >"$dir.restart.log" 2>&1
  else "${mpi[@]}" -np "$ranks" "$app" --restart "$dir" "$@" >"$dir.restart.log" 2>&1; fi
  local rc=$?; [ $rc -eq 0 ] || { echo "restart on $ranks ranks ($dir) exited $rc:"; tail -n 5 "$dir.restart.log"; exit 1; }
}
sets=(); for a in "$@"; do [ "$a" = --set ] || sets+=(--set "$a"); done
# COMPARE_ARGS: more arguments for compare_runs.py (--skip-kind=2 for ghost_mirror's slots).
compare() { /usr/bin/python3 "$here/compare_runs.py" "$@" ${COMPARE_ARGS:-} || exit 1; }
case $scenario in
  python)
    script=$1; shift
    "$app" "$script" "$work/one" "$@" >"$work/one.log" 2>&1 || { echo "1 rank exited $?"; tail -n 5 "$work/one.log"; exit 1; }
    "${mpi[@]}" -np 2 "$app" "$script" "$work/two" "$@" >"$work/two.log" 2>&1 ||
      { echo "2 ranks exited $?"; tail -n 5 "$work/two.log"; exit 1; }
    grep -q "on 2 rank(s)" "$work/two.log" || { echo "the 2-rank run did not run over 2 ranks:"; tail -n 3 "$work/two.log"; exit 1; }
    compare "$work/one" "$work/two"
    ;;
  bench)
    # The benchmark over the ranks: the same particles, once each, the same steps and simulated
    # time (printed to 6 digits) as one process, and a line for each rank.
    "$app" --threads 1 "$@" >"$work/one.log" 2>&1 || { echo "1 rank exited $?"; tail -n 5 "$work/one.log"; exit 1; }
    "${mpi[@]}" -np 2 "$app" --threads 1 "$@" >"$work/two.log" 2>&1 ||
      { echo "2 ranks exited $?"; tail -n 5 "$work/two.log"; exit 1; }
    grep -qx "ranks=2" "$work/two.log" || { echo "the 2-rank run did not run over 2 ranks"; exit 1; }
    [ "$(grep -c '^rank [01]: own' "$work/two.log")" = 2 ] || { echo "not a line for each rank:"; cat "$work/two.log"; exit 1; }
    for key in particles steps simulated_time; do
      a=$(grep "^$key=" "$work/one.log") b=$(grep "^$key=" "$work/two.log")
      [ -n "$a" ] && [ "$a" = "$b" ] || { echo "$key: 1 rank '$a', 2 ranks '$b'"; exit 1; }
      echo "$b on 1 and 2 ranks"
    done
    ;;
  example)
    mkdir -p "$work/one" "$work/two"
    "$app" --out "$work/one/example.csv" "$@" >"$work/one.log" 2>&1 || { echo "1 rank exited $?"; tail -n 5 "$work/one.log"; exit 1; }
    "${mpi[@]}" -np 2 "$app" --out "$work/two/example.csv" "$@" >"$work/two.log" 2>&1 ||
      { echo "2 ranks exited $?"; tail -n 5 "$work/two.log"; exit 1; }
    grep -q "2 rank(s)" "$work/two.log" || { echo "the 2-rank run did not run over 2 ranks:"; head -n 3 "$work/two.log"; exit 1; }
    compare "$work/one" "$work/two"
    ;;
  ranks)
    run 1 "$work/one" "${sets[@]}"
    run 2 "$work/two" "${sets[@]}"
    compare "$work/one" "$work/two"
    ;;
  restart)
    half=$(/usr/bin/python3 -c "print($end / 2)")
    run 1 "$work/one" "${sets[@]}"
    run 2 "$work/two_one" "${sets[@]}" --set end_time=$half
    restart 1 "$work/two_one" --set end_time=$end
    compare "$work/one" "$work/two_one"
    run 1 "$work/one_two" "${sets[@]}" --set end_time=$half
    restart 2 "$work/one_two" --set end_time=$end
    compare "$work/one" "$work/one_two"
    ;;
  kill)
    run 2 "$work/whole" "${sets[@]}"
    setsid "${mpi[@]}" -np 2 "$app" --out "$work/killed" --set output.figures=false "${sets[@]}" >"$work/killed.log" 2>&1 &
    pid=$!
    for _ in $(seq 1 600); do [ -f "$work/killed/checkpoint.h5" ] && break; sleep 0.1; done
    sleep 0.5
    kill -9 -- -"$pid" 2>/dev/null; wait "$pid" 2>/dev/null
    [ -f "$work/killed/checkpoint.h5" ] || { echo "no checkpoint before the kill"; exit 1; }
    if grep -q "done:" "$work/killed.log"; then echo "the run ended before it was killed: no test"; exit 1; fi
    restart 2 "$work/killed"
    compare "$work/whole" "$work/killed"
    ;;
  bad)
    "${mpi[@]}" -np 2 "$app" --out "$work/bad" "${sets[@]}" >"$work/bad.log" 2>&1; rc=$?
    n=$(grep -c "^error:" "$work/bad.log")
    cat "$work/bad.log"
    [ $rc -eq 2 ] && [ "$n" -eq 1 ] || { echo "expected exit 2 and one message, got exit $rc and $n"; exit 1; }
    # EXPECT: a text the message must hold (the refusal's reason, not another error's).
    [ -z "${EXPECT:-}" ] || grep -q "^error:.*$EXPECT" "$work/bad.log" || { echo "the message does not say '$EXPECT'"; exit 1; }
    ;;
  *) echo "unknown scenario $scenario"; exit 2 ;;
esac
echo ok
