#!/usr/bin/env bash
# F6: on a full disk render and generate reported success over a truncated, undecodable PNG.
# Every write is now checked: the command fails naming the user's file (not a staging name) and
# leaves nothing behind. Needs root for a small tmpfs; skipped (exit 77) where mount fails.
# Usage: f06_full_disk.sh MESHINV_BINARY SCRATCH_DIR MODEL
set -u
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../cli" && pwd)/cli_checks.sh"
meshinv=$1
scratch=$2/faults_f06
model=$3
rm -rf "$scratch" && mkdir -p "$scratch/in" "$scratch/full" && cd "$scratch" || exit 1
if ! mount -t tmpfs -o size=300k tmpfs full 2> /dev/null; then
  echo "SKIP: cannot mount a tmpfs here (needs root)"
  exit 77
fi
trap 'cd "$scratch" && umount full' EXIT
# 16 KB left: a header and a few blocks fit, a 1024² PNG does not.
dd if=/dev/zero of=full/filler bs=1k count=284 2> /dev/null

"$meshinv" template --rings 31 --texture-size 64 -o in/sphere.obj > /dev/null || fail "template"
echo '{"scale": 0.7, "translation": [0, 0], "rotation": [0.6124, 0.3536, -0.6124, 0.3536]}' > in/camera.json
# expect_error, the message names the user's file, never a staging name, and full/ holds nothing
# new (no truncated file, no temporary, no empty folder).
full_disk_error() {
  expect_error "$@"
  if grep -q "partial" err.txt; then fail "a message names a staging file: $(cat err.txt)"; fi
  [ "$(ls -A full)" = filler ] || fail "meshinv ${*:2} left in full/: $(ls -A full)"
}
full_disk_error "full/v.png: cannot write the image" render in/sphere.obj --camera in/camera.json \
  --size 1024 -o full/v.png
full_disk_error "full/v[_0-9]*.png: cannot write the image" render in/sphere.obj --views 2 --size 1024 \
  -o full/v.png
full_disk_error "full/g/grid.png: cannot write the image" generate --model "$model" --seed 1 --grid 2 \
  -o full/g
full_disk_error "full/s/[a-z_]*\.[a-z]*: cannot write" generate --model "$model" --seed 1 -o full/s
full_disk_error "full/p\.[a-z]*: cannot write" postprocess in/sphere.obj -o full/p.obj

[ "$failures" = 0 ] && echo "f06 full disk: all checks passed"
exit "$failures"
