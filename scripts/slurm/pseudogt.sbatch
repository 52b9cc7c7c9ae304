#!/usr/bin/env bash
# One task of a sharded `meshinv pseudogt`: the manifest's assets a with a mod N = i (an asset's
# mesh fit is never split), i and N from the array (--shard slurm). Each task writes its items and
# its own record under OUT/shards/; join.sbatch (submit.sh chains it) writes the set's manifest
# and report. Resubmitting resumes: finished items are kept.
#
#   sbatch --array=0-7 scripts/slurm/pseudogt.sbatch MANIFEST OUT [pseudogt options...]
#
# MESHINV names the binary (default: meshinv on PATH).
#SBATCH --job-name=meshinv-pseudogt
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
manifest=$1
out=$2
shift 2
exec "${MESHINV:-meshinv}" pseudogt "$manifest" -o "$out" --shard slurm \
  --threads "${SLURM_CPUS_PER_TASK:-2}" --quiet "$@"
