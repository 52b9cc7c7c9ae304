#!/usr/bin/env bash
# One task of a sharded `meshinv reconstruct --batch`: list items k with k mod N = i, i and N from
# the array (--shard slurm). Each task writes its items' folders under OUT and its own
# OUT/shards/<i>-of-<N>.json; join.sbatch (submit.sh chains it) writes OUT/batch_report.json.
# Resubmitting resumes: finished items are kept.
#
#   sbatch --array=0-7 scripts/slurm/reconstruct.sbatch LIST.csv OUT [reconstruct options...]
#
# MESHINV names the binary (default: meshinv on PATH).
#SBATCH --job-name=meshinv-reconstruct
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
list=$1
out=$2
shift 2
exec "${MESHINV:-meshinv}" reconstruct --batch "$list" -o "$out" --shard slurm \
  --threads "${SLURM_CPUS_PER_TASK:-2}" --quiet "$@"
