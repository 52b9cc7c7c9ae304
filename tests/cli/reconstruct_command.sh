#!/usr/bin/env bash
# meshinv reconstruct: a photo rendered from the model is inverted into every output file,
# reproducibly; progress for machines; clean failures (non-zero exit, nothing written) on bad input.
# Usage: reconstruct_command.sh MESHINV SCRATCH MODEL (MODEL: the small class-conditional
# generator of the parity fixture: latent 8, 5 classes, 8² mesh map, 128² texture).
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/reconstruct_command
model=$3
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
py=/usr/bin/python3

# The photo: a generator sample rendered from a known camera (RGBA; alpha = silhouette).
make_sample_photo "$model"
cat > inputs/huge.json <<'JSON'
{"scale": 20, "translation": [0, 0], "rotation": [1, 0, 0, 0]}
JSON
render --camera inputs/huge.json -o inputs/full.png --mask-out inputs/full_mask.png
render --camera inputs/camera.json --size 128 -o inputs/small.png --mask-out inputs/small_mask.png

fast=(--model "$model" --class 2 --init-samples 4 --init-finalists 2 --iterations 3,2 --seed 5
  --refine 4)
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" \
  --camera inputs/camera.json -o a > out.txt 2> err.txt || fail "reconstruct exited $?: $(cat err.txt)"
for f in mesh.obj mesh.mtl mesh.png mesh.ply report.json turntable.png overlay.png loss.svg \
  camera.json z.npy; do
  [ -s "a/$f" ] || fail "a/$f missing"
done
[ -z "$(ls -A a | grep partial)" ] || fail "staging folder left behind"
[ "$(grep -c '^v ' a/mesh.obj)" = 482 ] || fail "mesh.obj vertex count"
grep -q 'feature-level Chamfer texture term is off' err.txt || fail "no warning about the feature term"
grep -q '<polyline' a/loss.svg || fail "loss.svg has no curve"
"$py" - <<'PY' || fail "report.json content"
import json, numpy as np
r = json.load(open('a/report.json'))
assert [s['iterations'] for s in r['stages']] == [3, 2, 4], r['stages']  # + the refinement
assert 0 <= r['mask_iou'] <= 1
assert r['refinement']['iterations'] == 4 and r['options']['refinement']['iterations'] == 4
assert r['refinement']['mask_iou_after'] == r['mask_iou']
assert 0 <= r['refinement']['mask_iou_before'] <= 1
assert 'residual' in r['stages'][2]['losses'][0]
si = r['self_intersections']  # the random test model's crumpled shapes keep some
assert si['remaining'] == r['mesh_checks']['output']['self_intersections'], si
assert si['status'] == f"remaining {si['remaining']}" if si['remaining'] else \
    si['status'] in ('none found', 'removed by refinement', 'repaired'), si
assert r['camera_source'] == 'given' and r['class'] == 2
# A given camera is kept by default (the refinement keeps it too); an estimated one is tuned (below).
assert r['options']['camera_fine_tuning'] == 'automatic' and r['camera_fine_tuned'] is False
start = [r['initial_camera']['scale'], *r['initial_camera']['translation']]
assert start == [r['camera']['scale'], *r['camera']['translation']], (start, r['camera'])
assert len(r['z']) == 8 and np.allclose(np.load('a/z.npy')[0], r['z'])
for k in ('chamfer_mask', 'chamfer_texture_pixel', 'latent', 'total'):
    assert k in r['stages'][0]['losses'][0]
assert r['options']['chamfer_texture_feature']['enabled'] is False
assert len(r['model']['fnv1a64']) == 16 and r['timings_seconds']['total'] > 0
assert r['options']['init_samples'] == 4 and r['options']['init_finalists'] == 2
assert r['options']['seed'] == 5
assert 'closed' in json.dumps(r['mesh_checks']), r['mesh_checks']
PY

# --frame canonical: the model's own frame; the default (upright) is it turned y up, front +z, with
# camera.json following (a model file without axes: up +z, front +y). Report and overlay agree.
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --camera inputs/camera.json \
  --frame canonical -o canonical --quiet > /dev/null 2> err.txt || fail "--frame canonical: $(cat err.txt)"
"$py" - <<'PY' || fail "--frame: the written meshes, cameras and reports"
import json, struct, numpy as np
def verts(f): return np.array([list(map(float, l.split()[1:4])) for l in open(f) if l.startswith('v ')])
up, can = verts('a/mesh.obj'), verts('canonical/mesh.obj')
assert np.allclose(up, can[:, [0, 2, 1]] * [-1, 1, 1], atol=1e-5), 'upright is not (-x, z, y)'
a, c = json.load(open('a/report.json')), json.load(open('canonical/report.json'))
assert a['frame']['name'] == 'upright' and c['frame']['name'] == 'canonical'
assert a['frame']['model_up_axis'] == '+z' and a['frame']['model_front_axis'] == '+y'
assert a['camera'] == c['camera'], 'the solved camera is the same in both reports'
assert json.load(open('canonical/camera.json'))['rotation'] == c['camera']['rotation']
assert json.load(open('a/camera.json'))['rotation'] == a['frame']['camera']['rotation']
assert a['input_view'] == c['input_view'] and a['input_view']['pixels'] > 0, a['input_view']
w, h = struct.unpack('>II', open('a/overlay.png', 'rb').read()[16:24])
n = a['options']['image_size']
assert (w, h) == (4 * n + 5 * 4, n + 2 * 4), (w, h)  # four crop-sized panels, 4-pixel gaps
PY
expect_error 'option --frame: must be upright, photo or canonical, got "sideways"' \
  reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --frame sideways -o x

# The ablation switches of the paper's Table 4 / Table 6 and the silhouette term, in report.json.
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --camera inputs/camera.json \
  --mask-loss l1 --mask-weight 4 --silhouette-weight 2.5 --spatial-threshold 0.2 --fixed-camera \
  -o ablation --quiet > /dev/null 2> err.txt || fail "reconstruct with ablation options: $(cat err.txt)"
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --camera inputs/camera.json \
  --mask-loss iou --texture-loss l1 --fine-tune-camera -o ablation_iou --quiet > /dev/null 2> err.txt \
  || fail "reconstruct with --mask-loss iou --texture-loss l1: $(cat err.txt)"
"$py" - <<'PY' || fail "report.json of the ablation options"
import json
r = json.load(open('ablation/report.json'))
def camera(c): return [c['scale'], *c['translation'], *c['rotation']]
o = r['options']
assert o['chamfer_mask']['enabled'] is False and o['l1_mask'] == {'enabled': True, 'weight': 4.0}, o
assert o['iou_mask'] == {'enabled': True, 'weight': 2.5}, o
assert o['camera_fine_tuning'] == 'off' and r['camera_fine_tuned'] is False, o
assert o['chamfer_texture_spatial_threshold'] == 0.2, o
assert abs(o['chamfer_texture_spatial_offset'] - (1 - 0.4 ** 2)) < 1e-9, o
# The camera as given, its quaternion normalised (the rotation the projection used).
start = camera(r['initial_camera'])
norm = sum(v * v for v in start[3:]) ** 0.5
start = start[:3] + [v / norm for v in start[3:]]
assert max(abs(a - b) for a, b in zip(camera(r['camera']), start)) < 1e-6, r['camera']
loss = r['stages'][0]['losses'][0]
assert loss['l1_mask'] > 0 and loss['iou_mask'] > 0 and loss['chamfer_mask'] == 0, loss
r = json.load(open('ablation_iou/report.json'))
o = r['options']
assert o['iou_mask'] == {'enabled': True, 'weight': 10.0} and not o['chamfer_mask']['enabled'], o
assert o['l1_texture'] == {'enabled': True, 'weight': 1.0}, o
assert not o['chamfer_texture_pixel']['enabled'] and o['camera_fine_tuning'] == 'on', o
assert r['camera_fine_tuned'] is True
loss = r['stages'][0]['losses'][0]
assert loss['l1_texture'] > 0 and loss['chamfer_texture_pixel'] == 0, loss
assert max(abs(a - b) for a, b in zip(camera(r['camera']), camera(r['initial_camera']))) > 1e-4
PY
grep -q 'soft IoU' ablation/loss.svg || fail "loss.svg has no soft IoU curve"
expect_error "option --mask-loss: mask loss must be chamfer, iou or l1, not 'dice'" \
  reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --mask-loss dice -o x
expect_error "option --texture-loss: texture loss must be chamfer or l1" \
  reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --texture-loss iou -o x
expect_error "already the mask loss" reconstruct inputs/photo.png --mask inputs/mask.png \
  "${fast[@]}" --mask-loss iou --silhouette-weight 1 -o x
expect_error "option --silhouette-weight must be ≥ 0" reconstruct inputs/photo.png \
  --mask inputs/mask.png "${fast[@]}" --silhouette-weight -1 -o x
expect_error "option --spatial-threshold applies to the Chamfer texture loss only" \
  reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --texture-loss l1 \
  --spatial-threshold 0.1 -o x
expect_error "the camera cannot be both kept fixed and fine-tuned" \
  reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --fixed-camera \
  --fine-tune-camera -o x
[ ! -e x ] || fail "a rejected option left output behind"

# Subdivided output: one Loop level adds a vertex per edge (482 + 1440), texture kept.
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" \
  --camera inputs/camera.json --subdivide 1 -o subdivided --quiet > /dev/null 2>&1 || fail "--subdivide 1"
[ "$(grep -c '^v ' subdivided/mesh.obj)" = 1922 ] || fail "subdivided mesh.obj vertex count"

# The default model from MESHINV_MODEL (no --model), the texture resampled to 32².
MESHINV_MODEL=$model "$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png --class 2 \
  --init-samples 2 --iterations 1 --camera inputs/camera.json --texture-size 32 -o resized \
  --quiet > /dev/null 2>&1 || fail "reconstruct with MESHINV_MODEL and --texture-size"
"$py" -c "import struct; print(*struct.unpack('>II', open('resized/mesh.png', 'rb').read()[16:24]))" \
  | grep -qx "32 32" || fail "--texture-size 32 did not give a 32x32 mesh.png"
MESHINV_MODEL=$PWD/nowhere.safetensors expect_error "nowhere.safetensors: no such model file" \
  reconstruct inputs/photo.png --mask inputs/mask.png --class 2 -o x

# Same seed: the same mesh, bit for bit.
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" \
  --camera inputs/camera.json -o b --quiet > /dev/null 2>&1 || fail "second reconstruct"
cmp -s a/mesh.obj b/mesh.obj || fail "same seed, different mesh.obj"
cmp -s a/mesh.png b/mesh.png || fail "same seed, different texture"

# Camera estimated from the mask (the photo's alpha), progress as JSON lines.
"$meshinv" reconstruct inputs/photo.png "${fast[@]}" --json-progress -o c > progress.txt 2> /dev/null \
  || fail "reconstruct without --camera"
"$py" - <<'PY' || fail "json progress / estimated camera"
import json
lines = [json.loads(l) for l in open('progress.txt')]
assert lines[-1]['done'] is True, lines[-1]
phases = {l.get('phase') for l in lines}
assert {'camera', 'init', 'stage 1', 'stage 2'} <= phases, phases
r = json.load(open('c/report.json'))
assert r['camera_source'] == 'estimated from the mask' and r['camera_estimate']['hypotheses'] > 0
assert r['camera_fine_tuned'] is True and r['camera'] != r['initial_camera'], r['camera']
PY

# Batch: one Inverter for the list, items in shards, finished items skipped, a bad item fails alone.
cp inputs/photo.png inputs/second.png && cp inputs/photo.png inputs/third.png
cat > inputs/list.csv <<'CSV'
photo,mask,class,camera
photo.png,mask.png,2,camera.json
second.png,,2,
third.png,full_mask.png,2,
CSV
batch=(--model "$model" --init-samples 2 --iterations 2 --quiet --batch inputs/list.csv -o batch)
"$meshinv" reconstruct "${batch[@]}" --shard 1/2 > shard1.txt 2>&1 || fail "shard 1/2: $(cat shard1.txt)"
grep -q "1 reconstructed, 0 already done, 0 failed" shard1.txt || fail "shard 1/2: $(cat shard1.txt)"
[ -s batch/second/report.json ] && [ ! -e batch/photo ] || fail "shard 1/2 ran the wrong items"
"$meshinv" reconstruct "${batch[@]}" --shard 0/2 > shard0.txt 2>&1 && fail "a failing item gave exit 0"
grep -q "1 reconstructed, 0 already done, 1 failed" shard0.txt || fail "shard 0/2: $(cat shard0.txt)"
grep -q "item 2 .*whole frame" shard0.txt || fail "item 2's error: $(cat shard0.txt)"
[ -s batch/photo/report.json ] || fail "batch/photo missing"
"$meshinv" reconstruct "${batch[@]}" > again.txt 2>&1
grep -q "0 reconstructed, 2 already done, 1 failed" again.txt || fail "resume: $(cat again.txt)"
expect_error "option --shard expects i/N" reconstruct "${batch[@]}" --shard 2/2

# A model of another architecture: the same file with other metadata.
"$py" - "$model" <<'PY'
import json, struct, sys
data = open(sys.argv[1], 'rb').read()
n = struct.unpack('<Q', data[:8])[0]
header = json.loads(data[8:8 + n])
header['__metadata__']['architecture'] = 'vgg19_relu3_1'
text = json.dumps(header).encode()
open('other.safetensors', 'wb').write(struct.pack('<Q', len(text)) + text + data[8 + n:])
PY
touch not_a_folder
ok=(--model "$model" --class 2 --init-samples 2 --iterations 1)
expect_error "empty_mask.png: mask is empty" reconstruct inputs/photo.png --mask inputs/empty_mask.png "${ok[@]}" -o x
expect_error "whole frame" reconstruct inputs/photo.png --mask inputs/full_mask.png "${ok[@]}" -o x
expect_error "small_mask.png: mask is 128x128" reconstruct inputs/photo.png --mask inputs/small_mask.png "${ok[@]}" -o x
expect_error "not a generator model" reconstruct inputs/photo.png --mask inputs/mask.png \
  --model other.safetensors --class 2 -o x
expect_error "not_a_folder" reconstruct inputs/photo.png --mask inputs/mask.png "${ok[@]}" -o not_a_folder/x
expect_error "class-conditional" reconstruct inputs/photo.png --mask inputs/mask.png \
  --model "$model" --init-samples 2 --iterations 1 -o x
expect_error "option --iterations" reconstruct inputs/photo.png --mask inputs/mask.png \
  --model "$model" --class 2 --iterations 1,x -o x
expect_error "missing.png" reconstruct missing.png --mask inputs/mask.png "${ok[@]}" -o x
expect_error "option --refine must be in \[0, 10000\], got -1" reconstruct inputs/photo.png \
  --mask inputs/mask.png "${ok[@]}" --refine -1 -o x
expect_error "option --refine expects an integer" reconstruct inputs/photo.png \
  --mask inputs/mask.png "${ok[@]}" --refine many -o x
expect_error "refine does not apply to --no-prior" reconstruct inputs/photo.png \
  --mask inputs/mask.png --no-prior --refine 5 -o x
rm -f other.safetensors not_a_folder

[ "$failures" = 0 ] && echo "reconstruct command: all checks passed"
exit "$failures"
