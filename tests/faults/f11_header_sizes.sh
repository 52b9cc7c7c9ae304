#!/usr/bin/env bash
# F11: sizes from headers and options are checked before anything is allocated: a 370-byte PNG
# claiming 100000², a .npy claiming 10^12 elements, model metadata describing a network far
# larger than the file's tensors, --init-samples 10^9. Each is an error naming the file (or the
# option) and the field, exit 1, where it was "internal error: std::bad_alloc", exit 3.
# Usage: f11_header_sizes.sh MESHINV_BINARY SCRATCH_DIR MODEL
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../cli/cli_checks.sh"
meshinv=$1
scratch=$2/faults_f11
model=$3
rm -rf "$scratch" && mkdir -p "$scratch/in" && cd "$scratch" || exit 1
inputs() { python3 "$here/fault_inputs.py" "$@" || fail "fault_inputs.py $*"; }
exit_code() { "$meshinv" "$@" > /dev/null 2> err.txt; echo $?; }
# Without the bounds these allocate tens of GB; the limit keeps a regression from taking the
# machine down (it then fails with bad_alloc, exit 3, which the checks catch).
ulimit -v 8000000

"$meshinv" template --rings 31 --texture-size 64 -o in/sphere.obj > /dev/null || fail "template"
echo '{"scale": 0.7, "translation": [0, 0], "rotation": [1, 0, 0, 0]}' > in/camera.json
"$meshinv" render in/sphere.obj --camera in/camera.json --size 64 -o in/photo.png \
  --mask-out in/mask.png > /dev/null || fail "render the photo"
inputs png-header 100000 100000 3 in/huge.png
inputs png-header 16384 16384 4 in/big_rgba.png
inputs npy-header "1000000, 1000000" in/z_shape_lie.npy
inputs model "$model" in/meta_widths4096.safetensors \
  --metadata widths=4096,4096,4096,4096,4096,4096,4096,4096,4096
inputs model "$model" in/meta_classes.safetensors --metadata class_count=1000000 \
  --metadata latent_dim=4096
inputs model "$model" in/meta_mesh4096.safetensors --metadata mesh_resolution=4096

tiny=(--init-samples 4 --init-finalists 2 --iterations 2,2,2,2 --threads 1 --quiet)
header="image header says 100000x100000x3 (width x height x channels)"
[ "$(exit_code reconstruct in/huge.png --mask in/mask.png --model "$model" "${tiny[@]}" -o out)" = 1 ] \
  || fail "reconstruct with a huge photo: exit $(cat err.txt)"
expect_error "in/huge.png: $header" reconstruct in/huge.png --mask in/mask.png --model "$model" "${tiny[@]}" -o out
expect_error "in/huge.png: $header" reconstruct in/photo.png --mask in/huge.png --model "$model" "${tiny[@]}" -o out
expect_error "in/huge.png: $header" render in/sphere.obj --texture in/huge.png --camera in/camera.json -o v.png
expect_error "in/big_rgba.png: image header says 16384x16384x4 .*2^28 values" \
  render in/sphere.obj --texture in/big_rgba.png --camera in/camera.json -o v.png
expect_error "in/z_shape_lie.npy: truncated: the header's shape (1000000, 1000000)" \
  generate --model "$model" --z in/z_shape_lie.npy -o out
for m in meta_widths4096 meta_classes; do
  expect_error "in/$m.safetensors: model metadata (latent_dim, class_count, mesh_resolution, widths) describes a network of at least" \
    generate --model "in/$m.safetensors" --seed 1 -o out
done
expect_error "in/meta_mesh4096.safetensors: mesh_resolution 4096 is not a multiple of 8 in \[8, 1024\]" \
  generate --model in/meta_mesh4096.safetensors --seed 1 -o out
expect_error "option --init-samples must be in \[0, 100000\], got 1000000000" reconstruct in/photo.png \
  --mask in/mask.png --model "$model" --init-samples 1000000000 --iterations 2 --threads 1 --quiet -o out

[ "$failures" = 0 ] && echo "f11 header sizes: all checks passed"
exit "$failures"
