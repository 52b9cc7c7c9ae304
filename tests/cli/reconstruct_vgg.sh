#!/usr/bin/env bash
# The feature-level (VGG relu3_1) Chamfer texture term end to end: a random-weight VGG-19 in
# torchvision's layout (tests/parity/reference_vgg.py), converted by tools/convert_vgg.py, turns
# the term on in reconstruct and evaluate with --vgg (the reference's objective; our reverse pixel
# direction with --reverse-texture-weight); report.json shows the terms' losses. A missing, truncated or
# foreign VGG file is an error naming it, before any work and with nothing written.
# Usage: reconstruct_vgg.sh MESHINV SCRATCH MODEL TORCH_PYTHON SOURCE_DIR
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/reconstruct_vgg
model=$3
torch_python=$4
source_dir=$5
rm -rf "$scratch" && mkdir -p "$scratch/vgg" && cd "$scratch" || exit 1
py=/usr/bin/python3

"$torch_python" "$source_dir/tests/parity/reference_vgg.py" make vgg > /dev/null || fail "random vgg19"
"$torch_python" "$source_dir/tools/convert_vgg.py" vgg/vgg19.pth vgg.safetensors > /dev/null ||
  fail "convert_vgg.py"
make_sample_photo "$model"

# --refine 0: every stage record then holds the reference's objective alone (the refinement's
# smoothness, silhouette and residual terms are ours; evaluate below refines, feature term kept).
fast=(--model "$model" --class 2 --init-samples 4 --init-finalists 2 --iterations 3,2 --seed 5
      --camera inputs/camera.json --refine 0)
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --vgg vgg.safetensors \
  -o with_vgg > out.txt 2> err.txt || fail "reconstruct --vgg exited $?: $(cat err.txt)"
! grep -q 'feature-level Chamfer texture term is off' err.txt || fail "feature term said off"
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --vgg vgg.safetensors \
  --reverse-texture-weight 0.5 -o both --quiet 2> err.txt || fail "--reverse-texture-weight: $(cat err.txt)"
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" -o without --quiet \
  2> err.txt || fail "reconstruct without --vgg: $(cat err.txt)"
grep -q 'feature-level Chamfer texture term is off' err.txt || fail "no warning about the feature term"
# Refined without weights: the refinement adds no second warning about the term.
"$meshinv" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --refine 2 \
  -o refined_without --quiet 2> err.txt || fail "reconstruct --refine 2: $(cat err.txt)"
[ "$(grep -c 'feature-level Chamfer texture term is off' err.txt)" = 1 ] ||
  fail "the feature-term warning is not given exactly once: $(cat err.txt)"
"$py" - <<'PY' || fail "report.json of the feature term"
import json
r = json.load(open('with_vgg/report.json'))
o = r['options']
assert o['chamfer_texture_feature'] == {'enabled': True, 'weight': 0.04, 'vgg': 'vgg.safetensors'}, o
assert o['chamfer_texture_pixel_reverse']['enabled'] is False, o  # the reference's objective
losses = [t for s in r['stages'] for t in s['losses']] + [r['initial_losses'], r['final_losses']]
for t in losses:
    assert t['chamfer_texture_feature'] > 1 and t['chamfer_texture_pixel_reverse'] == 0, t
    weighted = (10 * t['chamfer_mask'] + t['chamfer_texture_pixel'] + 0.05 * t['latent']
                + 0.04 * t['chamfer_texture_feature'])
    assert abs(t['total'] - weighted) < 1e-9 * t['total'], t
r = json.load(open('both/report.json'))
assert r['options']['chamfer_texture_pixel_reverse'] == {'enabled': True, 'weight': 0.5}
assert r['final_losses']['chamfer_texture_pixel_reverse'] > 1 and r['final_losses']['chamfer_texture_feature'] > 1
r = json.load(open('without/report.json'))
o = r['options']
assert o['chamfer_texture_feature']['enabled'] is False and o['chamfer_texture_feature']['vgg'] is None, o
assert o['chamfer_texture_pixel_reverse']['enabled'] is False, o  # ours, off by default
assert r['final_losses']['chamfer_texture_feature'] == 0 and r['final_losses']['chamfer_texture_pixel_reverse'] == 0
PY
grep -q 'feature texture' with_vgg/loss.svg || fail "loss.svg has no feature-term curve"

# evaluate --vgg on a one-item manifest: the header and the item's report show the term.
mkdir -p ds && cp inputs/photo.png inputs/mask.png inputs/camera.json ds/
cat > ds/manifest.csv <<'CSV'
id,split,asset,class,photo,mask,camera,gt_mesh,status,reason
a,val,sample,2,photo.png,mask.png,camera.json,../inputs/sample/sample.obj,ok,
CSV
eval_fast=(--model "$model" --init-samples 4 --init-finalists 2 --iterations 2 --surface-samples 500
           --voxels 16 --seed 5)
"$meshinv" evaluate ds/manifest.csv "${eval_fast[@]}" --vgg vgg.safetensors --quiet -o eval \
  2> err.txt || fail "evaluate --vgg exited $?: $(cat err.txt)"
"$py" - <<'PY' || fail "evaluate --vgg reports"
import json
h = json.load(open('eval/report.json'))
assert h['options']['vgg'] == 'vgg.safetensors', h['options']
assert h['options']['loss_weights']['chamfer_texture_feature'] == 0.04, h['options']
assert h['options']['loss_weights']['chamfer_texture_pixel_reverse'] == 0, h['options']
r = json.load(open('eval/items/a/report.json'))
assert r['final_losses']['chamfer_texture_feature'] > 1, r['final_losses']
PY

# Bad VGG files: named, refused before any work, nothing written.
head -c 5000 vgg.safetensors > truncated.safetensors
for bad in nothere.safetensors truncated.safetensors; do
  expect_error "$bad" reconstruct inputs/photo.png --mask inputs/mask.png "${fast[@]}" --vgg "$bad" -o x
  expect_error "$bad" evaluate ds/manifest.csv "${eval_fast[@]}" --vgg "$bad" -o x
done
cp "$model" generator.safetensors
expect_error "generator.safetensors: not a VGG-19 feature model" reconstruct inputs/photo.png \
  --mask inputs/mask.png "${fast[@]}" --vgg generator.safetensors -o x
expect_error "option --reverse-texture-weight must be ≥ 0" reconstruct inputs/photo.png \
  --mask inputs/mask.png "${fast[@]}" --reverse-texture-weight -1 -o x
[ ! -e x ] || fail "a refused VGG file left output behind"

[ "$failures" = 0 ] && echo "reconstruct --vgg: all checks passed"
exit "$failures"
