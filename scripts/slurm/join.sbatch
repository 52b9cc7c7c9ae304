#!/usr/bin/env bash
# The join after a sharded run's array: `meshinv COMMAND join OUT` (COMMAND: evaluate,
# reconstruct or pseudogt), which names the shards whose record is missing (a task that died)
# and exits non-zero then; resubmit those tasks and this script. submit.sh chains it with
# --dependency=afterany, so it runs when every task has ended, failed ones included.
#
#   sbatch --dependency=afterany:JOBID scripts/slurm/join.sbatch COMMAND OUT [join options...]
#SBATCH --job-name=meshinv-join
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%x-%j.out
set -euo pipefail
command=$1
out=$2
shift 2
exec "${MESHINV:-meshinv}" "$command" join "$out" "$@"
