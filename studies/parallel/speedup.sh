#!/bin/bash
# Two-thread speed-up of the issue's DualSPHysics-like dam break (issue 15): the run to 1.0 s on 1
# and 2 threads with two builds side by side, run by run alternated (old 2, new 2, new 1, old 1),
# RUNS times; prints every wall time (summary.toml's wall_seconds: the time stepping loop, output
# included) and the medians. Run it on the idle machine (check uptime; stop other jobs).
#   studies/parallel/speedup.sh OLD_BUILD NEW_BUILD [RUNS]      (outputs in out/sp_*)
set -e
OLD=$1; NEW=$2; RUNS=${3:-5}
# time_scheme=velocity_verlet: DualSPHysics' Verlet scheme evaluates the rates once per step, as
# velocity Verlet does (the dam break app ships with the predictor-corrector).
DAM="--set end_time=1.0 --set kernel=wendland_c2 --set h_over_dx=1.414 --set kgc=false --set alpha=0.01 --set time_scheme=velocity_verlet --set output.figures=false"
uptime
for r in $(seq 1 "$RUNS"); do
  for v in old_2 new_2 new_1 old_1; do
    B=$OLD; [ "${v%_*}" = new ] && B=$NEW
    "$B/apps/dam_break" --out "out/sp_${v}_r$r" --overwrite --threads "${v#*_}" $DAM > /dev/null 2>&1
    echo "run $r $v $(grep -E '^wall_seconds' out/sp_${v}_r$r/summary.toml)"
  done
done | tee out/sp_times.txt
/usr/bin/python3 - <<'PY'
import statistics as st
t = {}
for line in open("out/sp_times.txt"):
    w = line.split()
    t.setdefault(w[2], []).append(float(w[-1]))
for b in ("old", "new"):
    s1, s2 = t[b + "_1"], t[b + "_2"]
    ratios = [a / c for a, c in zip(s1, s2)]
    print(f"{b}: 1 thread median {st.median(s1):.2f} s, 2 threads median {st.median(s2):.2f} s, "
          f"speed-up of the medians {st.median(s1) / st.median(s2):.3f}x, median of the run pairs' ratios {st.median(ratios):.3f}x")
PY
uptime
