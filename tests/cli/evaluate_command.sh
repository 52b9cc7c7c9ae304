#!/usr/bin/env bash
# meshinv evaluate end to end on a tiny dataset manifest: a generator sample (a closed mesh,
# written to OBJ and read back through OpenMesh) and the real CC0 chicken OBJ (an open surface)
# as ground-truth assets (exact and approximate 3D IoU), photographed by `meshinv render` from known cameras, plus bad rows;
# checks every output, the skip reasons, resume, sharding, the no-prior variant (and that one
# folder refuses the other method), FID with Inception weights (random, converted by
# tools/convert_inception.py; at a reduced Inception input size to stay fast), the comparison of
# two evaluations and the sensitivity study.
# Usage: evaluate_command.sh MESHINV SCRATCH MODEL DATA INCEPTION
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/evaluate_command
model=$3
data=$4
inception=$5
rm -rf "$scratch" && mkdir -p "$scratch/ds/assets" && cd "$scratch" || exit 1
py=/usr/bin/python3

"$meshinv" generate --model "$model" --seed 3 --class 2 -o ds/assets/sample > /dev/null || fail "generate"
# The chicken in a canonical frame as the dataset's assets are (bounding-box centre at the origin,
# largest half-extent 1): its vertex lines rewritten, everything else of the OBJ kept.
mkdir -p ds/assets/chicken && cp "$data"/real/chicken/chicken.{mtl,jpg} ds/assets/chicken/
awk '$1 == "v" { n++; for (i = 2; i <= 4; i++) { x[n, i] = $i; if (n == 1 || $i < lo[i]) lo[i] = $i;
                 if (n == 1 || $i > hi[i]) hi[i] = $i } }
     { line[NR] = $0 }
     END { half = 0; for (i = 2; i <= 4; i++) if ((hi[i] - lo[i]) / 2 > half) half = (hi[i] - lo[i]) / 2
           n = 0; for (r = 1; r <= NR; r++) { split(line[r], f, " ")
             if (f[1] == "v") { n++; printf "v %.6f %.6f %.6f\n", (x[n, 2] - (lo[2] + hi[2]) / 2) / half,
               (x[n, 3] - (lo[3] + hi[3]) / 2) / half, (x[n, 4] - (lo[4] + hi[4]) / 2) / half }
             else print line[r] } }' "$data"/real/chicken/chicken.obj > ds/assets/chicken/chicken.obj
cat > ds/cam_a.json <<'JSON'
{"scale": 0.6, "translation": [0.05, -0.03], "rotation": [0.6124, 0.3536, -0.6124, 0.3536]}
JSON
cat > ds/cam_b.json <<'JSON'
{"scale": 0.55, "translation": [-0.04, 0.02], "rotation": [0.9239, 0.0, 0.3827, 0.0]}
JSON
cat > ds/cam_chicken.json <<'JSON'
{"scale": 0.7, "translation": [0.02, 0.0], "rotation": [0.9659, 0.0, 0.2588, 0.0]}
JSON
render() { "$meshinv" render "$@" --size 128 > /dev/null || fail "render $*"; }
render ds/assets/sample/sample.obj --camera ds/cam_a.json -o ds/a.png --mask-out ds/a_mask.png
render ds/assets/sample/sample.obj --camera ds/cam_b.json -o ds/b.png --mask-out ds/b_mask.png
render ds/assets/chicken/chicken.obj --camera ds/cam_chicken.json -o ds/c.png --mask-out ds/c_mask.png
cat > ds/manifest.csv <<'CSV'
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
a,val,sample,2,a.png,a_mask.png,cam_a.json,assets/sample/sample.obj,ok,
t,train,sample,2,b.png,b_mask.png,cam_b.json,assets/sample/sample.obj,ok,
missing,val,sample,2,nothere.png,a_mask.png,cam_a.json,assets/sample/sample.obj,ok,
b,val,sample,2,b.png,b_mask.png,cam_b.json,assets/sample/sample.obj,ok,
failed,val,jeep,0,,,,,skipped,"assimp: cannot read ""jeep.x"", unknown format"
nomesh,val,sample,2,a.png,a_mask.png,cam_a.json,assets/none.obj,ok,
chicken,val,chicken,1,c.png,c_mask.png,cam_chicken.json,assets/chicken/chicken.obj,ok,
CSV

fast=(--model "$model" --init-samples 4 --init-finalists 2 --iterations 3,2 --surface-samples 800
      --voxels 20 --threads 2 --seed 5)
"$meshinv" evaluate ds/manifest.csv "${fast[@]}" -o eval > out.txt 2> err.txt ||
  fail "evaluate exited $?: $(cat err.txt)"
for f in report.json report.md grid.png; do [ -s "eval/$f" ] || fail "eval/$f missing"; done
for id in a b chicken; do
  for f in mesh.obj mesh.png report.json overlay.png novel_views.png grid_row.png item.json; do
    [ -s "eval/items/$id/$f" ] || fail "eval/items/$id/$f missing"
  done
done
[ ! -e eval/items/t ] || fail "a train row was evaluated with the default --split val"
grep -q "skipped missing: .*nothere.png" err.txt || fail "no log line for the missing photo: $(cat err.txt)"
grep -q "FID skipped: no --inception weights" out.txt || fail "no FID note: $(cat out.txt)"
oiiotool --info eval/grid.png | grep -q "2092 x *808" ||
  fail "grid.png is not 8 tiles x 3 items: $(oiiotool --info eval/grid.png)"
"$py" - <<'PY' || fail "report content"
import json, math
r = json.load(open('eval/report.json'))
assert r['evaluated'] == 3 and r['rows'] == 6 and r['pending'] == 0, (r['evaluated'], r['rows'])
assert not r['fid']['computed'] and r['fid']['note'].startswith('FID skipped: no --inception'), r['fid']
reasons = {s['id']: s['reason'] for s in r['skipped']}
assert set(reasons) == {'missing', 'failed', 'nomesh'}, reasons
assert 'nothere.png' in reasons['missing'] and 'jeep.x' in reasons['failed'], reasons
assert 'none.obj' in reasons['nomesh'], reasons
items = {i['id']: i for i in r['items']}
for i in ('a', 'b', 'chicken'):
    m = items[i]['metrics']
    assert 0 <= m['mask_iou_input'] <= 1 and 0 < m['mask_iou_ground_truth'] <= 1, m
    assert math.isfinite(m['chamfer_l2']) and m['chamfer_l2'] > 0, m
    assert [f['threshold'] for f in m['fscores']] == [0.01, 0.02, 0.05], m['fscores']
    assert len(m['novel_views']['per_view']) == 12, m['novel_views']
    assert 0 < m['novel_views']['mask_iou'] <= 1 and m['novel_views']['psnr'] > 0, m['novel_views']
    s = items[i]['seconds']
    for k in ('read', 'initialisation', 'optimisation', 'surface_metrics', 'voxel_iou', 'novel_views', 'total'):
        assert s[k] >= 0, s
    assert items[i]['camera_source'] == 'dataset'
for i in ('a', 'b'):  # the sample is closed: an exact 3D IoU
    v = items[i]['metrics']['voxel_iou']
    assert v['computed'] and not v['approximate'] and v['resolution'] == 20, v
    assert 0 < v['iou'] == v['iou_exact'] <= 1 and v['method_asset'] == 'side_of_triangle_mesh', v
v = items['chicken']['metrics']['voxel_iou']  # the chicken is an open surface: a marked vote
assert v['computed'] and v['approximate'] and 'iou_exact' not in v, v
assert v['method_asset'] == 'parity_vote' and v['note'].startswith('asset not '), v
assert v['method_reconstruction'] == 'side_of_triangle_mesh', v
assert r['summary']['mask_iou_input']['count'] == 3 and r['summary']['voxel_iou']['count'] == 3
assert r['summary']['voxel_iou_exact']['count'] == 2
assert r['seconds_per_item']['total']['mean'] > 0
o = r['options']  # --precision: auto by default, resolved per machine
assert o['precision_requested'] == 'auto' and o['precision'] in ('fp32', 'bf16'), o
PY
grep -q "| chicken | chicken |" eval/report.md || fail "report.md lacks the chicken row"
grep -q "| missing | .*nothere.png" eval/report.md || fail "report.md lacks the skipped row"

# Resume: nothing is redone, the report is rewritten with the same items.
stamp=$(stat -c %Y eval/items/a/item.json)
sleep 1
"$meshinv" evaluate ds/manifest.csv "${fast[@]}" -o eval > out2.txt 2> err2.txt ||
  fail "resumed evaluate exited $?: $(cat err2.txt)"
grep -q "evaluated 0 items (3 done in all" out2.txt || fail "resume redid items: $(cat out2.txt)"
[ "$(stat -c %Y eval/items/a/item.json)" = "$stamp" ] || fail "resume rewrote an item"

# Shards: 0/2 takes rows 0, 2, 4 of the split (a, b, nomesh); missing and chicken stay pending.
"$meshinv" evaluate ds/manifest.csv "${fast[@]}" --shard 0/2 --quiet -o sharded 2> /dev/null ||
  fail "sharded evaluate exited $?"
[ -e sharded/items/a/item.json ] && [ -e sharded/items/b/item.json ] && [ ! -e sharded/items/chicken ] ||
  fail "shard 0/2 ran the wrong rows: $(ls sharded/items)"
[ -s sharded/shards/0-of-2.json ] && [ ! -e sharded/report.json ] ||
  fail "shard 0/2 wrote the run's report instead of its own record: $(ls sharded sharded/shards)"
# Joining before shard 1/2 is done is refused, naming it; with --allow-missing its rows are pending.
expect_error "shard(s) 1/2 are missing" evaluate join sharded
"$meshinv" evaluate join sharded --allow-missing > join.txt 2>&1 || fail "join --allow-missing: $(cat join.txt)"
grep -q "shard 1/2 has no record" join.txt || fail "join --allow-missing: $(cat join.txt)"
"$py" -c "import json; r = json.load(open('sharded/report.json')); assert r['pending'] == 2, r['pending']" ||
  fail "partly joined report's pending count"
# Shard 1/2 with the shard taken from a Slurm array task's environment, then the join: the report
# of one unsharded run (eval/), apart from what says how it ran.
SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=2 "$meshinv" evaluate ds/manifest.csv "${fast[@]}" \
  --shard slurm --quiet -o sharded > shard1.txt 2> /dev/null || fail "shard 1/2 exited $?"
grep -q "wrote sharded/shards/1-of-2.json" shard1.txt || fail "shard 1/2: $(cat shard1.txt)"
"$meshinv" evaluate join sharded > join.txt 2>&1 || fail "join exited $?: $(cat join.txt)"
"$py" "$(dirname "${BASH_SOURCE[0]}")/same_figures.py" sharded/report.json eval/report.json ||
  fail "the joined report differs from the unsharded one"
"$py" -c "import json; r = json.load(open('sharded/report.json'))
assert r['this_run']['shards'] == ['0/2', '1/2'], r['this_run']" || fail "the joined shards"
# Nor shards whose generator products ran at another precision (a record edited to say so).
mkdir -p other_precision/shards && cp sharded/shards/0-of-2.json other_precision/shards/
"$py" -c "import json; r = json.load(open('sharded/shards/1-of-2.json'))
r['header']['options']['precision'] = 'bf16' if r['header']['options']['precision'] == 'fp32' else 'fp32'
json.dump(r, open('other_precision/shards/1-of-2.json', 'w'))" || fail "the edited shard record"
expect_error "their options differ (.*\"precision\"" evaluate join other_precision
# Shards of another run (here another seed) are not joined with these.
"$meshinv" evaluate ds/manifest.csv "${fast[@]}" --seed 6 --shard 2/3 --quiet -o sharded \
  > /dev/null 2>&1 || fail "shard 2/3 exited $?"
expect_error "are of different runs" evaluate join sharded

# The camera estimated from the mask instead of the dataset's: aligned through the estimate.
"$meshinv" evaluate ds/manifest.csv "${fast[@]}" --camera estimate --limit 1 --quiet -o estimated \
  2> err.txt || fail "evaluate --camera estimate exited $?: $(cat err.txt)"
"$py" - <<'PY' || fail "estimated-camera report"
import json
r = json.load(open('estimated/report.json'))
assert r['evaluated'] == 1 and r['rows'] == 1, r['evaluated']
item = r['items'][0]
assert item['camera_source'] == 'estimated' and item['metrics']['chamfer_l2'] > 0, item
PY

# --mask auto: the reconstruction takes the photo's own mask (these rendered photos carry it in
# their alpha channel, so no segmenter is needed), the metrics still the manifest's.
"$meshinv" evaluate ds/manifest.csv "${fast[@]}" --mask auto --limit 1 --quiet -o automask \
  2> err.txt || fail "evaluate --mask auto exited $?: $(cat err.txt)"
"$py" - <<'PY' || fail "--mask auto report"
import json
r = json.load(open('automask/report.json'))
assert r['evaluated'] == 1 and r['options']['mask'] == 'auto', r['options']
item = r['items'][0]
assert item['mask_source'] == 'automatic', item['mask_source']
own = json.load(open('automask/items/a/report.json'))
assert own['mask_source'] == 'alpha', own['mask_source']
given = json.load(open('eval/items/a/item.json'))['metrics']['mask_iou_ground_truth']
assert abs(item['metrics']['mask_iou_ground_truth'] - given) < 0.02, (item['metrics'], given)
PY
expect_error "option --mask must be given or auto, got 'none'" \
  evaluate ds/manifest.csv "${fast[@]}" --mask none -o x

# FID with Inception weights: the 26 pictures' features per item, FID_1/10/12 over the 2 items.
"$meshinv" evaluate ds/manifest.csv "${fast[@]}" --limit 3 --inception "$inception" \
  --inception-size 75 -o eval_fid > out.txt 2> err.txt ||
  fail "evaluate --inception exited $?: $(cat err.txt)"
grep -q "FID_1 .*, FID_10 .*, FID_12 .* over 2 items" out.txt || fail "no FID line: $(cat out.txt)"
grep -q "^- FID (Inception weights .*2 items): FID_1 [0-9]" eval_fid/report.md ||
  fail "report.md lacks the FID: $(grep FID eval_fid/report.md)"
"$py" - <<'PY' || fail "FID report content"
import json, math
import numpy as np
r = json.load(open('eval_fid/report.json'))
f = r['fid']
assert f['computed'] and f['items'] == 2 and f['items_without_features'] == 0, f
assert f['weights']['input_size'] == 75 and len(f['weights']['hash']) > 0, f
for k in ('fid_1', 'fid_10', 'fid_12', 'fid_10_reference_filter'):
    assert math.isfinite(f[k]) and f[k] > 0, (k, f)
assert len({f['fid_10'], f['fid_12'], f['fid_10_reference_filter']}) == 3, f
for item in r['items']:
    assert item['inception']['input_size'] == 75 and item['seconds']['inception_features'] > 0, item
    x = np.load(f"eval_fid/items/{item['id']}/inception_features.npy")
    assert x.shape == (26, 2048) and np.isfinite(x).all() and x.std() > 0, x.shape
PY
# Sharded, the FID comes from the join, over every shard's stored features: the same figures.
# Shard 1/2 holds only the missing photo: it exits 1, and its record gives the reason.
fid_shard() {
  "$meshinv" evaluate ds/manifest.csv "${fast[@]}" --limit 3 --inception "$inception" \
    --inception-size 75 --shard "$1" --quiet -o fid_sharded > /dev/null 2>&1
}
fid_shard 0/2 || fail "evaluate --inception --shard 0/2 exited $?"
fid_shard 1/2 && fail "shard 1/2, whose only row fails, exited 0"
"$meshinv" evaluate join fid_sharded > /dev/null 2> err.txt || fail "FID join: $(cat err.txt)"
"$py" "$(dirname "${BASH_SOURCE[0]}")/same_figures.py" fid_sharded/report.json eval_fid/report.json ||
  fail "the joined FID report differs from the unsharded one"
# Features of another input size are not mixed into a FID: the resumed run has none to use.
"$meshinv" evaluate ds/manifest.csv "${fast[@]}" --limit 3 --inception "$inception" \
  --inception-size 80 --quiet -o eval_fid 2> err.txt || fail "resumed evaluate --inception exited $?"
"$py" -c "
import json; f = json.load(open('eval_fid/report.json'))['fid']
assert not f['computed'] and f['items_without_features'] == 2 and 'at least 2' in f['note'], f" ||
  fail "FID mixed features of another input size"
expect_error "nothere.safetensors" evaluate ds/manifest.csv "${fast[@]}" --inception nothere.safetensors -o bad
expect_error "not an Inception-v3 feature model" evaluate ds/manifest.csv "${fast[@]}" \
  --inception "$model" -o bad
expect_error "--inception-size goes with --inception" evaluate ds/manifest.csv "${fast[@]}" \
  --inception-size 75 -o bad

# The no-prior baseline as the method variant: the same metrics, the method recorded, no model.
np_fast=(--no-prior --rings 16 --texture-size 32 --texture-start grey --smoothness-weight 2e-3
         --iterations 3,2 --surface-samples 800 --voxels 20 --threads 2 --seed 5)
"$meshinv" evaluate ds/manifest.csv "${np_fast[@]}" --limit 1 --quiet -o eval_np 2> err.txt ||
  fail "evaluate --no-prior exited $?: $(cat err.txt)"
[ -s eval_np/items/a/mesh.obj ] && [ ! -e eval_np/items/a/z.npy ] || fail "eval_np/items/a outputs"
grep -q "^# Evaluation report: no-prior baseline" eval_np/report.md ||
  fail "report.md title: $(head -1 eval_np/report.md)"
"$py" - <<'PY' || fail "no-prior report content"
import json
r = json.load(open('eval_np/report.json'))
assert list(r)[0] == 'method' and r['method'] == 'no_prior' and r['model'] is None, list(r)[:3]
assert r['no_prior']['template_rings'] == 16 and r['no_prior']['texture_resolution'] == 32, r['no_prior']
assert r['no_prior']['texture_start'] == 'grey' and r['options']['smoothness_weight'] == 2e-3, r['options']
assert 'init_samples' not in r['options'] and r['evaluated'] == 1, r['options']
item = r['items'][0]
assert item['method'] == 'no_prior' and item['metrics']['chamfer_l2'] > 0, item
assert 0 < item['metrics']['mask_iou_ground_truth'] <= 1, item['metrics']
assert len(item['metrics']['novel_views']['per_view']) == 12
rec = json.load(open('eval_np/items/a/report.json'))
assert rec['method'] == 'no_prior' and rec['z'] is None, rec['method']
assert json.load(open('eval/report.json'))['method'] == 'gan_inversion'
PY
# One folder holds one method: resuming with the other is refused, naming the item.
expect_error "eval_np/items/a/item.json: was written by method no_prior" evaluate ds/manifest.csv \
  "${fast[@]}" --limit 1 -o eval_np
expect_error "eval/items/a/item.json: was written by method gan_inversion" evaluate ds/manifest.csv \
  "${np_fast[@]}" -o eval
expect_error "does not apply to --no-prior" evaluate ds/manifest.csv --no-prior --model "$model" -o bad
expect_error "goes with --no-prior" evaluate ds/manifest.csv --model "$model" --rings 16 -o bad
expect_error "--mask-loss is an ablation of the GAN inversion" evaluate ds/manifest.csv --no-prior \
  --mask-loss iou -o bad
expect_error "option --mask-loss" evaluate ds/manifest.csv --model "$model" --mask-loss dice -o bad

# An ablation is one evaluate run: the IoU mask loss in place of the Chamfer one, recorded.
"$meshinv" evaluate ds/manifest.csv "${fast[@]}" --limit 1 --mask-loss iou -o ablation \
  > out.txt 2> err.txt || fail "evaluate --mask-loss iou exited $?: $(cat err.txt)"
"$py" - <<'PY' || fail "ablation report"
import json
w = json.load(open('ablation/report.json'))['options']['loss_weights']
assert w['chamfer_mask'] == 0 and w['iou_mask'] == 10 and w['chamfer_texture_pixel'] == 1, w
item = json.load(open('ablation/items/a/report.json'))['options']
assert item['iou_mask']['enabled'] and not item['chamfer_mask']['enabled'], item
PY

# Prior vs baseline side by side on the items both have (item a).
"$meshinv" evaluate compare eval eval_np -o comparison.md 2> err.txt ||
  fail "compare exited $?: $(cat err.txt)"
grep -q "items in common: 1 (A has 3, B has 1)" comparison.md || fail "compare counts: $(cat comparison.md)"
grep -q "^| mask_iou_input | [0-9.e-]* | [0-9.e-]* | [0-9.e-]* | [0-9.e-]* | 1 | [01] | [01] |" comparison.md ||
  fail "compare table: $(cat comparison.md)"
grep -q "^| chamfer_l2 ↓ |" comparison.md || fail "compare lacks the Chamfer row: $(cat comparison.md)"
expect_error "nothere/report.json" evaluate compare eval nothere

# The Appendix C sensitivity study.
"$meshinv" evaluate sensitivity --model "$model" --samples 3 --etas 1e-4,1e-3,1e-2,1e-1 --size 64 \
  --surface-samples 400 --threads 2 --quiet -o sens 2> err.txt || fail "sensitivity exited $?: $(cat err.txt)"
for f in sensitivity.json sensitivity.md sensitivity.png sensitivity.svg; do
  [ -s "sens/$f" ] || fail "sens/$f missing"
done
"$py" - <<'PY' || fail "sensitivity content"
import json
s = json.load(open('sens/sensitivity.json'))
assert len(s['points']) == 12 and s['points_columns'][2] == 'chamfer_3d', len(s['points'])
fits = {f['loss']: f for f in s['fits']}
assert set(fits) == {'chamfer_mask', 'soft_iou', 'soft_l1', 'hard_iou', 'hard_l1'}, fits
assert fits['chamfer_mask']['points'] >= 6 and fits['chamfer_mask']['slope'] > 0, fits
PY

# Bad input: a clean error, nothing written.
expect_error "nothere.csv" evaluate nothere.csv --model "$model" -o bad
expect_error "option --split" evaluate ds/manifest.csv --model "$model" --split test -o bad
expect_error "option --shard" evaluate ds/manifest.csv --model "$model" --shard 2/2 -o bad
expect_error "option --thresholds" evaluate ds/manifest.csv --model "$model" --thresholds 0.1,x -o bad
expect_error "option --samples" evaluate sensitivity --model "$model" --samples 0 -o bad

[ "$failures" = 0 ] || exit 1
echo "evaluate command: all checks passed"
