#!/usr/bin/env bash
# Submits a sharded meshinv run to Slurm: an array of N tasks (COMMAND.sbatch beside this script)
# and the join that waits for all of them (join.sbatch, --dependency=afterany). Prints the two job
# ids. Extra sbatch options (partition, time, account) go in SBATCH_OPTIONS or the #SBATCH lines.
#
#   scripts/slurm/submit.sh evaluate 8 MANIFEST OUT [evaluate options...]
#   scripts/slurm/submit.sh reconstruct 8 LIST.csv OUT [reconstruct options...]
#   scripts/slurm/submit.sh pseudogt 8 MANIFEST OUT [pseudogt options...]
#
# With WAIT=1 it waits for the join (sbatch --wait) and exits with its status.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if [ $# -lt 4 ]; then
  echo "usage: $0 evaluate|reconstruct|pseudogt N INPUT OUT [options...]" >&2
  exit 2
fi
command=$1
tasks=$2
input=$3
out=$4
shift 4
case $command in evaluate | reconstruct | pseudogt) ;; *)
  echo "$0: unknown command '$command': evaluate, reconstruct or pseudogt" >&2
  exit 2
  ;;
esac
if ! [[ $tasks =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: N must be a whole number of tasks, got '$tasks'" >&2
  exit 2
fi
read -ra extra <<< "${SBATCH_OPTIONS:-}"
array=$(sbatch --parsable "${extra[@]}" --array="0-$((tasks - 1))" \
  "$here/$command.sbatch" "$input" "$out" "$@")
array=${array%%;*}  # "jobid;cluster" on multi-cluster set-ups
wait=()
[ "${WAIT:-0}" = 1 ] && wait=(--wait)
echo "array job $array: $tasks tasks of meshinv $command"
join=$(sbatch --parsable "${extra[@]}" "${wait[@]}" --dependency="afterany:$array" \
  "$here/join.sbatch" "$command" "$out")
echo "join job ${join%%;*}: meshinv $command join $out"
