#!/usr/bin/env bash
# Data-parallel training throughput (docs/performance.md, "Data-parallel training over MPI"):
# `meshinv train` (small configuration) on a tiny pseudo-GT set of 8 items, 12 iterations (4 G +
# 8 D steps), as 1 process × 2 threads and 2 ranks × 1 thread with the same global batch of 8, in
# ROUNDS alternating rounds, then 1 process × 1 thread at batch 4 and 8 (one rank's compute at a
# per-rank batch of 4, and the 1-thread baseline). Prints each run's report.json figures: images/s
# (whole batch, per rank), seconds, and rank 0's reductions, bytes and seconds in them.
# Usage: bench/train_mpi_throughput.sh BUILD_DIR [ROUNDS=2]     (needs a build with MPI)
set -euo pipefail
build=$(cd "$1" && pwd)
rounds=${2:-2}
meshinv=$build/tools/meshinv
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_WAIT_POLICY=passive
"$build/tests/make_tiny_pseudogt" pgt 128 8 > /dev/null
common=(--pseudogt pgt --iterations 12 --checkpoint-every 12 --quiet)
summary() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
r = json.load(open(f"{sys.argv[2]}/report.json"))["this_run"]
c = r["communication"]
iterations = 12
print(f"{sys.argv[1]:28s} {r['images_per_second']:6.2f} img/s ({r['images_per_second_per_rank']:.2f}"
      f" per rank), {r['seconds'] / iterations:.3f} s/iteration; per iteration "
      f"{c['reductions'] / iterations:.0f} reductions, {c['bytes'] / iterations / 1e6:.2f} MB, "
      f"{c['seconds'] / iterations * 1e3:.0f} ms")
PY
}
for round in $(seq "$rounds"); do
  echo "round $round: $(uptime)"
  OMP_NUM_THREADS=2 nice "$meshinv" train "${common[@]}" --batch 8 -o a$round.st --work a$round
  summary "1 rank x 2 threads, B 8" a$round
  OMP_NUM_THREADS=1 nice mpirun --oversubscribe -np 2 "$meshinv" train "${common[@]}" --batch 8 \
    -o b$round.st --work b$round
  summary "2 ranks x 1 thread, B 8" b$round
done
OMP_NUM_THREADS=1 nice "$meshinv" train "${common[@]}" --batch 4 -o c.st --work c
summary "1 rank x 1 thread, B 4" c
OMP_NUM_THREADS=1 nice "$meshinv" train "${common[@]}" --batch 8 -o d.st --work d
summary "1 rank x 1 thread, B 8" d
