#!/bin/bash
# Model frame ratios to `none`, interleaved: each round runs every model's BM_Frame/<model>/<threads>
# (bench/render_bench.cpp: configs/bench/frame.yaml's first frame, 1280x720, shadows on, no
# rebuild) once, in one process, so that the machine's drifts (a `none` frame varies 81-90 ms
# between runs minutes apart here) hit all models of a round alike; the ratio is taken per round and its median reported.
#   THREADS=1 ROUNDS=7 scripts/frame_ratios.sh   (BIN= another render_bench)
# TIME=cpu takes the CPU column instead of the wall time: on one thread all the frame's work runs
# on the benchmark's thread, so on a loaded machine (other jobs taking the cores) it is the
# measure that still means something; with THREADS=2 it counts the main thread only.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BIN:-build/bench/render_bench}; threads=${THREADS:-1}; rounds=${ROUNDS:-5}
column=2; [[ ${TIME:-wall} == cpu ]] && column=4
for r in $(seq $rounds); do
  $bin --benchmark_filter="BM_Frame/(none|thesis|hoffman_preetham|nielsen|preetham|precomputed)/$threads/" --benchmark_min_time=0.3 2>&1 | grep "^BM_Frame" | awk -v c=$column '{print $1, $c}'
done | python3 -c "
import sys, collections, statistics
rounds=[]; cur={}
for l in sys.stdin:
    n,t=l.split(); m=n.split('/')[1]
    if m in cur: rounds.append(cur); cur={}
    cur[m]=float(t)
rounds.append(cur)
for m in ['hoffman_preetham','nielsen','preetham','thesis','precomputed']:
    rs=[r[m]/r['none'] for r in rounds if m in r and 'none' in r]
    print(f'{m:18s} ratio median {statistics.median(rs):.3f}  min {min(rs):.3f} max {max(rs):.3f}  (n={len(rs)})')
print('none ms', [r.get('none') for r in rounds])
"
