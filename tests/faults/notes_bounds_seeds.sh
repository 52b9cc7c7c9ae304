#!/usr/bin/env bash
# The campaign's notes on bounds and seeds: counts that ran until killed (--iterations 10^9,
# --threads 5000, generate --grid 100000, --rings 100000) are bounded; generate --rings takes only
# the templates models know (16, 31); every command's --seed is a decimal integer in [0, 2^63)
# (99999999999999999999 was reported as 18446744073709552000, generate took -3).
# Usage: notes_bounds_seeds.sh MESHINV_BINARY SCRATCH_DIR MODEL
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/faults_notes
model=$3
rm -rf "$scratch" && mkdir -p "$scratch/in" && cd "$scratch" || exit 1

"$meshinv" template --rings 31 --texture-size 64 -o in/sphere.obj > /dev/null || fail "template"
echo '{"scale": 0.7, "translation": [0, 0], "rotation": [1, 0, 0, 0]}' > in/camera.json
"$meshinv" render in/sphere.obj --camera in/camera.json --size 64 -o in/photo.png \
  --mask-out in/mask.png > /dev/null || fail "render the photo"
rec=(reconstruct in/photo.png --mask in/mask.png --model "$model" --quiet -o out)
expect_error "iterations must be in \[0, 10000\] per stage, got 1000000000" "${rec[@]}" \
  --iterations 1000000000
expect_error "option --threads must be in \[0, 256\], got 5000" "${rec[@]}" --threads 5000
expect_error "option --init-finalists must be in \[0, 100000\]" "${rec[@]}" --init-finalists 200000
for seed in 99999999999999999999 9223372036854775808 -3 1e3 1.5; do
  expect_error "option --seed expects an integer in \[0, 2^63), got '$seed'" "${rec[@]}" --seed "$seed"
  expect_error "option --seed expects an integer in \[0, 2^63), got '$seed'" \
    generate --model "$model" --seed "$seed" -o g
done
expect_error "option --grid must be in \[1, 64\], got 100000" generate --model "$model" --seed 1 --grid 100000 -o g
for rings in 2 3 7 100000; do
  expect_error "option --rings must be 16 (CUB) or 31 (cars), got $rings" \
    generate --model "$model" --seed 1 --rings "$rings" -o g
done
expect_error "needs 2 to 1024 rings and 3 to 1024 segments (got rings = 100000" template --rings 100000 -o t.obj
expect_error "segments (got rings = 16, segments = 100000)" template --segments 100000 -o t.obj

# The largest seed is taken and reported exactly.
"$meshinv" generate --model "$model" --seed 9223372036854775807 -o g > /dev/null || fail "seed 2^63-1"
[ -s g/z.npy ] || fail "generate with the largest seed wrote no z.npy"

[ "$failures" = 0 ] && echo "notes on bounds and seeds: all checks passed"
exit "$failures"
