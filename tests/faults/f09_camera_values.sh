#!/usr/bin/env bash
# F9: camera values no camera has (scale <= 0, tiny or huge scale or translation, a zero or tiny
# quaternion) are refused where cameras are read, naming the file and the field, by render and
# reconstruct alike; render no longer takes a zero quaternion for the identity.
# Usage: f09_camera_values.sh MESHINV_BINARY SCRATCH_DIR MODEL
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/faults_f09
model=$3
rm -rf "$scratch" && mkdir -p "$scratch/in" && cd "$scratch" || exit 1

"$meshinv" template --rings 31 --texture-size 64 -o in/sphere.obj > /dev/null || fail "template"
camera() { echo "{\"scale\": $1, \"translation\": $2, \"rotation\": $3}" > "in/$4.json"; }
q='[0.6124, 0.3536, -0.6124, 0.3536]'
camera 0.7 '[0.05, -0.03]' "$q" good
camera 0 '[0, 0]' "$q" c13_scale_0
camera -0.9 '[0, 0]' "$q" c14_scale_negative
camera 1e-30 '[0, 0]' "$q" c27_scale_tiny
camera 1e30 '[0, 0]' "$q" c15_scale_huge
camera 0.7 '[1e30, 0]' "$q" c21_translation_huge
camera 0.7 '[0, 0]' '[0, 0, 0, 0]' c16_quat_zero
camera 0.7 '[0, 0]' '[1e-30, 0, 0, 0]' c24_quat_tiny
"$meshinv" render in/sphere.obj --camera in/good.json --size 64 -o in/photo.png \
  --mask-out in/mask.png > /dev/null || fail "render with a good camera"

for c in c13_scale_0 c14_scale_negative c27_scale_tiny c15_scale_huge; do
  expect_error "in/$c.json: camera \"scale\" must be in \[1e-4, 1e4\]" \
    render in/sphere.obj --camera "in/$c.json" --size 32 -o view.png
done
expect_error 'in/c21_translation_huge.json: camera "translation"' \
  render in/sphere.obj --camera in/c21_translation_huge.json --size 32 -o view.png
for c in c16_quat_zero c24_quat_tiny; do
  expect_error "in/$c.json: camera \"rotation\" quaternion must have a length" \
    render in/sphere.obj --camera "in/$c.json" --size 32 -o view.png
done

# reconstruct refuses them before any work, naming the file (it said "the objective is not
# finite at the initial z and camera" for a zero quaternion and reconstructed with scale 0).
tiny=(--init-samples 4 --init-finalists 2 --iterations 2,2,2,2 --threads 1 --quiet)
for c in c13_scale_0 c16_quat_zero; do
  for option in --camera --photo-camera; do
    expect_error "in/$c.json: camera" reconstruct in/photo.png --mask in/mask.png \
      --model "$model" $option "in/$c.json" "${tiny[@]}" -o out
  done
done

[ "$failures" = 0 ] && echo "f09 camera values: all checks passed"
exit "$failures"
