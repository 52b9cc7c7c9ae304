#!/usr/bin/env bash
# Sharded runs on a real Slurm: a single-node cluster started in the scratch folder
# (tests/support/single_node_slurm.sh), `scripts/slurm/submit.sh evaluate 2` (an sbatch --array
# of 2 tasks with --shard slurm, then the join chained with --dependency=afterany), waited for,
# and the joined report compared with one unsharded run over the same rows: the same items and
# figures. Skipped (77), saying why, without root or Slurm's daemons, or when the cluster does not
# come up.
# Usage: slurm_array.sh MESHINV SCRATCH MODEL SOURCE_DIR
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/cli_checks.sh"
source "$here/../support/single_node_slurm.sh"
meshinv=$1
scratch=$2/slurm_array
model=$3
source_dir=$4
py=/usr/bin/python3
skip() { echo "SKIPPED: $*"; exit 77; }
[ "$(id -u)" = 0 ] || skip "the single-node Slurm runs its daemons as root; run as root (CI does)"
for daemon in munged slurmctld slurmd sbatch; do
  command -v "$daemon" > /dev/null || skip "$daemon not found: apt-get install slurm-wlm munge"
done
rm -rf "$scratch" && mkdir -p "$scratch/ds" "$scratch/pgt_ds" && cd "$scratch" || exit 1
trap 'stop_single_node_slurm "$scratch/cluster"' EXIT
start_single_node_slurm "$scratch/cluster" || skip "the single-node Slurm did not come up"

# A dataset of three rows: two views of a generator sample, one photo that is missing.
"$meshinv" generate --model "$model" --seed 3 --class 2 -o ds/sample > /dev/null || fail "generate"
echo '{"scale": 0.6, "translation": [0.05, -0.03], "rotation": [0.6124, 0.3536, -0.6124, 0.3536]}' > ds/cam_a.json
echo '{"scale": 0.55, "translation": [-0.04, 0.02], "rotation": [0.9239, 0.0, 0.3827, 0.0]}' > ds/cam_b.json
for view in a b; do
  "$meshinv" render ds/sample/sample.obj --camera "ds/cam_$view.json" --size 128 -o "ds/$view.png" \
    --mask-out "ds/${view}_mask.png" > /dev/null || fail "render $view"
done
cat > ds/manifest.csv <<'CSV'
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
a,val,sample,2,a.png,a_mask.png,cam_a.json,sample/sample.obj,ok,
missing,val,sample,2,nothere.png,a_mask.png,cam_a.json,sample/sample.obj,ok,
b,val,sample,2,b.png,b_mask.png,cam_b.json,sample/sample.obj,ok,
CSV
fast=(--model "$model" --init-samples 4 --init-finalists 2 --iterations 3,2 --surface-samples 800
      --voxels 20 --seed 5)

MESHINV=$meshinv WAIT=1 SBATCH_OPTIONS="--cpus-per-task=1" timeout 300 \
  "$source_dir/scripts/slurm/submit.sh" evaluate 2 ds/manifest.csv sharded "${fast[@]}" \
  > submit.txt 2>&1 || fail "submit.sh (waiting for the join) exited $?: $(cat submit.txt slurm-*.out)"
grep -q "array job .*: 2 tasks of meshinv evaluate" submit.txt || fail "submit.sh: $(cat submit.txt)"
[ -s sharded/shards/0-of-2.json ] && [ -s sharded/shards/1-of-2.json ] ||
  fail "the array's tasks left no shard records: $(ls sharded sharded/shards; cat slurm-*.out)"
grep -q "joined 2 shard(s): 2 items done, 1 skipped, 0 pending" slurm-meshinv-join-*.out ||
  fail "the join's log: $(cat slurm-meshinv-join-*.out)"

"$meshinv" evaluate ds/manifest.csv "${fast[@]}" --threads 1 --quiet -o whole 2> /dev/null ||
  fail "the unsharded evaluate exited $?"
same() { "$py" "$here/same_figures.py" "$@"; }
same sharded/report.json whole/report.json || fail "the joined report differs from the unsharded one"
"$py" -c "import json; r = json.load(open('sharded/report.json'))
assert [i['id'] for i in r['items']] == ['a', 'b'] and r['this_run']['shards'] == ['0/2', '1/2'], r" ||
  fail "the joined items and shards"
# pseudogt by asset: two assets (the template sphere under two names), one per task.
"$meshinv" template -o pgt_ds/template.obj > /dev/null || fail "template"
cp ds/cam_a.json ds/cam_b.json pgt_ds/
for view in a b; do
  "$meshinv" render pgt_ds/template.obj --camera "pgt_ds/cam_$view.json" --size 64 \
    -o "pgt_ds/$view.png" --mask-out "pgt_ds/${view}_mask.png" > /dev/null || fail "render $view"
done
cat > pgt_ds/manifest.csv <<'CSV'
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
s1,train,sphere,0,a.png,a_mask.png,cam_a.json,template.obj,ok,
b1,train,ball,1,b.png,b_mask.png,cam_b.json,template.obj,ok,
s2,train,sphere,0,b.png,b_mask.png,cam_b.json,template.obj,ok,
CSV
pgt=(--resolution 32 --fit-iterations 10 --fit-views 2 --fit-size 32 --sheet-items 2)
MESHINV=$meshinv WAIT=1 SBATCH_OPTIONS="--cpus-per-task=1" timeout 300 \
  "$source_dir/scripts/slurm/submit.sh" pseudogt 2 pgt_ds/manifest.csv pgt_sharded "${pgt[@]}" \
  > submit_pgt.txt 2>&1 || fail "submit.sh pseudogt exited $?: $(cat submit_pgt.txt slurm-*pseudogt*.out)"
"$meshinv" pseudogt pgt_ds/manifest.csv "${pgt[@]}" --threads 1 --quiet -o pgt_whole > /dev/null 2>&1 ||
  fail "the unsharded pseudogt exited $?"
cmp -s pgt_whole/manifest.csv pgt_sharded/manifest.csv ||
  fail "the joined pseudo-GT manifest differs from the unsharded one: $(ls pgt_sharded)"
same pgt_sharded/report.json pgt_whole/report.json ||
  fail "the joined pseudo-GT report differs from the unsharded one"

# reconstruct --batch: two sample photos, one per task (the no-prior baseline, to stay fast).
mkdir -p batch
for car in assimp-jeep1_0003 assimp-jeep1_0007; do
  cp "$source_dir/samples/photos/$car.png" "$source_dir/samples/photos/${car}_mask.png" batch/
done
printf 'photo,mask,class,camera\n%s\n%s\n' assimp-jeep1_0003.png,assimp-jeep1_0003_mask.png,, \
  assimp-jeep1_0007.png,assimp-jeep1_0007_mask.png,, > batch/list.csv
baseline=(--no-prior --rings 16 --texture-size 16 --iterations 4)
MESHINV=$meshinv WAIT=1 SBATCH_OPTIONS="--cpus-per-task=1" timeout 300 \
  "$source_dir/scripts/slurm/submit.sh" reconstruct 2 batch/list.csv batch_sharded "${baseline[@]}" \
  > submit_batch.txt 2>&1 ||
  fail "submit.sh reconstruct exited $?: $(cat submit_batch.txt slurm-*reconstruct*.out)"
"$meshinv" reconstruct --batch batch/list.csv "${baseline[@]}" --threads 1 --quiet -o batch_whole \
  > /dev/null 2>&1 || fail "the unsharded reconstruct --batch exited $?"
"$py" - <<'PY' || fail "the joined batch report differs from the unsharded one"
import json
def comparable(path):
    r = json.load(open(path))
    assert r["summary"]["done"] == 2, r["summary"]
    del r["shards"], r["summary"]["item_seconds"]
    for item in r["items"]:
        del item["seconds"]
    return r
joined = comparable("batch_sharded/batch_report.json")
assert joined == comparable("batch_whole/batch_report.json"), joined
assert json.load(open("batch_sharded/batch_report.json"))["shards"]["reported"] == ["0/2", "1/2"]
PY

echo "slurm array: $failures failure(s)"
[ "$failures" = 0 ]
