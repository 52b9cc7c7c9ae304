#!/usr/bin/env bash
# One task of a sharded `meshinv evaluate`: rows k with k mod N = i, i and N from the array
# (--shard slurm). Each task writes OUT/items/<id>/ and its own OUT/shards/<i>-of-<N>.json;
# join.sbatch (submit.sh chains it) writes the report. Resubmitting resumes: done items are kept.
#
#   sbatch --array=0-7 scripts/slurm/evaluate.sbatch MANIFEST OUT [evaluate options...]
#
# MESHINV names the binary (default: meshinv on PATH). Run from the folder the manifest path is
# relative to: the join reads it from the same place.
#SBATCH --job-name=meshinv-evaluate
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
manifest=$1
out=$2
shift 2
exec "${MESHINV:-meshinv}" evaluate "$manifest" -o "$out" --shard slurm \
  --threads "${SLURM_CPUS_PER_TASK:-2}" --quiet "$@"
