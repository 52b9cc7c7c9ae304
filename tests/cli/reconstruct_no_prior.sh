#!/usr/bin/env bash
# meshinv reconstruct --no-prior: the baseline that fits the mesh and texture maps directly writes
# the reconstruction's files (no z, no model) for the tests' generator-sample photo and for a
# real rendered car of a held-out asset (samples/photos/), reproducibly; clean failures on
# options that do not fit it.
# Usage: reconstruct_no_prior.sh MESHINV SCRATCH MODEL SAMPLES (MODEL: renders the sample photo;
# SAMPLES: samples/photos).
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/reconstruct_no_prior
model=$3
samples=$4
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
py=/usr/bin/python3

make_sample_photo "$model"
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png --camera inputs/camera.json \
  --no-prior --rings 16 --texture-size 32 --iterations 30,20 -o a > out.txt 2> err.txt \
  || fail "reconstruct --no-prior exited $?: $(cat err.txt)"
for f in mesh.obj mesh.mtl mesh.png mesh.ply report.json turntable.png overlay.png loss.svg \
  camera.json; do
  [ -s "a/$f" ] || fail "a/$f missing"
done
[ ! -e a/z.npy ] || fail "the baseline has no z, but z.npy was written"
[ "$(grep -c '^v ' a/mesh.obj)" = 482 ] || fail "mesh.obj vertex count (16 rings)"
"$py" -c "import struct; print(*struct.unpack('>II', open('a/mesh.png', 'rb').read()[16:24]))" \
  | grep -qx "512 512" || fail "--no-prior: mesh.png is not the 512² photo texture (the 32² fitted map fills it)"
"$py" - <<'PY' || fail "report.json content (sample photo)"
import json
r = json.load(open('a/report.json'))
assert r['method'] == 'no_prior' and r['model'] is None and r['z'] is None, r['method']
assert r['no_prior']['template_rings'] == 16 and r['no_prior']['texture_resolution'] == 32
assert r['no_prior']['texture_start'] == 'photo-mean'
assert [s['iterations'] for s in r['stages']] == [30, 20]
assert r['options']['smoothness'] == {'enabled': True, 'weight': 1e-3}, r['options']['smoothness']
assert r['options']['latent']['enabled'] is False
assert r['camera_source'] == 'given'
assert r['final_losses']['total'] < r['initial_losses']['total']
print('sample photo: mask IoU', r['mask_iou'])
assert r['mask_iou'] > 0.7, r['mask_iou']
PY

# A real car of a held-out asset, its camera given in the whole photo's frame (as the dataset
# writes it), on the cars template (31 rings, the default).
car=torcs-car4-trb1_0006
"$meshinv" reconstruct "$samples/$car.png" --mask "$samples/${car}_mask.png" \
  --photo-camera "$samples/${car}_camera.json" --no-prior --iterations 30,20 --quiet -o car \
  2> err.txt || fail "reconstruct --no-prior on $car exited $?: $(cat err.txt)"
[ "$(grep -c '^v ' car/mesh.obj)" = 962 ] || fail "mesh.obj vertex count (31 rings)"
"$py" - <<'PY' || fail "report.json content (real car)"
import json
r = json.load(open('car/report.json'))
assert r['method'] == 'no_prior' and r['no_prior']['template_rings'] == 31
print('real car: mask IoU', r['mask_iou'])
assert r['mask_iou'] > 0.5, r['mask_iou']  # 50 iterations; 0.75 after the default 200
PY

# Camera estimated from the mask as the inversion does (on the undeformed template); twice:
# the same mesh bit for bit.
for out in c c2; do
  "$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png --no-prior --rings 16 \
    --texture-size 16 --iterations 4 --json-progress -o $out > progress.txt 2> /dev/null \
    || fail "reconstruct --no-prior without a camera"
done
cmp -s c/mesh.obj c2/mesh.obj || fail "same seed, different mesh.obj"
cmp -s c/mesh.png c2/mesh.png || fail "same seed, different texture"
"$py" - <<'PY' || fail "estimated camera"
import json
lines = [json.loads(l) for l in open('progress.txt')]
assert lines[-1]['done'] is True and 'camera' in {l.get('phase') for l in lines}
r = json.load(open('c/report.json'))
assert r['camera_source'] == 'estimated from the mask' and r['camera_estimate']['hypotheses'] > 0
PY

expect_error "does not apply to --no-prior" reconstruct inputs/photo.png --no-prior --model "$model" -o x
expect_error "does not apply to --no-prior" reconstruct inputs/photo.png --no-prior --class 1 -o x
expect_error "goes with --no-prior" reconstruct inputs/photo.png --rings 16 -o x
expect_error "multiple of 4" reconstruct inputs/photo.png --no-prior --texture-size 30 -o x
expect_error "16 or 31" reconstruct inputs/photo.png --no-prior --rings 20 -o x
expect_error "photo-mean or grey" reconstruct inputs/photo.png --no-prior --texture-start white -o x
expect_error "at most one of --camera and --photo-camera" reconstruct inputs/photo.png --no-prior \
  --camera inputs/camera.json --photo-camera inputs/camera.json -o x
expect_error "empty_mask.png: mask is empty" reconstruct inputs/empty.png --mask inputs/empty_mask.png --no-prior -o x

[ "$failures" = 0 ] || exit 1
echo "reconstruct --no-prior: all checks passed"
