#!/usr/bin/env bash
# Data-parallel `meshinv train` under Open MPI (issue 21): 2 ranks sharing a global batch of 8
# train what one process with batch 8 trains, within float summation-order tolerance after 3
# iterations (a generator step, two discriminator steps: losses and every checkpoint tensor), and
# 3 ranks with unequal shares of a batch of 5 what one process does after 2 iterations; a
# 2-rank checkpoint resumes on 1 process and a 1-process one on 2 ranks; bad input ends every rank
# non-zero with one clear message: more ranks than the batch, ranks that disagree on the
# arguments, a rank killed mid-run (the last checkpoint stays intact and resumable); a SIGTERM to
# every rank stops them together.
# Skipped (77), saying why, when meshinv was built without MPI, mpirun is missing or cannot start
# two processes of /bin/true here.
# Usage: train_mpi.sh MESHINV SCRATCH MAKE_TINY_PSEUDOGT MPI_BUILT MPIEXEC
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/cli_checks.sh"
meshinv=$1
scratch=$2/train_mpi
make_pgt=$3
mpi_built=$4
mpirun=$5
py=/usr/bin/python3
skip() { echo "SKIPPED: $*"; exit 77; }
[ "$mpi_built" = ON ] || skip "meshinv was built without MPI (MESHINV_WITH_MPI; apt-get install libopenmpi-dev openmpi-bin)"
[ -x "$mpirun" ] || skip "mpirun not found ($mpirun): apt-get install openmpi-bin"
# CI runs as root, which Open MPI refuses unless told; set here, not globally.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# One thread per rank: 2 ranks on a 2-core machine (and the 1-process baseline alike).
export OMP_NUM_THREADS=1
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
# A machine where Open MPI cannot start two processes at all (no usable transport in a container,
# say) is not a fault of meshinv's: skip, with Open MPI's own words.
"$mpirun" --oversubscribe -np 2 true > probe.txt 2>&1 ||
  skip "mpirun cannot start 2 ranks of /bin/true here: $(head -c 600 probe.txt)"
"$make_pgt" pgt 128 3 || fail "make_tiny_pseudogt exited $?"
common=(--pseudogt pgt --batch 8 --checkpoint-every 3 --quiet)
ranks() { "$mpirun" --oversubscribe -np "$1" "$meshinv" train "${@:2}"; }
# rank_pids JOB [RANK]: the processes of the mpirun job started as JOB (its children or theirs)
# that are ranks (rank RANK only, when given).
rank_pids() {
  local pid
  for pid in $(pgrep -P "$1"; for p in $(pgrep -P "$1"); do pgrep -P "$p"; done); do
    tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=${2:-[0-9]*}" \
      && echo "$pid"
  done
}

"$meshinv" train "${common[@]}" --iterations 3 -o one.safetensors --work one.work \
  || fail "1 process, 3 iterations exited $?"
ranks 2 "${common[@]}" --iterations 3 -o two.safetensors --work two.work > two.txt 2>&1 \
  || fail "2 ranks, 3 iterations exited $?: $(cat two.txt)"
[ ! -s two.txt ] || fail "2 quiet ranks printed: $(cat two.txt)"
"$py" "$here/compare_training.py" one.work two.work 1e-4 1e-2 \
  || fail "2 ranks × 4 samples differ from 1 process × 8 beyond summation-order tolerance"
"$py" - <<'PY' || fail "the 2-rank report.json"
import json
r = json.load(open("two.work/report.json"))["this_run"]
assert r["ranks"] == 2 and r["generated_images"] == 24, r
assert 0 < r["images_per_second_per_rank"] < r["images_per_second"], r
assert r["communication"]["reductions"] > 0 and r["communication"]["bytes"] > 0, r
PY
# Unequal shares (1, 2, 2 of a batch of 5) on 3 ranks, over a generator and a discriminator step.
"$meshinv" train "${common[@]}" --batch 5 --iterations 2 -o one5.safetensors --work one5.work \
  || fail "1 process, batch 5 exited $?"
ranks 3 "${common[@]}" --batch 5 --iterations 2 -o three5.safetensors --work three5.work \
  || fail "3 ranks, batch 5 exited $?"
"$py" "$here/compare_training.py" one5.work three5.work 1e-4 1e-2 \
  || fail "3 ranks sharing a batch of 5 differ from 1 process beyond summation-order tolerance"
ls two.work/samples_*.png > /dev/null 2>&1 || fail "rank 0 wrote no sample grid"
[ -s two.safetensors ] || fail "rank 0 wrote no model"

# Resume with another rank count: the checkpoint holds no per-rank state.
cp -r two.work two_on_one.work && cp -r one.work one_on_two.work
"$meshinv" train "${common[@]}" --iterations 5 -o x.safetensors --work two_on_one.work --resume \
  || fail "the 2-rank checkpoint resumed on 1 process exited $?"
ranks 2 "${common[@]}" --iterations 5 -o y.safetensors --work one_on_two.work --resume \
  > one_on_two.txt 2>&1 || fail "the 1-process checkpoint resumed on 2 ranks exited $?: $(cat one_on_two.txt)"
for work in two_on_one one_on_two; do
  [ "$(wc -l < $work.work/log.csv)" = 6 ] || fail "$work: log.csv should hold a header and 5 iterations"
done
head -4 two_on_one.work/log.csv | cmp -s - two.work/log.csv || fail "resumed on 1 process: the first 3 iterations' log changed"
head -4 one_on_two.work/log.csv | cmp -s - one.work/log.csv || fail "resumed on 2 ranks: the first 3 iterations' log changed"

# Bad input: every rank exits non-zero, one message.
ranks 3 --pseudogt pgt --batch 2 --iterations 1 -o z.safetensors --work three.work > three.txt 2>&1 \
  && fail "3 ranks for a batch of 2 succeeded"
[ "$(grep -c "the batch of 2 samples cannot be shared by 3 ranks" three.txt)" = 1 ] \
  || fail "3 ranks for a batch of 2 should say so once: $(cat three.txt)"
"$mpirun" --oversubscribe -np 1 "$meshinv" train "${common[@]}" --iterations 1 --seed 1 -o w.safetensors \
  : -np 1 "$meshinv" train "${common[@]}" --iterations 1 --seed 2 -o w.safetensors > disagree.txt 2>&1 \
  && fail "ranks with other seeds succeeded"
[ "$(grep -c "the ranks of this mpirun disagree on the arguments: rank 1 got other arguments" disagree.txt)" = 1 ] \
  || fail "disagreeing ranks should be named once: $(cat disagree.txt)"
[ ! -e w.safetensors.training ] || fail "disagreeing ranks started training"

# A rank killed mid-run: the job stops, the last checkpoint loads and continues.
ranks 2 --pseudogt pgt --batch 8 --checkpoint-every 1 --quiet --iterations 50 -o k.safetensors \
  --work killed.work > killed.txt 2>&1 &
job=$!
for _ in $(seq 600); do [ -s killed.work/log.csv ] && break; sleep 0.1; done
[ -s killed.work/log.csv ] || fail "the 2-rank run wrote no checkpoint"
rank0=$(rank_pids "$job" 0)
[ -n "$rank0" ] || fail "rank 0 of the job not found among mpirun's children"
kill -9 "$rank0"
wait "$job" && fail "the job with a killed rank exited 0"
[ ! -s k.safetensors ] || fail "the killed job wrote its model"
iteration=$("$py" -c "
import json, struct; b = open('killed.work/checkpoint.safetensors', 'rb').read()
print(json.loads(b[8:8 + struct.unpack('<Q', b[:8])[0]])['__metadata__']['iteration'])") \
  || fail "the killed run's checkpoint does not read"
"$meshinv" train --pseudogt pgt --batch 8 --quiet --iterations $((iteration + 1)) -o k.safetensors \
  --work killed.work --resume || fail "the killed run's checkpoint (iteration $iteration) did not resume"
[ -s k.safetensors ] || fail "the resumed run wrote no model"

# SIGTERM to every rank, as Slurm's scancel sends it: all stop at the same iteration, rank 0 says
# "cancelled" once, every rank exits 128 + 15, the checkpoint resumes.
ranks 2 --pseudogt pgt --batch 8 --checkpoint-every 1 --quiet --iterations 50 -o t.safetensors \
  --work term.work > term.txt 2>&1 &
job=$!
for _ in $(seq 600); do [ -s term.work/log.csv ] && break; sleep 0.1; done
members=$(rank_pids "$job")
[ "$(echo $members | wc -w)" = 2 ] || fail "the 2 ranks of the job not found: $members"
kill -TERM $members
wait "$job"
[ $? = 143 ] || fail "the signalled job should exit 143: $(cat term.txt)"
[ "$(grep -c "meshinv train: cancelled" term.txt)" = 1 ] || fail "cancelled should be said once: $(cat term.txt)"
"$meshinv" train --pseudogt pgt --batch 8 --quiet -o t.safetensors --work term.work \
  --resume --iterations "$(( $(wc -l < term.work/log.csv) ))" || fail "the signalled run did not resume"
exit $((failures > 0))
