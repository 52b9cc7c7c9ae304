#!/usr/bin/env bash
# F15 (and F1's reconstruct --batch part): the batch list is CSV: a quoted path holding a comma
# works; two photos with one stem get two item folders; a bad row (a class that is not a number,
# too many fields) fails alone, naming the list and its row, and the good rows after it run.
# Usage: f15_batch_list.sh MESHINV SCRATCH MODEL
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../cli/cli_checks.sh"
source "$here/fault_checks.sh"
meshinv=$1
scratch=$2/faults_f15
model=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
make_sample_photo "$model"
mkdir -p inputs/sub
cp inputs/photo.png "inputs/car,comma.png" && cp inputs/mask.png "inputs/car,comma_mask.png"
cp inputs/photo.png inputs/sub/photo.png
cat > inputs/list.csv <<'CSV'
photo,mask,class,camera
"car,comma.png","car,comma_mask.png",2,
photo.png,mask.png,two,
photo.png,mask.png,2,,extra
photo.png,mask.png,2,
sub/photo.png,mask.png,2,
CSV
batch=(reconstruct --batch inputs/list.csv --model "$model" "${fast[@]}" --quiet -o out)
"$meshinv" "${batch[@]}" > out.txt 2> err.txt && fail "a list with bad rows exited 0"
grep -q "3 reconstructed, 0 already done, 2 failed" out.txt || fail "batch: $(cat out.txt err.txt)"
grep -q "inputs/list.csv row 2): class 'two' is not an integer" err.txt \
  || fail "row 2's error: $(cat err.txt)"
grep -q "inputs/list.csv row 3): the row has 5 fields" err.txt || fail "row 3's error: $(cat err.txt)"
grep -q "internal error" err.txt && fail "internal error: $(cat err.txt)"
for item in "car,comma" photo-4 photo-5; do
  [ -s "out/$item/report.json" ] || fail "out/$item/report.json missing: $(ls out)"
done
"$py" - <<'PY' || fail "the items' photos"
import json
assert json.load(open('out/photo-5/report.json'))['photo'].endswith('sub/photo.png')
assert json.load(open('out/photo-4/report.json'))['photo'].endswith('inputs/photo.png')
PY
# Resumed: the same folders are found done.
"$meshinv" "${batch[@]}" > out.txt 2> err.txt
grep -q "0 reconstructed, 3 already done, 2 failed" out.txt || fail "resume: $(cat out.txt err.txt)"

[ "$failures" = 0 ] || exit 1
echo "f15 batch list: all checks passed"
