#!/usr/bin/env bash
# F14: folders a failed command created are removed, parents included: `-o n1/n2/out` whose
# inversion fails leaves no n1/; a batch whose items all fail after staging leaves no item folder,
# only its shard record and batch report (what `reconstruct join` and the user read).
# Usage: f14_created_folders.sh MESHINV SCRATCH MODEL
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../cli/cli_checks.sh"
source "$here/fault_checks.sh"
meshinv=$1
scratch=$2/faults_f14
model=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
make_sample_photo "$model"
# A zero quaternion: accepted when read, the inversion then fails (not finite), after staging.
echo '{"scale": 0.6, "translation": [0, 0], "rotation": [0, 0, 0, 0]}' > inputs/zero_quat.json

reconstruct_into n1/n2/out --camera inputs/zero_quat.json && fail "zero quaternion succeeded"
grep -q "error:" err.txt || fail "no error message: $(cat err.txt)"
[ ! -e n1 ] || fail "the failed run left $(find n1)"

printf 'photo,mask,class,camera\nphoto.png,mask.png,2,zero_quat.json\n' > inputs/bad.csv
"$meshinv" reconstruct --batch inputs/bad.csv --model "$model" "${fast[@]}" --quiet \
  -o batch/out > out.txt 2> err.txt && fail "a batch of failing items exited 0"
grep -q "0 reconstructed, 0 already done, 1 failed" out.txt || fail "batch: $(cat out.txt err.txt)"
[ "$(cd batch/out && find . | sort | tr '\n' ' ')" = \
  ". ./batch_report.json ./batch_report.md ./shards ./shards/0-of-1.json " ] \
  || fail "the failed batch left $(find batch)"

[ "$failures" = 0 ] || exit 1
echo "f14 created folders: all checks passed"
