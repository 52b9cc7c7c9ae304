#!/usr/bin/env bash
# F12 (at the sources): a camera path that is a folder, and an output folder that cannot be
# created, are user errors naming the path (exit 1), not "internal error" (exit 3).
# Usage: f12_folders.sh MESHINV_BINARY SCRATCH_DIR MODEL
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/faults_f12
model=$3
rm -rf "$scratch" && mkdir -p "$scratch/in/cams" && cd "$scratch" || exit 1

exit_code() { "$meshinv" "$@" > /dev/null 2> err.txt; echo $?; }
"$meshinv" template --rings 31 --texture-size 64 -o in/sphere.obj > /dev/null || fail "template"
echo '{"scale": 0.7, "translation": [0, 0], "rotation": [1, 0, 0, 0]}' > in/camera.json
"$meshinv" render in/sphere.obj --camera in/camera.json --size 64 -o in/photo.png \
  --mask-out in/mask.png > /dev/null || fail "render the photo"

[ "$(exit_code render in/sphere.obj --camera in/cams --size 32 -o v.png)" = 1 ] || fail "render exit"
expect_error "in/cams: is not a file" render in/sphere.obj --camera in/cams --size 32 -o v.png
[ "$(exit_code reconstruct in/photo.png --mask in/mask.png --model "$model" --camera in/cams \
  --init-samples 4 --iterations 2 --threads 1 --quiet -o out)" = 1 ] || fail "reconstruct exit"
expect_error "in/cams: is not a file" reconstruct in/photo.png --mask in/mask.png \
  --model "$model" --camera in/cams --init-samples 4 --iterations 2 --threads 1 --quiet -o out

echo x > afile
for mode in "--seed 1" "--seed 1 --grid 1"; do
  # shellcheck disable=SC2086
  [ "$(exit_code generate --model "$model" $mode -o afile/g)" = 1 ] || fail "generate $mode exit"
  # shellcheck disable=SC2086
  expect_error "afile/g: cannot create the output folder" generate --model "$model" $mode -o afile/g
done

[ "$failures" = 0 ] && echo "f12 folders: all checks passed"
exit "$failures"
