#!/usr/bin/env bash
# meshinv reconstruct --batch as shards, then `reconstruct join` (issue 21): each shard writes only
# its own record (OUT/shards/<i>-of-<N>.json) and no batch report; join's report of the shards
# equals the one an unsharded run writes (timings, hosts and shards apart); join names missing
# shards (or, with --allow-missing, leaves their items pending) and refuses shards of two lists.
# Fast: the no-prior baseline on the 16-ring template for 4 iterations.
# Usage: reconstruct_batch_join.sh MESHINV SCRATCH SAMPLES (SAMPLES: samples/photos).
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/reconstruct_batch_join
samples=$3
rm -rf "$scratch" && mkdir -p "$scratch/inputs" && cd "$scratch" || exit 1
py=/usr/bin/python3

for car in assimp-jeep1_0003 assimp-jeep1_0007; do
  cp "$samples/$car.png" "$samples/${car}_mask.png" inputs/
done
# Item 2, a row without a photo, fails in shard 0/2.
cat > inputs/list.csv <<'CSV'
photo,mask,class,camera
assimp-jeep1_0003.png,assimp-jeep1_0003_mask.png,,
assimp-jeep1_0007.png,assimp-jeep1_0007_mask.png,,
,,,
CSV
fast=(--no-prior --rings 16 --texture-size 16 --iterations 4 --quiet)
batch() { "$meshinv" reconstruct --batch inputs/list.csv "${fast[@]}" "$@"; }

batch --shard 0/2 -o sharded > shard0.txt 2>&1 && fail "shard 0/2 with a bad row gave exit 0"
grep -q "1 reconstructed, 0 already done, 1 failed" shard0.txt || fail "shard 0/2: $(cat shard0.txt)"
grep -q "meshinv reconstruct join sharded" shard0.txt || fail "shard 0/2 does not say how to join"
[ -s sharded/shards/0-of-2.json ] || fail "shard 0/2 wrote no record"
[ ! -e sharded/batch_report.json ] || fail "a shard wrote the batch report"

expect_error "shards 1/2 of inputs/list.csv have no record" reconstruct join sharded
[ ! -e sharded/batch_report.json ] || fail "join with a missing shard wrote a report"
"$meshinv" reconstruct join sharded --allow-missing > join.txt 2> err.txt \
  || fail "join --allow-missing: $(cat err.txt)"
grep -q "shard 1/2 has not reported" err.txt || fail "join --allow-missing gave no warning"
"$py" - <<'PY' || fail "the report of one shard of two"
import json
r = json.load(open('sharded/batch_report.json'))
assert [i['status'] for i in r['items']] == ['done', 'pending', 'failed'], r['items']
assert r['shards']['missing'] == ['1/2'] and r['summary']['pending'] == 1, r['shards']
PY

batch --shard 1/2 -o sharded > shard1.txt 2>&1 || fail "shard 1/2: $(cat shard1.txt)"
"$meshinv" reconstruct join sharded > join.txt 2> err.txt || fail "join: $(cat err.txt)"
grep -q "joined 2 of 2 shards: 2 done, 1 failed, 0 pending" join.txt || fail "join: $(cat join.txt)"
batch -o whole > whole.txt 2>&1 && fail "the unsharded run with a bad row gave exit 0"
grep -q "wrote whole/batch_report.json" whole.txt || fail "unsharded: $(cat whole.txt)"
[ -s whole/batch_report.md ] && [ -s whole/shards/0-of-1.json ] || fail "unsharded run's files"
"$py" - <<'PY' || fail "joined report != unsharded report"
import json
def comparable(path):
    r = json.load(open(path))
    del r['shards'], r['summary']['item_seconds']
    for item in r['items']:
        del item['seconds']
    return r
joined, whole = comparable('sharded/batch_report.json'), comparable('whole/batch_report.json')
assert joined == whole, (joined, whole)
items = joined['items']
assert [i['status'] for i in items] == ['done', 'done', 'failed'], items
assert items[2]['reason'] == 'the row has no photo' and items[2]['row'] == 3, items[2]
assert items[0]['output'] == 'assimp-jeep1_0003' and items[0]['mask_source'] == 'given'
assert all(0 < i['mask_iou'] <= 1 and i['input_view']['pixels'] > 0 for i in items[:2]), items
assert abs(joined['summary']['mean_mask_iou'] - (items[0]['mask_iou'] + items[1]['mask_iou']) / 2) < 1e-12
record = json.load(open('sharded/shards/0-of-2.json'))
assert record['list'] == 'inputs/list.csv' and record['shard'] == '0/2', record
assert (record['done'], record['skipped'], record['failed']) == (1, 0, 1), record
assert record['failures'][0]['item'] == 2 and record['failures'][0]['row'] == 3, record
assert record['host'] and record['wall_seconds'] > 0, record
PY
grep -q "| 2 | 3 |  | failed: the row has no photo |" sharded/batch_report.md \
  || fail "batch_report.md: $(cat sharded/batch_report.md)"

# Shard 1/2 of another list beside shard 0/2 of this one: not one batch.
mkdir -p mixed/shards && cp sharded/shards/0-of-2.json mixed/shards/
printf 'photo\n,\n' > inputs/other.csv
"$meshinv" reconstruct --batch inputs/other.csv "${fast[@]}" --shard 1/2 -o mixed > /dev/null 2>&1
[ -s mixed/shards/1-of-2.json ] || fail "the other list's shard wrote no record"
expect_error "mixed/shards/0-of-2.json and mixed/shards/1-of-2.json are shards of different batches" \
  reconstruct join mixed

[ "$failures" = 0 ] || exit 1
echo "reconstruct --batch shards and join: all checks passed"
