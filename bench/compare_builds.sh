#!/bin/bash
# Interleaved A/B of one benchmark program from two build folders, for a noisy shared machine:
# runs each build's program `rounds` times in turn, 4 repetitions each, and prints per benchmark
# the minimum CPU time seen (the least disturbed run).
#   bench/compare_builds.sh OLD_BUILD NEW_BUILD render_bench 'ForwardBackward' [rounds]
set -euo pipefail
old=$1 new=$2 program=$3 filter=$4 rounds=${5:-3}
results=$(mktemp -d)
trap 'rm -rf "$results"' EXIT
for _ in $(seq "$rounds"); do
  for side in old new; do
    folder=$old
    [ "$side" = new ] && folder=$new
    "$folder/bench/$program" --benchmark_filter="$filter" --benchmark_min_time=0.2 \
      --benchmark_repetitions=4 2>/dev/null |
      grep '^BM_' | grep -v '_mean\|_median\|_stddev\|_cv' >>"$results/$side"
  done
done
for side in old new; do
  echo "== $side ($([ "$side" = old ] && echo "$old" || echo "$new")), min CPU time"
  awk '{name = $1; sub(/\/repeats:[0-9]+/, "", name)
        if (!(name in best) || $4 < best[name]) { best[name] = $4; unit[name] = $5 } }
       END { for (n in best) printf "%-55s %10s %s\n", n, best[n], unit[n] }' "$results/$side" |
    sort
done
